#include "skyleaf/core/csv_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

namespace skyleaf {
namespace {

std::string printf_9g(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// The cells' text is a file format: to_chars must spell every double as %.9g did.
TEST(CsvFormat, NumbersAreSpelledAsPrintfPercentNineG) {
  std::mt19937_64 rng(15);
  std::uniform_int_distribution<uint64_t> bits;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 200000; ++i) {
    double v;
    if (i % 2 == 0) {
      const uint64_t b = bits(rng);
      std::memcpy(&v, &b, sizeof v);  // any bit pattern: denormals, huge, tiny
      if (std::isnan(v)) continue;
    } else {
      v = unit(rng) * std::pow(10.0, static_cast<double>(i % 40 - 20));  // typical magnitudes
    }
    ASSERT_EQ(csv_number(v), printf_9g(v == 0.0 ? 0.0 : v)) << i;
  }
  for (double v : {0.0, 1.0, 0.1, 1e-5, 123456789.0, 1234567890.0, 0.000123456789, 999999999.5,
                   std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min(),
                   std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()})
    for (double s : {1.0, -1.0}) EXPECT_EQ(csv_number(s * v), printf_9g(s * v == 0.0 ? 0.0 : s * v)) << v;
}

TEST(CsvFormat, MinusZeroIsZeroAndNaNIsAnEmptyCell) {
  EXPECT_EQ(csv_number(-0.0), "0");
  EXPECT_EQ(csv_number(std::numeric_limits<double>::quiet_NaN()), "");
  std::string row = "a,";
  append_csv_number(row, std::numeric_limits<double>::quiet_NaN());
  append_csv_number(row, 2.5);
  EXPECT_EQ(row, "a,2.5");
}

}  // namespace
}  // namespace skyleaf
