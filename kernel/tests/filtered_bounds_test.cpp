#include <gtest/gtest.h>

#include <optional>

#include "tents/number/filtered.hpp"
#include "tents/number/rational.hpp"
#include "tie_difference.hpp"

// Regressions found by the Coq proofs of proofs/gappa (FilteredScaled.v).
namespace tents {
namespace {

// |exact - value| <= error with the exact value known as a Rational.
bool encloses(const Filtered& x, const Rational& exact) {
  return to_rational(x.value) - to_rational(x.error) <= exact &&
         exact <= to_rational(x.value) + to_rational(x.error);
}

// (1 - 2^-53) 2^-1022 = 2^-1022 - 2^-1075 is a tie that rounds up onto the smallest normal
// number: the rounded value is not below 2^-1022, yet it is 2^-1075 off. scaled() used to
// keep the bound 0 there (scaled_strict_test_unsound).
TEST(FilteredBounds, ScaledTieOntoTheSmallestNormalIsBounded) {
  const double x = 1.0 - 0x1p-53;
  const Filtered y = scaled(Filtered(x), power_of_two(-1022));
  EXPECT_EQ(y.value, 0x1p-1022);
  EXPECT_GT(y.error, 0.0);
  EXPECT_TRUE(encloses(y, to_rational(x) * to_rational(0x1p-1022)));
  EXPECT_TRUE(encloses(scaled(Filtered(-x), power_of_two(-1022)),
                       -to_rational(x) * to_rational(0x1p-1022)));
}

// 2^-1022 - (1 - 2^-53) 2^-1022 = 2^-1075 > 0: the shrunk side rounded onto 2^-1022 with
// bound 0 made the difference a certain 0.
TEST(FilteredBounds, SignOfDifferenceAcrossTheSmallestNormalTie) {
  test::expect_sign_of_difference_across_the_smallest_normal_tie<Filtered>();
}

// The named constants are the values the proofs use (check_constants.py compares the
// literals; this checks the compiled values).
TEST(FilteredBounds, ConstantsAreTheProvedValues) {
  using namespace filtered_detail;
  EXPECT_EQ(kUnitRoundoff, 0x1p-53);
  EXPECT_EQ(kUnderflow, 0x1p-1074);
  EXPECT_EQ(kInflate, 1.0 + 0x1p-49);
  EXPECT_EQ(kProductUnderflow, 0x1p-1071);
  EXPECT_EQ(kScaledUnderflow, 0x1p-1072);
}

}  // namespace
}  // namespace tents
