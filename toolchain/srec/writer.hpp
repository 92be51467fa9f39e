#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>

#include "toolchain/srec/image.hpp"

namespace mitpar::srec {

// Address field width of the data records; the termination record matches
// (S1+S9, S2+S8, S3+S7).
enum class AddressWidth { k16 = 16, k24 = 24, k32 = 32 };

struct WriteOptions {
    AddressWidth width = AddressWidth::k32;
    std::size_t bytes_per_record = 32;  // data bytes per S1/S2/S3 line
    bool write_count = true;            // S5 (or S6 beyond 65535 records)
    std::string line_end = "\n";
};

// Smallest width that holds every data byte and the entry address.
AddressWidth smallest_width(const Image& image);

// S0 (if the image has a header), data, count, termination (entry 0 if none).
// Throws std::invalid_argument if the image does not fit the chosen width or the
// record length is impossible.
std::string write_srec(const Image& image, const WriteOptions& options = {});
void write_srec(std::ostream& out, const Image& image, const WriteOptions& options = {});

}  // namespace mitpar::srec
