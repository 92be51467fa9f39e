#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mitpar::srec {

// Motorola S-record types (S4 is reserved and rejected).
enum class RecordType : std::uint8_t {
    kHeader = 0,   // S0: header text, address 0
    kData16 = 1,   // S1
    kData24 = 2,   // S2
    kData32 = 3,   // S3
    kCount16 = 5,  // S5: number of S1/S2/S3 records in the address field
    kCount24 = 6,  // S6
    kEntry32 = 7,  // S7: termination with start address
    kEntry24 = 8,  // S8
    kEntry16 = 9,  // S9
};

struct Record {
    RecordType type = RecordType::kHeader;
    std::uint32_t address = 0;
    std::vector<std::uint8_t> data;

    bool operator==(const Record&) const = default;
};

// Bytes in the address field of a record type (2, 3 or 4).
std::size_t address_bytes(RecordType type);
// Largest address the type's address field can hold.
std::uint32_t max_address(RecordType type);
bool is_data(RecordType type);
bool is_count(RecordType type);
bool is_entry(RecordType type);
// Largest data payload a record of this type can carry (the count byte is 8 bits).
std::size_t max_data_bytes(RecordType type);

// Ones' complement of the low byte of the sum of count, address and data bytes.
std::uint8_t checksum(const Record& record);

// "S1130000...cs" without a line ending. Throws std::invalid_argument if the record
// does not fit its type (address too wide, payload too long, data on a count record).
std::string format_record(const Record& record);

// Parses one line (trailing CR/LF/whitespace allowed). Throws SrecError naming
// `file` and `line` and what was wrong (non-hex, length, checksum, type).
Record parse_record(std::string_view text, const std::string& file, std::size_t line);

}  // namespace mitpar::srec
