// The printf family the firmware formats text with: integers, characters and strings
// only. newlib's full printf links its floating-point conversions (dtoa, whose big
// integers come from the heap) even when no format asks for one; its integer-only
// twins (iprintf, vsniprintf) leave them out. Real values go through decimal_text.hpp
// and are printed as strings. On the host the C library's own printf does the same.
#pragma once

#include <cstdarg>
#include <cstddef>
#include <cstdio>

#if defined(__NEWLIB__)
// newlib declares these only outside strict ISO modes (-std=c++20 is one).
extern "C" int vsniprintf(char* out, std::size_t size, const char* format, std::va_list args);
extern "C" int viprintf(const char* format, std::va_list args);
#endif

namespace mitpar::firmware {

__attribute__((format(printf, 3, 0))) inline int vformat_text(char* out, std::size_t size,
                                                              const char* format,
                                                              std::va_list args) {
#if defined(__NEWLIB__)
    return vsniprintf(out, size, format, args);
#else
    return std::vsnprintf(out, size, format, args);
#endif
}

__attribute__((format(printf, 3, 4))) inline int format_text(char* out, std::size_t size,
                                                             const char* format, ...) {
    std::va_list args;
    va_start(args, format);
    const int written = vformat_text(out, size, format, args);
    va_end(args);
    return written;
}

// To stdout (on the board the console, synchronously: start-up and last-resort text).
__attribute__((format(printf, 1, 2))) inline int print_text(const char* format, ...) {
    std::va_list args;
    va_start(args, format);
#if defined(__NEWLIB__)
    const int written = viprintf(format, args);
#else
    const int written = std::vprintf(format, args);
#endif
    va_end(args);
    return written;
}

}  // namespace mitpar::firmware
