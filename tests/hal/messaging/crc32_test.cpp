#include "hal/messaging/crc32.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace mitpar::hal::messaging {
namespace {

TEST(Crc32, MatchesStandardCheckValue) {
    const char* check = "123456789";
    EXPECT_EQ(crc32_bytes(reinterpret_cast<const std::uint8_t*>(check), std::strlen(check)),
              0xCBF43926u);
}

TEST(Crc32, EmptyInputIsZero) {
    EXPECT_EQ(crc32_bytes(nullptr, 0), 0u);
}

TEST(Crc32, WordsAreFedMostSignificantByteFirst) {
    const std::uint32_t words[] = {0x31323334u, 0x35363738u};
    const std::uint8_t bytes[] = {'1', '2', '3', '4', '5', '6', '7', '8'};
    EXPECT_EQ(crc32_words(words, 2), crc32_bytes(bytes, sizeof bytes));
}

TEST(Crc32, IncrementalEqualsOneShot) {
    const std::uint8_t bytes[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
    Crc32 crc;
    crc.add_bytes(bytes, 3);
    crc.add_bytes(bytes + 3, 7);
    EXPECT_EQ(crc.value(), crc32_bytes(bytes, sizeof bytes));
}

}  // namespace
}  // namespace mitpar::hal::messaging
