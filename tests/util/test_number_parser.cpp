// util::NumberParser: whole-text, locale-free parsing with an optional leading '+'; decimal
// results are checked bit for bit against glibc's strtod (correctly rounded) as the truth.
#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "ompl_deform/util/NumberParser.h"

namespace ompl_deform::util {
namespace {

using Status = NumberParser::Status;

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

Status parsed(const std::string& text, double& v, bool nonFinite = false, bool hex = false) {
  v = -12345.0;
  return NumberParser::parseDouble(text, v, nonFinite, hex);
}

TEST(NumberParser, EdgeCasesOfDoubles) {
  double v = 0;
  EXPECT_EQ(parsed("+1", v), Status::Ok);
  EXPECT_EQ(v, 1.0);
  EXPECT_EQ(parsed("-0", v), Status::Ok);
  EXPECT_EQ(v, 0.0);
  EXPECT_TRUE(std::signbit(v));
  EXPECT_EQ(parsed("1e400", v), Status::OutOfRange);
  EXPECT_EQ(parsed("-1e400", v), Status::OutOfRange);
  EXPECT_EQ(parsed("1e-400", v), Status::OutOfRange);
  EXPECT_EQ(v, -12345.0) << "value changed on failure";
  EXPECT_EQ(parsed("nan", v), Status::NotFinite);
  EXPECT_EQ(parsed("inf", v), Status::NotFinite);
  EXPECT_EQ(parsed("-infinity", v), Status::NotFinite);
  EXPECT_EQ(v, -12345.0);
  for (const char* bad :
       {"0x10", " 1", "1 ", "", "+", "-", "++1", "+-1", "1.5x", "1,5", "e5", "1e", "--1", "0x"})
    EXPECT_EQ(parsed(bad, v), Status::NotANumber) << "'" << bad << "'";
  EXPECT_EQ(parsed("4.9406564584124654e-324", v), Status::Ok);  // subnormal
  EXPECT_EQ(v, std::numeric_limits<double>::denorm_min());
}

TEST(NumberParser, NonFiniteAndHexOnlyWhenAsked) {
  double v = 0;
  EXPECT_EQ(parsed("nan", v, true), Status::Ok);
  EXPECT_TRUE(std::isnan(v));
  EXPECT_EQ(parsed("-inf", v, true), Status::Ok);
  EXPECT_EQ(v, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(parsed("0x10", v, false, true), Status::Ok);
  EXPECT_EQ(v, 16.0);
  EXPECT_EQ(parsed("-0x1.8p+1", v, false, true), Status::Ok);
  EXPECT_EQ(v, -3.0);
  EXPECT_EQ(parsed("+0x1p-2", v, false, true), Status::Ok);
  EXPECT_EQ(v, 0.25);
  EXPECT_EQ(parsed("0x-1p0", v, false, true), Status::NotANumber);
  EXPECT_EQ(parsed("1.25", v, false, true), Status::Ok);  // decimal still read
  EXPECT_EQ(v, 1.25);
  // Every double printed with %a reads back bitwise.
  std::mt19937_64 rng(7);
  for (int i = 0; i < 2000; ++i) {
    std::uint64_t b = rng();
    double x;
    std::memcpy(&x, &b, sizeof x);
    if (!std::isfinite(x)) continue;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%a", x);
    ASSERT_EQ(parsed(buf, v, false, true), Status::Ok) << buf;
    ASSERT_EQ(bits(v), bits(x)) << buf;
  }
}

TEST(NumberParser, DecimalTextGivesTheSameDoubleAsStrtod) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> digits(1, 17), count(1, 25), digit(0, 9), exponent(-330, 310);
  for (int i = 0; i < 20000; ++i) {
    char buf[64];
    if (i % 2) {  // a random double as printf writes it
      std::uint64_t b = rng();
      double x;
      std::memcpy(&x, &b, sizeof x);
      if (!std::isfinite(x)) continue;
      std::snprintf(buf, sizeof buf, "%.*g", digits(rng), x);
    } else {  // random digits, point and exponent (also halfway and out-of-range cases)
      std::string t = (i % 4) ? "-" : "";
      const int n = count(rng), point = std::uniform_int_distribution<int>(0, n)(rng);
      for (int k = 0; k < n; ++k) t += (k == point ? "." : "") + std::to_string(digit(rng));
      t += "e" + std::to_string(exponent(rng));
      std::snprintf(buf, sizeof buf, "%s", t.c_str());
    }
    errno = 0;
    const double truth = std::strtod(buf, nullptr);
    const bool range = errno == ERANGE && (truth == 0 || std::isinf(truth));
    double v = 0;
    const Status s = NumberParser::parseDouble(buf, v);
    if (range) {
      EXPECT_EQ(s, Status::OutOfRange) << buf;
      continue;
    }
    ASSERT_EQ(s, Status::Ok) << buf;
    ASSERT_EQ(bits(v), bits(truth)) << buf;
  }
}

TEST(NumberParser, Integers) {
  long long v = 7;
  EXPECT_EQ(NumberParser::parseInteger("+12", v), Status::Ok);
  EXPECT_EQ(v, 12);
  EXPECT_EQ(NumberParser::parseInteger("-9223372036854775808", v), Status::Ok);
  EXPECT_EQ(v, std::numeric_limits<long long>::min());
  EXPECT_EQ(NumberParser::parseInteger("9223372036854775808", v), Status::OutOfRange);
  for (const char* bad : {"", " 1", "1 ", "1.0", "0x10", "1e3", "+", "+-1", "12a"})
    EXPECT_EQ(NumberParser::parseInteger(bad, v), Status::NotANumber) << "'" << bad << "'";
  unsigned long long u = 0;
  EXPECT_EQ(NumberParser::parseUnsigned("18446744073709551615", u), Status::Ok);
  EXPECT_EQ(u, std::numeric_limits<unsigned long long>::max());
  EXPECT_EQ(NumberParser::parseUnsigned("18446744073709551616", u), Status::OutOfRange);
  EXPECT_EQ(NumberParser::parseUnsigned("-1", u), Status::NotANumber);
  EXPECT_EQ(NumberParser::parseUnsigned("+5", u), Status::Ok);
  EXPECT_EQ(u, 5u);
}

TEST(NumberParser, NextTokenSplitsOnSpacesTabsAndCarriageReturns) {
  std::string_view rest = "  12\t-3.5  x\r";
  EXPECT_EQ(NumberParser::nextToken(rest), "12");
  EXPECT_EQ(NumberParser::nextToken(rest), "-3.5");
  EXPECT_EQ(NumberParser::nextToken(rest), "x");
  EXPECT_EQ(NumberParser::nextToken(rest), "");
  EXPECT_TRUE(rest.empty());
}

}  // namespace
}  // namespace ompl_deform::util
