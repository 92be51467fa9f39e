// The servo's answer to the `status` console command, written into a caller's buffer:
// no heap, bounded, always NUL-terminated, truncation reported.
#pragma once

#include <cstddef>

#include "firmware/servo/servo_status.hpp"

namespace mitpar::firmware::servo {

struct FormatResult {
    std::size_t length = 0;  // characters written, without the NUL
    bool truncated = false;  // the text did not fit; it ends with kTruncationMark
};

inline constexpr char kTruncationMark[] = "...\n";

// Buffers smaller than kTruncationMark only get as much of it as fits.
FormatResult format_status(const ServoStatus& status, char* buffer, std::size_t size);

}  // namespace mitpar::firmware::servo
