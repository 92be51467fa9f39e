#include "toolchain/srec/reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "toolchain/srec/srec_error.hpp"

namespace mitpar::srec {
namespace {

using ::testing::HasSubstr;

std::string line(RecordType type, std::uint32_t address, std::vector<std::uint8_t> data = {}) {
    return format_record({type, address, std::move(data)}) + "\n";
}

Image build(const std::string& text, const ReadOptions& options = {}) {
    std::istringstream in(text);
    return build_image(read_records(in, "image.srec"), options);
}

std::string error_of(const std::string& text, const ReadOptions& options = {}) {
    try {
        build(text, options);
    } catch (const SrecError& error) {
        return error.what();
    }
    ADD_FAILURE() << "no error for\n" << text;
    return {};
}

TEST(SrecReader, BuildsImageWithGapsHeaderAndEntry) {
    const std::string text = line(RecordType::kHeader, 0, {'s', 'e', 'r', 'v', 'o'}) +
                             line(RecordType::kData24, 0x4000, {1, 2}) +
                             line(RecordType::kData24, 0x4002, {3}) +  // contiguous: one chunk
                             "\n" +                                    // blank lines are skipped
                             line(RecordType::kData24, 0x8000, {9}) +
                             line(RecordType::kCount16, 3) + line(RecordType::kEntry24, 0x4000);
    const Image image = build(text);
    std::vector<std::pair<std::uint32_t, std::vector<std::uint8_t>>> chunks;
    image.for_each_chunk([&](std::uint32_t address, std::span<const std::uint8_t> bytes) {
        chunks.emplace_back(address, std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
    });
    ASSERT_EQ(chunks.size(), 2u);
    EXPECT_EQ(chunks[0], (std::pair<std::uint32_t, std::vector<std::uint8_t>>{0x4000, {1, 2, 3}}));
    EXPECT_EQ(chunks[1], (std::pair<std::uint32_t, std::vector<std::uint8_t>>{0x8000, {9}}));
    EXPECT_EQ(image.entry(), 0x4000u);
    EXPECT_EQ(std::string(image.header().begin(), image.header().end()), "servo");
    EXPECT_EQ(image.size_bytes(), 4u);
}

TEST(SrecReader, RecordsKeepTheirFileLineNumbers) {
    std::istringstream in("\n" + line(RecordType::kData16, 0, {1}) + "\n\n" +
                          line(RecordType::kEntry16, 0));
    const SrecFile file = read_records(in, "image.srec");
    ASSERT_EQ(file.records.size(), 2u);
    EXPECT_EQ(file.records[0].line, 2u);
    EXPECT_EQ(file.records[1].line, 5u);
}

TEST(SrecReader, SyntaxErrorNamesItsLine) {
    std::istringstream in(line(RecordType::kData16, 0, {1}) + "S9030000FB\n");
    try {
        read_records(in, "image.srec");
        FAIL() << "bad checksum accepted";
    } catch (const SrecError& error) {
        EXPECT_STREQ(error.what(), "image.srec:2: checksum 0xFB, expected 0xFC");
    }
}

TEST(SrecReader, OverlappingDataNamesBothLines) {
    const std::string text = line(RecordType::kData16, 0x1000, std::vector<std::uint8_t>(16, 0)) +
                             line(RecordType::kData16, 0x2000, {1}) +
                             line(RecordType::kData16, 0x1008, std::vector<std::uint8_t>(16, 0)) +
                             line(RecordType::kEntry16, 0);
    EXPECT_EQ(error_of(text), "image.srec:3: data 0x1008-0x1017 overlaps line 1 (0x1000-0x100F)");
    // Overlapping the start of a later record is caught too.
    const std::string before = line(RecordType::kData16, 0x2000, {1, 2}) +
                               line(RecordType::kData16, 0x1FFF, {0, 1}) +
                               line(RecordType::kEntry16, 0);
    EXPECT_THAT(error_of(before), HasSubstr("image.srec:2: data 0x1FFF-0x2000 overlaps line 1"));
}

TEST(SrecReader, DataPastTheTopOfItsAddressSpaceIsRejected) {
    const std::string text = line(RecordType::kData16, 0xFFF0, std::vector<std::uint8_t>(32, 0)) +
                             line(RecordType::kEntry16, 0);
    EXPECT_EQ(error_of(text),
              "image.srec:1: S1 data 0xFFF0-0x1000F runs past 0xFFFF, the top of "
              "its 16-bit address space");
}

TEST(SrecReader, DataOutsideTheMemoryWindowIsRejected) {
    const ReadOptions ram{MemoryWindow{0x4000, 0x100000}, true};
    const std::string low =
        line(RecordType::kData24, 0x3FFF, {1, 2}) + line(RecordType::kEntry24, 0x4000);
    EXPECT_EQ(error_of(low, ram),
              "image.srec:1: data 0x3FFF-0x4000 lies outside the memory window 0x4000-0x103FFF");
    const std::string high =
        line(RecordType::kData24, 0x103FFF, {1, 2}) + line(RecordType::kEntry24, 0x4000);
    EXPECT_THAT(error_of(high, ram),
                HasSubstr("image.srec:1: data 0x103FFF-0x104000 lies outside"));
    const std::string entry =
        line(RecordType::kData24, 0x4000, {1}) + line(RecordType::kEntry24, 0x200);
    EXPECT_THAT(error_of(entry, ram),
                HasSubstr("image.srec:2: entry address 0x200-0x200 lies outside"));
    EXPECT_NO_THROW(
        build(line(RecordType::kData24, 0x103FFF, {1}) + line(RecordType::kEntry24, 0x4000), ram));
}

TEST(SrecReader, FileStructureErrorsNameTheirLine) {
    const std::string data = line(RecordType::kData16, 0, {1});
    const std::string end = line(RecordType::kEntry16, 0);
    EXPECT_EQ(error_of(data + line(RecordType::kCount16, 2) + end),
              "image.srec:2: S5 says 2 data records, 1 precede it");
    EXPECT_EQ(error_of(data + line(RecordType::kCount16, 1) + line(RecordType::kCount16, 1) + end),
              "image.srec:3: second record count (first on line 2)");
    EXPECT_EQ(error_of(data + end + data),
              "image.srec:3: S1 record after the termination record on line 2");
    EXPECT_EQ(error_of(data + line(RecordType::kHeader, 0) + end),
              "image.srec:2: S0 header must be the first record (first is on line 1)");
    EXPECT_EQ(error_of(data + "\n"),
              "image.srec:2: no termination record (S7/S8/S9) at the end of the file");
    EXPECT_NO_THROW(build(data, ReadOptions{std::nullopt, false}));
}

TEST(SrecReader, MissingFileIsReported) {
    EXPECT_THROW(read_image_file("/nonexistent/image.srec"), SrecError);
}

TEST(SrecImage, AddRejectsOverlapAndCoalescesNeighbours) {
    Image image;
    const std::vector<std::uint8_t> two = {1, 2};
    image.add(0x10, two);
    image.add(0x14, two);
    image.add(0x12, two);  // fills the gap: one chunk 0x10-0x15
    EXPECT_EQ(image.chunk_count(), 1u);
    EXPECT_EQ(image.end_address(), 0x16u);
    EXPECT_THROW(image.add(0x15, two), std::invalid_argument);
    EXPECT_THROW(image.add(0xFFFFFFFF, two), std::invalid_argument);
    image.add(0xFFFFFFFE, two);  // the last two bytes of the address space are fine
    EXPECT_EQ(image.end_address(), std::uint64_t{1} << 32);
}

}  // namespace
}  // namespace mitpar::srec
