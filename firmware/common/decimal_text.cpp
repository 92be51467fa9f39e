#include "firmware/common/decimal_text.hpp"

#include <cmath>
#include <cstdint>

namespace mitpar::firmware {

namespace {

// 10^0..10^22 are exact doubles: a product or quotient by one is rounded once.
constexpr double kExactPowers[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                   1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                   1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr int kLargestExactPower = 22;
// More significant digits than a uint64 holds only move the exponent.
constexpr int kMantissaDigits = 19;
constexpr std::uint64_t kPowersOfTen[] = {1ULL,
                                          10ULL,
                                          100ULL,
                                          1000ULL,
                                          10000ULL,
                                          100000ULL,
                                          1000000ULL,
                                          10000000ULL,
                                          100000000ULL,
                                          1000000000ULL,
                                          10000000000ULL,
                                          100000000000ULL,
                                          1000000000000ULL,
                                          10000000000000ULL,
                                          100000000000000ULL,
                                          1000000000000000ULL,
                                          10000000000000000ULL,
                                          100000000000000000ULL,
                                          1000000000000000000ULL};

// value * 10^exponent, in as few roundings as the exponent allows.
double scale(double value, int exponent) {
    while (exponent > kLargestExactPower && value != 0.0 && std::isfinite(value)) {
        value *= kExactPowers[kLargestExactPower];
        exponent -= kLargestExactPower;
    }
    while (exponent < -kLargestExactPower && value != 0.0) {
        value /= kExactPowers[kLargestExactPower];
        exponent += kLargestExactPower;
    }
    if (exponent > kLargestExactPower || exponent < -kLargestExactPower) {
        return value;  // already infinite or zero
    }
    return exponent >= 0 ? value * kExactPowers[exponent] : value / kExactPowers[-exponent];
}

bool is_digit(char c) {
    return c >= '0' && c <= '9';
}

// Appends to a NUL-terminated text, cutting it short at the buffer's end.
class Text {
  public:
    Text(char* out, std::size_t size) : out_(out), size_(size) { out_[0] = '\0'; }
    void put(char c) {
        if (length_ + 1 < size_) {
            out_[length_++] = c;
            out_[length_] = '\0';
        }
    }
    void put(const char* text) {
        for (; *text != '\0'; ++text) {
            put(*text);
        }
    }
    // `digits` decimal digits of `value`, with leading zeros.
    void put_digits(std::uint64_t value, int digits) {
        for (int i = digits - 1; i >= 0; --i) {
            put(static_cast<char>('0' + (value / kPowersOfTen[i]) % 10));
        }
    }
    void put_unsigned(std::uint64_t value) {
        int digits = 1;
        while (digits < kMantissaDigits && value >= kPowersOfTen[digits]) {
            ++digits;
        }
        if (value >= 10 * kPowersOfTen[kMantissaDigits - 1]) {
            put(static_cast<char>('0' + value / (10 * kPowersOfTen[kMantissaDigits - 1])));
            value %= 10 * kPowersOfTen[kMantissaDigits - 1];
            digits = kMantissaDigits;
        }
        put_digits(value, digits);
    }
    std::size_t length() const { return length_; }

  private:
    char* out_;
    std::size_t size_;
    std::size_t length_ = 0;
};

// Writes inf/nan as printf does; false for a finite value.
bool put_special(Text& text, double value) {
    if (std::isnan(value)) {
        text.put("nan");
        return true;
    }
    if (std::isinf(value)) {
        text.put(value < 0 ? "-inf" : "inf");
        return true;
    }
    return false;
}

// `magnitude` (> 0, finite) rounded to `significant` digits: the digits as an integer
// in [10^(significant-1), 10^significant) and the decimal exponent of the first.
struct Rounded {
    std::uint64_t digits;
    int exponent;
};
Rounded round_to_significant(double magnitude, int significant) {
    int exponent = 0;
    while (exponent < 308 && magnitude >= scale(1.0, exponent + 1)) {
        ++exponent;
    }
    while (exponent > -324 && magnitude < scale(1.0, exponent)) {
        --exponent;
    }
    for (;;) {
        const double scaled = scale(magnitude, significant - 1 - exponent);
        auto digits = static_cast<std::uint64_t>(scaled + 0.5);
        if (digits >= kPowersOfTen[significant]) {
            digits /= 10;  // rounded up to the next power of ten
            ++exponent;
        } else if (digits < kPowersOfTen[significant - 1] && exponent > -324) {
            --exponent;  // the power-of-ten comparison above was one off
            continue;
        }
        return {digits, exponent};
    }
}

}  // namespace

bool parse_decimal(const char* text, std::size_t length, double* out) {
    std::size_t i = 0;
    bool negative = false;
    if (i < length && (text[i] == '+' || text[i] == '-')) {
        negative = text[i] == '-';
        ++i;
    }
    std::uint64_t mantissa = 0;
    int significant = 0;  // digits in mantissa, leading zeros not counted
    int exponent = 0;
    bool any_digit = false;
    bool after_point = false;
    for (; i < length; ++i) {
        const char c = text[i];
        if (c == '.' && !after_point) {
            after_point = true;
            continue;
        }
        if (!is_digit(c)) {
            break;
        }
        any_digit = true;
        if (significant < kMantissaDigits) {
            if (mantissa != 0 || c != '0') {
                mantissa = mantissa * 10 + static_cast<std::uint64_t>(c - '0');
                ++significant;
            }
            exponent -= after_point ? 1 : 0;
        } else {
            exponent += after_point ? 0 : 1;  // beyond 19 digits only the magnitude counts
        }
    }
    if (!any_digit) {
        return false;
    }
    if (i < length && (text[i] == 'e' || text[i] == 'E')) {
        ++i;
        bool negative_exponent = false;
        if (i < length && (text[i] == '+' || text[i] == '-')) {
            negative_exponent = text[i] == '-';
            ++i;
        }
        if (i == length || !is_digit(text[i])) {
            return false;
        }
        int written = 0;
        for (; i < length && is_digit(text[i]); ++i) {
            if (written < 10000) {  // far beyond any double; stops the int overflowing
                written = written * 10 + (text[i] - '0');
            }
        }
        exponent += negative_exponent ? -written : written;
    }
    if (i != length) {
        return false;
    }
    const double value = scale(static_cast<double>(mantissa), exponent);
    if (!std::isfinite(value)) {
        return false;
    }
    *out = negative ? -value : value;
    return true;
}

std::size_t format_general(double value, char* out, std::size_t size, int significant) {
    Text text(out, size);
    if (put_special(text, value)) {
        return text.length();
    }
    significant = significant < 1 ? 1 : (significant > 17 ? 17 : significant);
    if (std::signbit(value)) {
        text.put('-');
        value = -value;
    }
    if (value == 0.0) {
        text.put('0');
        return text.length();
    }
    Rounded r = round_to_significant(value, significant);
    int shown = significant;  // digits left once trailing zeros go
    while (shown > 1 && r.digits % 10 == 0) {
        r.digits /= 10;
        --shown;
    }
    if (r.exponent >= -4 && r.exponent < significant) {
        if (r.exponent < 0) {
            text.put("0.");
            for (int z = -1; z > r.exponent; --z) {
                text.put('0');
            }
            text.put_digits(r.digits, shown);
        } else if (shown <= r.exponent + 1) {
            text.put_digits(r.digits, shown);
            for (int z = shown; z <= r.exponent; ++z) {
                text.put('0');
            }
        } else {
            const std::uint64_t split = kPowersOfTen[shown - 1 - r.exponent];
            text.put_digits(r.digits / split, r.exponent + 1);
            text.put('.');
            text.put_digits(r.digits % split, shown - 1 - r.exponent);
        }
        return text.length();
    }
    text.put_digits(r.digits / kPowersOfTen[shown - 1], 1);
    if (shown > 1) {
        text.put('.');
        text.put_digits(r.digits % kPowersOfTen[shown - 1], shown - 1);
    }
    text.put('e');
    text.put(r.exponent < 0 ? '-' : '+');
    const int magnitude = r.exponent < 0 ? -r.exponent : r.exponent;
    text.put_digits(static_cast<std::uint64_t>(magnitude), magnitude >= 100 ? 3 : 2);
    return text.length();
}

std::size_t format_fixed(double value, int decimals, char* out, std::size_t size, bool plus) {
    Text text(out, size);
    if (put_special(text, value)) {
        return text.length();
    }
    decimals = decimals < 0 ? 0 : (decimals > 9 ? 9 : decimals);
    const double magnitude = std::fabs(value);
    const double scaled = scale(magnitude, decimals);
    if (scaled >= 1e19) {
        return format_general(value, out, size);
    }
    const auto units = static_cast<std::uint64_t>(scaled + 0.5);
    if (std::signbit(value)) {
        text.put('-');
    } else if (plus) {
        text.put('+');
    }
    text.put_unsigned(units / kPowersOfTen[decimals]);
    if (decimals > 0) {
        text.put('.');
        text.put_digits(units % kPowersOfTen[decimals], decimals);
    }
    return text.length();
}

}  // namespace mitpar::firmware
