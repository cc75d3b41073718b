// The one number formatter against the C library's printf, the reference it
// promises to equal (%.Ng, %.Nf in the "C" locale), over values that stress
// rounding, exponents and the special values; and that the process locale
// does not change it.

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "util/number_format.hpp"

namespace {

using myofem::align_left;
using myofem::align_right;
using myofem::format_fixed;
using myofem::format_hex;
using myofem::format_number;

std::string printf_text(const char* format, int precision, double value) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, format, precision, value);
  return buffer;
}

std::vector<double> awkward_values() {
  std::vector<double> values = {0.0,     -0.0,   1.0,     -1.0,    0.1,    1.0 / 3.0, 2.5,     0.5,
                                1e-5,    1e-4,   9.9999999999995e-5, 123456789012.5, 1e15, 1e16, 1e17, 1e300,
                                5e-324,  2.225073858507201e-308,     std::numeric_limits<double>::max(),
                                M_PI,    -M_E,   999999999999.5,     0.000123456789012345,
                                std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  std::mt19937_64 random(15);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int i = 0; i < 2000; ++i) values.push_back(mantissa(random) * std::pow(10.0, exponent(random)));
  return values;
}

TEST(NumberFormat, GeneralEqualsPrintfAtEveryPrecision) {
  for (double value : awkward_values())
    for (int digits : {1, 4, 5, 9, 12, 17})
      ASSERT_EQ(format_number(value, digits), printf_text("%.*g", digits, value)) << value << " at " << digits;
}

TEST(NumberFormat, DefaultIsTwelveSignificantDigits) {
  EXPECT_EQ(format_number(0.1 + 0.2), "0.3");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.333333333333");
  EXPECT_EQ(format_number(-2.77e5), "-277000");
  EXPECT_EQ(format_number(1e-8), "1e-08");
}

TEST(NumberFormat, RoundTripDigitsReadBackTheSameDouble) {
  for (double value : awkward_values()) {
    if (!std::isfinite(value)) continue;
    EXPECT_EQ(std::strtod(format_number(value, myofem::round_trip_digits).c_str(), nullptr), value) << value;
  }
}

TEST(NumberFormat, FixedEqualsPrintf) {
  for (double value : awkward_values()) {
    if (std::abs(value) > 1e30) continue;  // %f of 1e300 is 300 digits: equal too, but not worth the time
    for (int decimals : {0, 1, 4, 9})
      ASSERT_EQ(format_fixed(value, decimals), printf_text("%.*f", decimals, value)) << value << " at " << decimals;
  }
}

TEST(NumberFormat, NotANumberKeepsItsSign) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(format_number(nan), printf_text("%.*g", 12, nan));
  EXPECT_EQ(format_number(-nan), printf_text("%.*g", 12, -nan));
}

TEST(NumberFormat, IgnoresTheProcessLocale) {
  // a locale with a decimal comma, where one is installed; else the test says so
  const char* comma_locales[] = {"de_DE.UTF-8", "fr_FR.UTF-8", "de_DE", "fr_FR"};
  const std::string before = std::setlocale(LC_NUMERIC, nullptr);
  const char* found = nullptr;
  for (const char* name : comma_locales)
    if (std::setlocale(LC_NUMERIC, name)) {
      found = name;
      break;
    }
  if (!found) GTEST_SKIP() << "no decimal-comma locale installed";
  EXPECT_EQ(printf_text("%.*g", 3, 2.5), "2,5") << "the locale " << found << " should print a comma";
  EXPECT_EQ(format_number(2.5), "2.5");
  EXPECT_EQ(format_fixed(2.5, 2), "2.50");
  std::setlocale(LC_NUMERIC, before.c_str());
}

TEST(NumberFormat, HexIsZeroPaddedLowercase) {
  EXPECT_EQ(format_hex(0xabcULL), "0000000000000abc");
  EXPECT_EQ(format_hex(0xfedcba9876543210ULL), "fedcba9876543210");
  EXPECT_EQ(format_hex(0x1fULL, 4), "001f");
}

TEST(NumberFormat, AlignRightPadsLikePrintfWidth) {
  EXPECT_EQ(align_right("1.5", 8), "     1.5");
  EXPECT_EQ(align_right("123456789", 4), "123456789");
  for (double value : {0.5, -1234.5678, 1e-7})
    EXPECT_EQ(align_right(format_fixed(value, 4), 12), [&] {
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, "%12.4f", value);
      return std::string(buffer);
    }());
}

TEST(NumberFormat, AlignLeftPadsLikePrintfMinusWidth) {
  for (const char* text : {"", "a", "process.cpu", "a.section.name.longer.than.the.field"}) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "%-28s|", text);
    EXPECT_EQ(align_left(text, 28) + "|", buffer) << text;
  }
}

TEST(NumberFormat, RefusesAnImpossiblePrecision) {
  EXPECT_THROW(format_number(1.0, 41), std::invalid_argument);
  EXPECT_THROW(format_fixed(1.0, -1), std::invalid_argument);
}

}  // namespace
