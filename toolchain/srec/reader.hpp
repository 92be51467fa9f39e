#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "toolchain/srec/image.hpp"
#include "toolchain/srec/record.hpp"

namespace mitpar::srec {

// One record as read, with the line it came from (for error messages and the loader).
struct NumberedRecord {
    std::size_t line = 0;
    Record record;
};

// The records of a file in file order. Blank lines are skipped but counted.
struct SrecFile {
    std::string name;
    std::vector<NumberedRecord> records;
    std::size_t line_count = 0;
};

// Addresses [base, base + size) that an image must fit, e.g. a board's RAM.
struct MemoryWindow {
    std::uint32_t base = 0;
    std::uint64_t size = std::uint64_t{1} << 32;
};

struct ReadOptions {
    std::optional<MemoryWindow> window;
    bool require_entry = true;  // demand exactly one S7/S8/S9
};

// Syntax of every line (hex, length, checksum, type). Throws SrecError.
SrecFile read_records(std::istream& in, const std::string& name);
SrecFile read_records_file(const std::string& path);

// File structure and addresses: header first, one count record that matches, one
// termination record last, data within its type's address space and the window, no
// overlapping data. Throws SrecError naming the offending line.
Image build_image(const SrecFile& file, const ReadOptions& options = {});

// read_records_file + build_image.
Image read_image_file(const std::string& path, const ReadOptions& options = {});

}  // namespace mitpar::srec
