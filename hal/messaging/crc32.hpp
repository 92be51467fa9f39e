// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, init and final XOR 0xFFFFFFFF),
// the check every envelope, topic and shared-block directory carries. Words are fed
// most significant byte first, so boards (big-endian) and the host agree on the value.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mitpar::hal::messaging {

class Crc32 {
  public:
    void add_byte(std::uint8_t byte);
    void add_bytes(const std::uint8_t* bytes, std::size_t count);
    void add_word(std::uint32_t word);
    void add_words(const std::uint32_t* words, std::size_t count);
    // `first`, `second`, then the `count` words: an envelope's header, sequence and payload
    // in one pass.
    void add_words(std::uint32_t first, std::uint32_t second, const std::uint32_t* words,
                   std::size_t count);
    std::uint32_t value() const { return ~state_; }

  private:
    std::uint32_t state_ = 0xFFFFFFFFu;
};

std::uint32_t crc32_bytes(const std::uint8_t* bytes, std::size_t count);
std::uint32_t crc32_words(const std::uint32_t* words, std::size_t count);

}  // namespace mitpar::hal::messaging
