#include "hal/messaging/envelope.hpp"

#include <gtest/gtest.h>

#include "tests/hal/messaging/word_buffer.hpp"

namespace mitpar::hal::messaging {
namespace {

TEST(Envelope, HeaderRoundTripsAndGuardsLength) {
    std::uint16_t type = 0;
    std::uint16_t length = 0;
    ASSERT_TRUE(decode_header(encode_header(0x0202, 15), type, length));
    EXPECT_EQ(type, 0x0202);
    EXPECT_EQ(length, 15);
    // Any single flipped length or complement bit is caught by the header alone.
    for (unsigned bit = 0; bit < 16; ++bit) {
        EXPECT_FALSE(decode_header(encode_header(0x0202, 15) ^ (1u << bit), type, length))
            << "bit " << bit;
    }
    EXPECT_FALSE(decode_header(encode_header(1, kEnvelopeMaxPayloadWords + 1), type, length));
    EXPECT_FALSE(decode_header(0, type, length));  // a zeroed slot is never a message
}

TEST(Envelope, WriteThenReadGivesTheMessageBack) {
    test::WordBuffer buffer(envelope_words(4));
    Message in;
    in.type = 7;
    in.length = 4;
    in.sequence = 99;
    for (std::uint32_t i = 0; i < 4; ++i) {
        in.payload[i] = 0x10000u * i + 5;
    }
    ASSERT_EQ(write_envelope(buffer.window(), in), Status::kOk);
    Message out;
    ASSERT_EQ(read_envelope(buffer.window(), out), Status::kOk);
    EXPECT_EQ(out.type, 7);
    EXPECT_EQ(out.length, 4);
    EXPECT_EQ(out.sequence, 99u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(out.payload[i], in.payload[i]);
    }
}

TEST(Envelope, RefusesWindowsTooSmall) {
    test::WordBuffer buffer(envelope_words(2));
    Message in;
    in.length = 3;
    EXPECT_EQ(write_envelope(buffer.window(), in), Status::kInvalidArgument);
    // A well-formed envelope whose length runs past the window is corrupt on reading.
    test::WordBuffer big(envelope_words(3));
    ASSERT_EQ(write_envelope(big.window(), in), Status::kOk);
    Message out;
    EXPECT_EQ(read_envelope(big.window().slice(0, envelope_words(2)), out), Status::kCorrupt);
}

}  // namespace
}  // namespace mitpar::hal::messaging
