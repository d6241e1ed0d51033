#pragma once
// Shared by the Filtered and DoubleWord tests: 2^-1022 - (1 - 2^-53) 2^-1022 = 2^-1075 > 0,
// whose shrunk side rounds by a tie onto 2^-1022; a bound left at 0 there made the
// difference a certain 0 (found by proofs/gappa). Either order: never 0, never the wrong sign.

#include <gtest/gtest.h>

#include <optional>

namespace tents::test {

template <class Number>
void expect_sign_of_difference_across_the_smallest_normal_tie() {
  const std::optional<int> s =
      certain_sign_of_difference(Number(0x1p-1022), 0, Number(1.0 - 0x1p-53), -1022);
  EXPECT_NE(s, std::optional<int>(0));
  EXPECT_NE(s, std::optional<int>(-1));
  const std::optional<int> t =
      certain_sign_of_difference(Number(1.0 - 0x1p-53), -1022, Number(0x1p-1022), 0);
  EXPECT_NE(t, std::optional<int>(0));
  EXPECT_NE(t, std::optional<int>(1));
}

}  // namespace tents::test
