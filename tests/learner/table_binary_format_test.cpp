#include "learner/table_binary_format.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "learner/crc32.hpp"
#include "learner/table_text_format.hpp"

namespace mitpar::learner {
namespace {

const std::string kRows =
    "3 2 5 0 5 -8 -9 -8 -12 0 0 0 0 0 0 4\n"
    "2 4 0 5 2 9 10 8 14 4 6 8 6 5 4 101\n"
    "3 2 7 -2 2 -13 -11 -9 -12 -11 -13 -11 -9 -11 -11 37\n";

std::string text_of(const StateTable& t) {
    char buf[1024];
    const TextResult r = dump_table_text(t, buf, sizeof buf);
    return std::string(buf, r.bytes);
}

std::vector<std::uint8_t> image_of(const StateTable& t) {
    std::vector<std::uint8_t> out(table_binary_size(t));
    std::size_t written = 0;
    EXPECT_EQ(write_table_binary(t, out.data(), out.size(), &written), BinaryStatus::kOk);
    EXPECT_EQ(written, out.size());
    return out;
}

TEST(Crc32, CheckValue) {
    const std::string s = "123456789";
    EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()), 0xCBF43926u);
    // Continuing a CRC over a split buffer gives the same result.
    const auto* p = reinterpret_cast<const std::uint8_t*>(s.data());
    EXPECT_EQ(crc32(p + 4, 5, crc32(p, 4)), 0xCBF43926u);
}

class TableBinaryFormat : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_EQ(parse_table_text(kRows.data(), kRows.size(), source_).status, TextStatus::kOk);
    }
    FixedStateTable<8> source_;
};

TEST_F(TableBinaryFormat, RoundTrips) {
    const std::vector<std::uint8_t> image = image_of(source_);
    EXPECT_EQ(image.size(), 12u + 3u * 39u + 4u);
    // Big-endian header: magic, version 1, 10 saved moves, 3 entries.
    EXPECT_EQ(std::string(image.begin(), image.begin() + 4), "MLST");
    EXPECT_EQ(image[5], 1);
    EXPECT_EQ(image[7], 10);
    EXPECT_EQ(image[11], 3);
    FixedStateTable<8> copy;
    ASSERT_EQ(read_table_binary(image.data(), image.size(), copy), BinaryStatus::kOk);
    EXPECT_EQ(text_of(copy), kRows);
}

// Written in pieces of any size, the bytes are write_table_binary's.
TEST_F(TableBinaryFormat, ThePiecewiseWriterWritesTheSameBytes) {
    std::vector<std::uint8_t> whole(table_binary_size(source_) + 8, 0xAA);
    std::size_t written = 0;
    ASSERT_EQ(write_table_binary(source_, whole.data(), whole.size(), &written), BinaryStatus::kOk);
    for (std::size_t piece = 1; piece <= source_.size() + 1; ++piece) {
        std::vector<std::uint8_t> out(whole.size(), 0xAA);
        TableBinaryWriter writer;
        ASSERT_EQ(writer.begin(source_, out.data(), out.size()), BinaryStatus::kOk);
        std::size_t calls = 1;
        while (writer.write_entries(piece)) {
            ++calls;
        }
        EXPECT_EQ(calls, (source_.size() + piece - 1) / piece) << "pieces of " << piece;
        EXPECT_EQ(writer.written(), written);
        EXPECT_EQ(out, whole) << "pieces of " << piece;
        EXPECT_FALSE(writer.write_entries(piece));
    }
    TableBinaryWriter small;
    std::vector<std::uint8_t> out(table_binary_size(source_) - 1);
    EXPECT_EQ(small.begin(source_, out.data(), out.size()), BinaryStatus::kBufferTooSmall);
    EXPECT_FALSE(small.write_entries(1));
}

TEST_F(TableBinaryFormat, EveryFlippedBitIsCaught) {
    const std::vector<std::uint8_t> image = image_of(source_);
    for (std::size_t byte = 0; byte < image.size(); ++byte) {
        std::vector<std::uint8_t> bad = image;
        bad[byte] ^= 0x10;
        FixedStateTable<8> copy;
        EXPECT_NE(read_table_binary(bad.data(), bad.size(), copy), BinaryStatus::kOk) << byte;
        EXPECT_EQ(copy.size(), 0u);
    }
}

TEST_F(TableBinaryFormat, RefusesTruncatedAndUnknownImages) {
    std::vector<std::uint8_t> image = image_of(source_);
    FixedStateTable<8> copy;
    EXPECT_EQ(read_table_binary(image.data(), image.size() - 1, copy), BinaryStatus::kTruncated);
    EXPECT_EQ(read_table_binary(image.data(), 10, copy), BinaryStatus::kTruncated);
    image[0] = 'X';
    EXPECT_EQ(read_table_binary(image.data(), image.size(), copy), BinaryStatus::kBadMagic);
    image = image_of(source_);
    image[5] = 2;
    EXPECT_EQ(read_table_binary(image.data(), image.size(), copy), BinaryStatus::kBadVersion);
}

TEST_F(TableBinaryFormat, SmallBufferWritesNothing) {
    std::vector<std::uint8_t> out(table_binary_size(source_) - 1, 0xAA);
    std::size_t written = 99;
    EXPECT_EQ(write_table_binary(source_, out.data(), out.size(), &written),
              BinaryStatus::kBufferTooSmall);
    EXPECT_EQ(written, 0u);
    EXPECT_EQ(out[0], 0xAA);
}

TEST_F(TableBinaryFormat, FullOrDuplicateLoadLeavesTheTableAsItWas) {
    const std::vector<std::uint8_t> image = image_of(source_);
    FixedStateTable<2> small;
    EXPECT_EQ(read_table_binary(image.data(), image.size(), small), BinaryStatus::kTableFull);
    EXPECT_EQ(small.size(), 0u);
    FixedStateTable<8> again;
    ASSERT_EQ(read_table_binary(image.data(), image.size(), again), BinaryStatus::kOk);
    EXPECT_EQ(read_table_binary(image.data(), image.size(), again), BinaryStatus::kDuplicate);
    EXPECT_EQ(text_of(again), kRows);
}

}  // namespace
}  // namespace mitpar::learner
