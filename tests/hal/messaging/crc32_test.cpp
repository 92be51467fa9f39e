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

// A word is taken four bytes at once: every byte value in every position of the word,
// after a running state, must agree with feeding the same bytes one at a time.
TEST(Crc32, WordAtOnceEqualsItsFourBytesForEveryByteValue) {
    for (unsigned position = 0; position < 4; ++position) {
        for (std::uint32_t value = 0; value < 256; ++value) {
            const std::uint32_t around =
                (0x9E3779B9u ^ (value * 0x01010101u)) & ~(0xFFu << 8 * position);
            const std::uint32_t word = around | (value << 8 * position);
            Crc32 by_word;
            Crc32 by_byte;
            by_word.add_word(0xDEADBEEFu);
            const std::uint8_t first[] = {0xDE, 0xAD, 0xBE, 0xEF};
            by_byte.add_bytes(first, sizeof first);
            by_word.add_word(word);
            for (int shift = 24; shift >= 0; shift -= 8) {
                by_byte.add_byte(static_cast<std::uint8_t>(word >> shift));
            }
            ASSERT_EQ(by_word.value(), by_byte.value())
                << "position " << position << " value " << value;
        }
    }
}

TEST(Crc32, TwoLeadingWordsThenMoreEqualWordAtATime) {
    const std::uint32_t words[] = {0xDEADBEEFu, 0x01234567u, 0x89ABCDEFu, 0u, 0xFFFFFFFFu};
    Crc32 one_pass;
    one_pass.add_byte(0x5A);  // continues a state, not only a fresh one
    one_pass.add_words(words[0], words[1], words + 2, 3);
    Crc32 word_at_a_time;
    word_at_a_time.add_byte(0x5A);
    for (const std::uint32_t w : words) {
        word_at_a_time.add_word(w);
    }
    EXPECT_EQ(one_pass.value(), word_at_a_time.value());
    Crc32 none_after;
    none_after.add_words(words[0], words[1], nullptr, 0);
    EXPECT_EQ(none_after.value(), crc32_words(words, 2));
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
