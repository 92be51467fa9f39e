// Real values to and from decimal text with fixed buffers and no heap. newlib's strtod
// and its printf's %g/%f/%e build their big integers with malloc, which the board
// refuses after start-up (board/ironics_iv3201a/syscalls.cpp); these do not. The
// results are those of strtod and printf to within one unit in the last place of the
// value (a tie may round the other way); the firmware prints at most 6 significant
// digits where it prints %g-style, and reads the operator's values, so that is plenty.
#pragma once

#include <cstddef>

namespace mitpar::firmware {

// The whole of `text` as a decimal number: [+|-]digits[.digits][(e|E)[+|-]digits], at
// least one digit before the exponent ("5", "-.25", "1e-3", "2.", "+7E2"). False for
// anything else, including spaces, "inf", "nan", hex, and values beyond the range of a
// double (a value below its smallest normal reads as 0).
bool parse_decimal(const char* text, std::size_t length, double* out);

// Like printf's %.<significant>g (1 <= significant <= 17): fixed notation for a decimal
// exponent in [-4, significant), exponential otherwise ("1e-05", "1.5e+07"), trailing
// zeros removed; "inf", "-inf", "nan". Writes a NUL-terminated text cut short to fit
// `size` (which must be at least 1) and returns its length.
std::size_t format_general(double value, char* out, std::size_t size, int significant = 6);

// Like printf's %.<decimals>f (0 <= decimals <= 9), with a leading '+' for a value without
// a minus sign when `plus` is set (%+.<decimals>f); -0 and what rounds to it keep theirs. A value
// too large for 19 digits is written as format_general writes it. NUL-terminated, cut short to fit;
// returns the length.
std::size_t format_fixed(double value, int decimals, char* out, std::size_t size,
                         bool plus = false);

// The largest text either formatter writes, with its NUL.
inline constexpr std::size_t kDecimalTextCapacity = 32;

}  // namespace mitpar::firmware
