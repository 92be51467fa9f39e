#include "toolchain/srec/record.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "toolchain/srec/srec_error.hpp"

namespace mitpar::srec {
namespace {

using ::testing::HasSubstr;

std::string error_of(std::string_view text, std::size_t line = 12) {
    try {
        parse_record(text, "image.srec", line);
    } catch (const SrecError& error) {
        EXPECT_EQ(error.line(), line);
        return error.what();
    }
    ADD_FAILURE() << "no error for " << text;
    return {};
}

TEST(SrecRecord, KnownRecordsFromPublishedExamples) {
    // Records printed as examples in published S-record descriptions (a monitor manual's
    // entry records, a tool's checksum examples).
    EXPECT_EQ(parse_record("S0030000FC", "f", 1), (Record{RecordType::kHeader, 0, {}}));
    EXPECT_EQ(parse_record("S5030001FB", "f", 1), (Record{RecordType::kCount16, 1, {}}));
    EXPECT_EQ(parse_record("S9030800F4", "f", 1), (Record{RecordType::kEntry16, 0x0800, {}}));
    EXPECT_EQ(parse_record("S903003CC0\r\n", "f", 1), (Record{RecordType::kEntry16, 0x3C, {}}));
    EXPECT_EQ(parse_record("S8048000007B", "f", 1), (Record{RecordType::kEntry24, 0x800000, {}}));
    // The quoted S0 example puts "ze" in the address field; its checksum is still valid.
    const Record header = parse_record("S0097A65726F6A756D707A", "f", 1);
    EXPECT_EQ(header.address, 0x7A65u);
    EXPECT_EQ(std::string(header.data.begin(), header.data.end()), "rojump");
}

TEST(SrecRecord, EveryRecordTypeRoundTrips) {
    const std::vector<Record> records = {
        {RecordType::kHeader, 0, {'h', 'd', 'r'}},
        {RecordType::kData16, 0xFFF0, {0x00, 0x7F, 0x80, 0xFF}},
        {RecordType::kData24, 0xABCDEF, {0x4E, 0x71}},
        {RecordType::kData32, 0xFEDCBA98, {0x4E, 0x75, 0x12}},
        {RecordType::kCount16, 0x1234, {}},
        {RecordType::kCount24, 0x123456, {}},
        {RecordType::kEntry32, 0x80001000, {}},
        {RecordType::kEntry24, 0x400000, {}},
        {RecordType::kEntry16, 0x0400, {}},
    };
    for (const Record& record : records) {
        const std::string text = format_record(record);
        EXPECT_EQ(text[1] - '0', static_cast<int>(record.type)) << text;
        EXPECT_EQ(parse_record(text, "f", 1), record) << text;
        // Lower-case hex is read too.
        std::string lower = text;
        for (std::size_t i = 2; i < lower.size(); ++i)
            lower[i] = static_cast<char>(std::tolower(lower[i]));
        EXPECT_EQ(parse_record(lower, "f", 1), record) << lower;
    }
}

TEST(SrecRecord, LongestRecordRoundTrips) {
    Record record{RecordType::kData32, 0x1000, std::vector<std::uint8_t>(250, 0xA5)};
    EXPECT_EQ(parse_record(format_record(record), "f", 1), record);
    record.data.push_back(0);
    EXPECT_THROW(format_record(record), std::invalid_argument);
}

TEST(SrecRecord, BadChecksumNamesLineAndBothValues) {
    EXPECT_THAT(error_of("S9030800F5"), HasSubstr("image.srec:12: checksum 0xF5, expected 0xF4"));
}

TEST(SrecRecord, BadLengthNamesLine) {
    EXPECT_THAT(error_of("S9040800F4"),
                HasSubstr("image.srec:12: byte count 0x04 says 4 bytes follow, the line has 3"));
    EXPECT_THAT(error_of("S1020012"), HasSubstr("image.srec:12: byte count 0x02 is too short"));
    EXPECT_THAT(error_of("S9030800F"), HasSubstr("image.srec:12: odd number of hex digits"));
}

TEST(SrecRecord, NonHexNamesCharacterAndColumn) {
    EXPECT_THAT(error_of("S9030G00F4", 3),
                HasSubstr("image.srec:3: non-hex character 'G' at column 6"));
    EXPECT_THAT(error_of("S90308 0F4", 3), HasSubstr("non-hex character ' ' at column 7"));
}

TEST(SrecRecord, MalformedStartsAndTypesAreRejected) {
    EXPECT_THAT(error_of(":10000000"), HasSubstr("record does not start with 'S'"));
    EXPECT_THAT(error_of("S4030000FC"), HasSubstr("unknown record type S4"));
    EXPECT_THAT(error_of("SX030000FC"), HasSubstr("unknown record type SX"));
    // A termination record with a payload is not a valid S9.
    std::string s9_with_payload = format_record({RecordType::kData16, 0x0800, {0x01}});
    s9_with_payload[1] = '9';  // (not string::replace: GCC 12 -Wrestrict false positive at -O2)
    EXPECT_THAT(error_of(s9_with_payload), HasSubstr("S9 record carries 1 unexpected data bytes"));
}

TEST(SrecRecord, AddressTooWideForTypeIsRejectedOnWrite) {
    EXPECT_THROW(format_record({RecordType::kData16, 0x10000, {1}}), std::invalid_argument);
    EXPECT_THROW(format_record({RecordType::kEntry24, 0x1000000, {}}), std::invalid_argument);
    EXPECT_THROW(format_record({RecordType::kCount16, 1, {1}}), std::invalid_argument);
}

}  // namespace
}  // namespace mitpar::srec
