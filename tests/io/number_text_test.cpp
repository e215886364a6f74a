// Number text: round-trip at 17 digits, rounding at fewer, integers.
#include "ricciquad/io/number_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace rq {
namespace {

TEST(NumberText, SeventeenDigitsReadBackTheSameDouble) {
  for (double x : {M_PI, -1.0 / 3, 1e-300, 6.02214076e23, 0.1}) {
    std::string s;
    append_real(s, x, 17);
    EXPECT_EQ(std::stod(s), x) << s;
  }
}

TEST(NumberText, FewerDigitsRoundAndIntegersAreExact) {
  std::string s;
  append_real(s, M_PI, 7);
  EXPECT_EQ(s, "3.141593");
  s.clear();
  append_integer(s, -1234567890123LL);
  EXPECT_EQ(s, "-1234567890123");
}

}  // namespace
}  // namespace rq
