#include "toolchain/srec/writer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "toolchain/srec/reader.hpp"

namespace mitpar::srec {
namespace {

using ::testing::HasSubstr;

Image sample_image(std::uint32_t base) {
    Image image;
    std::vector<std::uint8_t> code(100);
    for (std::size_t i = 0; i < code.size(); ++i)
        code[i] = static_cast<std::uint8_t>(i * 7 + 3);
    image.add(base, code);
    image.add(base + 0x1000, std::vector<std::uint8_t>{0xDE, 0xAD});  // a gap
    image.set_entry(base + 4);
    image.set_header({'m', 'i', 't', 'p', 'a', 'r'});
    return image;
}

Image reread(const std::string& text) {
    std::istringstream in(text);
    return build_image(read_records(in, "written.srec"));
}

TEST(SrecWriter, RoundTripsAtEveryAddressWidth) {
    const std::pair<AddressWidth, char> widths[] = {
        {AddressWidth::k16, '9'}, {AddressWidth::k24, '8'}, {AddressWidth::k32, '7'}};
    for (const auto& [width, entry_digit] : widths) {
        const Image image = sample_image(0x2000);
        const std::string text = write_srec(image, {width, 16, true, "\r\n"});
        EXPECT_EQ(reread(text), image);
        std::istringstream in(text);
        const SrecFile file = read_records(in, "written.srec");
        const char data_digit = static_cast<char>('1' + (static_cast<int>(width) - 16) / 8);
        EXPECT_EQ(file.records.front().record.type, RecordType::kHeader);
        // 100 bytes at 16 per record -> 7 records, plus the 2-byte gap chunk.
        ASSERT_EQ(file.records.size(), 1u + 8u + 1u + 1u);
        for (std::size_t i = 1; i <= 8; ++i)
            EXPECT_EQ(format_record(file.records[i].record)[1], data_digit);
        EXPECT_EQ(file.records[9].record, (Record{RecordType::kCount16, 8, {}}));
        EXPECT_EQ(format_record(file.records.back().record)[1], entry_digit);
    }
}

TEST(SrecWriter, RecordLengthAndWidthLimitsAreChecked) {
    const Image image = sample_image(0x12000);
    EXPECT_THAT(write_srec(image, {AddressWidth::k24, 1}), HasSubstr("S2"));
    EXPECT_THROW(write_srec(image, {AddressWidth::k16}), std::invalid_argument);
    EXPECT_THROW(write_srec(image, {AddressWidth::k32, 0}), std::invalid_argument);
    EXPECT_THROW(write_srec(image, {AddressWidth::k32, 251}), std::invalid_argument);
    EXPECT_EQ(smallest_width(image), AddressWidth::k24);
    EXPECT_EQ(smallest_width(sample_image(0x100)), AddressWidth::k16);
    EXPECT_EQ(smallest_width(sample_image(0x1000000)), AddressWidth::k32);
}

TEST(SrecWriter, SrecordAcceptsWhatWeWriteAndWeReadWhatItWrites) {
    const std::string srec_cat = MITPAR_SREC_CAT;
    if (srec_cat.empty())
        GTEST_SKIP() << "srec_cat (srecord) not installed";
    const auto dir =
        std::filesystem::temp_directory_path() / ("mitpar_srec_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const Image image = sample_image(0x400000);
    {
        std::ofstream out(dir / "ours.s28");
        write_srec(out, image, {AddressWidth::k24, 24});
    }
    // srec_cat fails on any checksum, count or syntax error in its input.
    const std::string command = srec_cat + " " + (dir / "ours.s28").string() + " -o " +
                                (dir / "theirs.s37").string() + " -address-length=4 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const Image theirs = read_image_file((dir / "theirs.s37").string());
    EXPECT_EQ(theirs.entry(), image.entry());
    std::vector<std::pair<std::uint32_t, std::size_t>> ours_chunks, their_chunks;
    image.for_each_chunk(
        [&](std::uint32_t a, auto bytes) { ours_chunks.emplace_back(a, bytes.size()); });
    theirs.for_each_chunk(
        [&](std::uint32_t a, auto bytes) { their_chunks.emplace_back(a, bytes.size()); });
    EXPECT_EQ(their_chunks, ours_chunks);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mitpar::srec
