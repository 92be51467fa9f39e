#include "firmware/common/decimal_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace mitpar::firmware {
namespace {

std::string general(double value, int significant = 6) {
    char text[kDecimalTextCapacity];
    const std::size_t n = format_general(value, text, sizeof text, significant);
    EXPECT_EQ(n, std::strlen(text));
    return text;
}

std::string fixed(double value, int decimals, bool plus = false) {
    char text[kDecimalTextCapacity];
    const std::size_t n = format_fixed(value, decimals, text, sizeof text, plus);
    EXPECT_EQ(n, std::strlen(text));
    return text;
}

// What the C library's printf writes for `format`, one conversion of a double.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
std::string printf_of(const char* format, double value) {
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}
#pragma GCC diagnostic pop

bool parses(const std::string& text, double* out) {
    return parse_decimal(text.data(), text.size(), out);
}

// Every form strtod takes for a decimal number, with the value strtod gives to within
// one unit in the last place.
TEST(DecimalText, ParsesWhatStrtodParsesToTheLastPlace) {
    const char* const texts[] = {"0",
                                 "5",
                                 "-3",
                                 "+7",
                                 "0.025",
                                 "-.25",
                                 "2.",
                                 "1e-3",
                                 "+7E2",
                                 "1.5e+07",
                                 "0.050000000000000003",
                                 "0.0001",
                                 "10000",
                                 "123456789012345678901234567890",
                                 "0.000000000000000000000000123456789",
                                 "3.14159265358979323846264338327950288",
                                 "1e308",
                                 "2.2250738585072014e-308",
                                 "-0.0",
                                 "00012.5000"};
    for (const char* text : texts) {
        double value = 99.0;
        ASSERT_TRUE(parses(text, &value)) << text;
        const double expected = std::strtod(text, nullptr);
        EXPECT_LE(std::fabs(value - expected), std::fabs(expected) * 2.3e-16) << text;
    }
}

TEST(DecimalText, RefusesAnythingThatIsNotWhollyADecimalNumber) {
    const char* const texts[] = {"",    "-",     "+",   ".",     "e5",    "1e",
                                 "1e+", "1.2.3", " 1",  "1 ",    "1x",    "inf",
                                 "nan", "0x10",  "--1", "1e5.5", "1e400", "-1e400"};
    for (const char* text : texts) {
        double value = 99.0;
        EXPECT_FALSE(parses(text, &value)) << "'" << text << "'";
        EXPECT_EQ(value, 99.0) << text;  // untouched
    }
    double value = 0.0;
    EXPECT_FALSE(parse_decimal("12", 0, &value));  // the length is the text
    EXPECT_TRUE(parse_decimal("12x", 2, &value));
    EXPECT_EQ(value, 12.0);
}

TEST(DecimalText, GeneralFormatIsPrintfsPercentG) {
    const double values[] = {0.0,      1.0,     -1.0,  0.025,     0.05,     1e-4,      0.0001234,
                             100.0,    10000.0, 3.5,   12345.6,   123456.0, 1234567.0, 1e-5,
                             -2.5e-7,  1.5e7,   0.1,   2.0 / 3.0, 999999.4, 999999.6,  1e100,
                             4.2e-300, 5.0,     250.0, 0.3,       17.0,     0.96875};
    for (const double v : values) {
        EXPECT_EQ(general(v), printf_of("%g", v)) << v;
    }
    EXPECT_EQ(general(2.0 / 3.0, 3), "0.667");
    double back = 0.0;  // 17 digits: within the last place, so it reads back as the value
    ASSERT_TRUE(parses(general(2.0 / 3.0, 17), &back));
    EXPECT_LE(std::fabs(back - 2.0 / 3.0), 1.2e-16);
    EXPECT_EQ(general(INFINITY), "inf");
    EXPECT_EQ(general(-INFINITY), "-inf");
    EXPECT_EQ(general(NAN), "nan");
}

TEST(DecimalText, FixedFormatIsPrintfsPercentF) {
    const double values[] = {0.0,      1.0,          -1.0,   0.025,     3.14159265,
                             -2.71828, 12345.678901, 0.9996, -0.000049, 1234567.0,
                             0.5001,   99.99951,     1e-9,   42.0};
    for (const double v : values) {
        for (int decimals = 0; decimals <= 6; ++decimals) {
            char format[16];
            std::snprintf(format, sizeof format, "%%.%df", decimals);
            EXPECT_EQ(fixed(v, decimals), printf_of(format, v)) << v << " " << format;
            std::snprintf(format, sizeof format, "%%+.%df", decimals);
            EXPECT_EQ(fixed(v, decimals, true), printf_of(format, v)) << v << " " << format;
        }
    }
    EXPECT_EQ(fixed(1e30, 3), general(1e30));  // beyond 19 digits: the general form
}

// What the learner prints it reads back as the same value to 6 significant digits.
TEST(DecimalText, GeneralFormatReadsBack) {
    for (double v = 1.234567e-6; v < 1e9; v *= 3.7) {
        double back = 0.0;
        ASSERT_TRUE(parses(general(v), &back)) << v;
        EXPECT_NEAR(back, v, v * 5e-6) << v;
    }
}

TEST(DecimalText, TextIsCutShortToTheBuffer) {
    char text[5];
    EXPECT_EQ(format_fixed(12345.678, 3, text, sizeof text), 4u);
    EXPECT_STREQ(text, "1234");
    EXPECT_EQ(format_general(0.000123456, text, sizeof text), 4u);
    EXPECT_STREQ(text, "0.00");
    char one[1];
    EXPECT_EQ(format_general(1.0, one, sizeof one), 0u);
    EXPECT_STREQ(one, "");
}

}  // namespace
}  // namespace mitpar::firmware
