#include "toolchain/srec/record.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "toolchain/srec/srec_error.hpp"

namespace mitpar::srec {

namespace {

bool valid_type_digit(int digit) {
    return digit >= 0 && digit <= 9 && digit != 4;
}

int hex_value(char c) {
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    return -1;
}

std::string_view trim_right(std::string_view text) {
    while (!text.empty() && (text.back() == '\r' || text.back() == '\n' || text.back() == ' ' ||
                             text.back() == '\t'))
        text.remove_suffix(1);
    return text;
}

std::string printable(char c) {
    if (c >= 0x20 && c < 0x7f)
        return fmt::format("'{}'", c);
    return fmt::format("0x{:02X}", static_cast<unsigned char>(c));
}

}  // namespace

std::size_t address_bytes(RecordType type) {
    switch (type) {
        case RecordType::kHeader:
        case RecordType::kData16:
        case RecordType::kCount16:
        case RecordType::kEntry16:
            return 2;
        case RecordType::kData24:
        case RecordType::kCount24:
        case RecordType::kEntry24:
            return 3;
        case RecordType::kData32:
        case RecordType::kEntry32:
            return 4;
    }
    return 0;
}

std::uint32_t max_address(RecordType type) {
    const std::size_t bytes = address_bytes(type);
    return bytes >= 4 ? 0xFFFFFFFFu : (std::uint32_t{1} << (8 * bytes)) - 1;
}

bool is_data(RecordType type) {
    return type == RecordType::kData16 || type == RecordType::kData24 ||
           type == RecordType::kData32;
}
bool is_count(RecordType type) {
    return type == RecordType::kCount16 || type == RecordType::kCount24;
}
bool is_entry(RecordType type) {
    return type == RecordType::kEntry16 || type == RecordType::kEntry24 ||
           type == RecordType::kEntry32;
}

std::size_t max_data_bytes(RecordType type) {
    return 255 - address_bytes(type) - 1;
}

std::uint8_t checksum(const Record& record) {
    const std::size_t addr_bytes = address_bytes(record.type);
    unsigned sum = static_cast<unsigned>(addr_bytes + record.data.size() + 1);
    for (std::size_t i = 0; i < addr_bytes; ++i)
        sum += (record.address >> (8 * i)) & 0xFFu;
    for (std::uint8_t byte : record.data)
        sum += byte;
    return static_cast<std::uint8_t>(~sum & 0xFFu);
}

std::string format_record(const Record& record) {
    const std::size_t addr_bytes = address_bytes(record.type);
    if (record.address > max_address(record.type))
        throw std::invalid_argument(
            fmt::format("address 0x{:X} does not fit the {}-bit address field of S{}",
                        record.address, 8 * addr_bytes, static_cast<int>(record.type)));
    if (record.data.size() > max_data_bytes(record.type))
        throw std::invalid_argument(fmt::format("{} data bytes exceed the {} an S{} record holds",
                                                record.data.size(), max_data_bytes(record.type),
                                                static_cast<int>(record.type)));
    if (!record.data.empty() && (is_count(record.type) || is_entry(record.type)))
        throw std::invalid_argument(
            fmt::format("S{} records carry no data", static_cast<int>(record.type)));
    std::string out = fmt::format("S{}{:02X}", static_cast<int>(record.type),
                                  addr_bytes + record.data.size() + 1);
    out += fmt::format("{:0{}X}", record.address, 2 * addr_bytes);
    for (std::uint8_t byte : record.data)
        out += fmt::format("{:02X}", byte);
    out += fmt::format("{:02X}", checksum(record));
    return out;
}

Record parse_record(std::string_view text, const std::string& file, std::size_t line) {
    auto fail = [&](const std::string& problem) { throw SrecError(file, line, problem); };
    text = trim_right(text);
    if (text.empty() || text[0] != 'S')
        fail(text.empty() ? "empty record" : "record does not start with 'S'");
    if (text.size() < 2)
        fail("record type missing after 'S'");
    const int type_digit = text[1] - '0';
    if (!valid_type_digit(type_digit))
        fail(fmt::format("unknown record type S{}", text[1]));
    const auto type = static_cast<RecordType>(type_digit);

    std::vector<std::uint8_t> bytes;  // count, address, data, checksum
    for (std::size_t i = 2; i < text.size(); i += 2) {
        const int hi = hex_value(text[i]);
        if (hi < 0)
            fail(fmt::format("non-hex character {} at column {}", printable(text[i]), i + 1));
        if (i + 1 >= text.size())
            fail("odd number of hex digits");
        const int lo = hex_value(text[i + 1]);
        if (lo < 0)
            fail(fmt::format("non-hex character {} at column {}", printable(text[i + 1]), i + 2));
        bytes.push_back(static_cast<std::uint8_t>(hi * 16 + lo));
    }
    if (bytes.empty())
        fail("byte count missing");
    const std::size_t count = bytes[0];
    if (count != bytes.size() - 1)
        fail(fmt::format("byte count 0x{:02X} says {} bytes follow, the line has {}", count, count,
                         bytes.size() - 1));
    const std::size_t addr_bytes = address_bytes(type);
    if (count < addr_bytes + 1)
        fail(fmt::format("byte count 0x{:02X} is too short for S{} ({} address bytes + checksum)",
                         count, type_digit, addr_bytes));

    Record record;
    record.type = type;
    for (std::size_t i = 0; i < addr_bytes; ++i)
        record.address = (record.address << 8) | bytes[1 + i];
    record.data.assign(bytes.begin() + 1 + static_cast<std::ptrdiff_t>(addr_bytes),
                       bytes.end() - 1);
    const std::uint8_t expected = checksum(record);
    if (bytes.back() != expected)
        fail(fmt::format("checksum 0x{:02X}, expected 0x{:02X}", bytes.back(), expected));
    if (!record.data.empty() && (is_count(type) || is_entry(type)))
        fail(fmt::format("S{} record carries {} unexpected data bytes", type_digit,
                         record.data.size()));
    return record;
}

}  // namespace mitpar::srec
