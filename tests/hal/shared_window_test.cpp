// A window onto memory in the other byte order (a little-endian host's view of the
// 68020s' shared memory) loads and stores the words as that memory's CPU sees them.
#include "hal/shared_window.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>

namespace mitpar::hal {
namespace {

TEST(SharedWindow, ANativeWindowLoadsAndStoresTheWordsAsTheyAre) {
    std::array<std::uint32_t, 4> words{};
    const SharedWindow window{words.data(), words.size()};
    window.store(1, 0x11223344u);
    EXPECT_EQ(words[1], 0x11223344u);
    EXPECT_EQ(window.load(1), 0x11223344u);
}

TEST(SharedWindow, ABigEndianBufferSeenByALittleEndianHostIsByteSwappedBothWays) {
    if constexpr (std::endian::native != std::endian::little) {
        GTEST_FAIL() << "this host is not little-endian: the swapped view is not built here";
    }
    alignas(4) std::array<std::uint8_t, 8> bytes = {0x4D, 0x50, 0x41, 0x52, 0, 0, 0, 0};
    const SharedWindow window{reinterpret_cast<volatile std::uint32_t*>(bytes.data()), 2, true};
    EXPECT_EQ(window.load(0), 0x4D504152u);  // "MPAR" as a 68020 reads it
    window.store(1, 0x01020304u);
    EXPECT_EQ(bytes[4], 0x01);
    EXPECT_EQ(bytes[7], 0x04);
    // A slice keeps the byte order of the window it is cut from.
    EXPECT_EQ(window.slice(1, 1).load(0), 0x01020304u);
}

}  // namespace
}  // namespace mitpar::hal
