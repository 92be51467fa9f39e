#pragma once

#include <cstddef>
#include <cstdint>

namespace mitpar::learner {

// CRC-32 (IEEE 802.3, reflected 0xEDB88320, init and final xor 0xFFFFFFFF):
// crc32("123456789") == 0xCBF43926. Pass a previous result as `crc` to continue.
std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace mitpar::learner
