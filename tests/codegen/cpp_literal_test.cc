// Numbers as C++ literals: valid double literals that read back to the same double.
#include "codegen/cpp_literal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

namespace ftc::codegen {
namespace {

TEST(CppLiteral, IntegersGetAPoint) {
  EXPECT_EQ(CppDoubleLiteral(30.0), "30.0");
  EXPECT_EQ(CppDoubleLiteral(-2.0), "-2.0");
  EXPECT_EQ(CppDoubleLiteral(0.0), "0.0");
  EXPECT_EQ(CppDoubleLiteral(-0.0), "0.0");
  EXPECT_EQ(CppDoubleLiteral(1e-05), "1e-05");
  EXPECT_EQ(CppDoubleLiteral(1e22), "1e+22");
  EXPECT_EQ(CppDoubleLiteral(0.1075), "0.1075");
  EXPECT_EQ(CppDoubleLiteral(8.54858e-06), "8.54858e-06");
}

TEST(CppLiteral, RoundTripsExactly) {
  std::mt19937_64 rng(42);
  for (int k = 0; k < 100000; ++k) {
    double x;
    const std::uint64_t bits = rng();
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    const std::string s = CppDoubleLiteral(x);
    EXPECT_NE(s.find_first_of(".e"), std::string::npos) << s;
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), x) << s;
  }
  for (double x : {std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::denorm_min(), 0.1, 1.0 / 3.0}) {
    EXPECT_EQ(std::strtod(CppDoubleLiteral(x).c_str(), nullptr), x);
  }
}

TEST(CppLiteral, RejectsNonFinite) {
  EXPECT_THROW(CppDoubleLiteral(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(CppDoubleLiteral(std::nan("")), std::invalid_argument);
}

TEST(CppLiteral, Strings) {
  EXPECT_EQ(CppStringLiteral("paper_hexa"), "\"paper_hexa\"");
  EXPECT_EQ(CppStringLiteral("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_THROW(CppStringLiteral("a\nb"), std::invalid_argument);
}

}  // namespace
}  // namespace ftc::codegen
