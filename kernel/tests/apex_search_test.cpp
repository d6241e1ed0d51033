// The apex search on its own, with predicates whose answer is known, across spans of times
// that no mesh of reasonable size reaches (the pitcher relies on it for every apex).

#include "apex_search.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace tents {
namespace {

// Causal on [low, high]; counts the decisions and gives up (throws) after a bound that a
// search over 64-bit keys never needs, so that a search that loops fails instead of hanging.
struct Interval {
  double low;
  double high;
  int* calls;
  bool operator()(double t) const {
    if (++*calls > 2000) throw std::runtime_error("the search does not terminate");
    return t >= low && t <= high;
  }
};

std::optional<double> search(double floor, double ceiling, ApexWindow guess, double low,
                             double high, int* calls) {
  return highest_causal_time(floor, ceiling, guess, Interval{low, high, calls});
}

const ApexWindow kNoGuess{NAN, NAN};

TEST(OrderedKey, NumericOrderWithoutWrapping) {
  const double denorm = std::numeric_limits<double>::denorm_min();
  const double values[] = {-HUGE_VAL, -DBL_MAX, -1e300, -1.0,    -denorm, 0.0,
                           denorm,    1.0,      1e300,  DBL_MAX, HUGE_VAL};
  for (std::size_t i = 0; i + 1 < std::size(values); ++i) {
    EXPECT_LT(ordered_key(values[i]), ordered_key(values[i + 1])) << values[i];
  }
  for (const double x : values) EXPECT_EQ(from_ordered_key(ordered_key(x)), x);
  EXPECT_EQ(ordered_key(-0.0), ordered_key(0.0));
  // Neighbouring doubles have neighbouring keys, across zero too.
  EXPECT_EQ(ordered_key(std::nextafter(1.0, 2.0)), ordered_key(1.0) + 1);
  EXPECT_EQ(ordered_key(-denorm) + 1, ordered_key(0.0));
  // Even the infinities stay 2^52 away from the ends of the key range: [2^52, 2^64 - 2^52].
  EXPECT_EQ(ordered_key(-HUGE_VAL), OrderedKey{1} << 52);
  EXPECT_EQ(ordered_key(HUGE_VAL), OrderedKey{0xfff0000000000000});
}

TEST(ApexSearch, ClimbsFromTheFloorAcrossTheWholeRangeOfDoubles) {
  // No guess: the search starts at the floor and climbs about 2^64 keys to the ceiling.
  int calls = 0;
  EXPECT_EQ(search(-1e300, 1e300, kNoGuess, -HUGE_VAL, HUGE_VAL, &calls), 1e300);
  EXPECT_LT(calls, 200);
  calls = 0;
  EXPECT_EQ(search(-DBL_MAX, DBL_MAX, kNoGuess, -HUGE_VAL, HUGE_VAL, &calls), DBL_MAX);
  calls = 0;
  EXPECT_EQ(search(-1e300, 1e300, kNoGuess, -HUGE_VAL, 1e299, &calls), 1e299);
  calls = 0;
  const double just_above = std::nextafter(-1e300, 0.0);
  EXPECT_EQ(search(-1e300, 1e300, kNoGuess, -HUGE_VAL, just_above, &calls), just_above);
}

TEST(ApexSearch, DescendsFromAGuessAtTheCeilingToTheFloor) {
  int calls = 0;
  const ApexWindow at_ceiling{-1e300, 1e300};
  EXPECT_EQ(search(-1e300, 1e300, at_ceiling, -HUGE_VAL, -1e299, &calls), -1e299);
  EXPECT_LT(calls, 200);
  calls = 0;
  EXPECT_EQ(search(-1e300, 1e300, at_ceiling, -HUGE_VAL, -1e300, &calls), -1e300);
  calls = 0;
  EXPECT_EQ(search(-1e300, 1e300, at_ceiling, 2e300, HUGE_VAL, &calls), std::nullopt);
}

TEST(ApexSearch, NonFiniteGuessIsNotAStartingPoint) {
  // The true top is 0.5; the guess says +inf, -inf or nothing: the answer is the same exact
  // double, and it is found in a bounded number of decisions.
  for (const ApexWindow guess : {ApexWindow{NAN, NAN}, ApexWindow{-HUGE_VAL, HUGE_VAL},
                                 ApexWindow{-HUGE_VAL, -HUGE_VAL}, ApexWindow{NAN, HUGE_VAL}}) {
    int calls = 0;
    EXPECT_EQ(search(-1e300, 1e300, guess, -HUGE_VAL, 0.5, &calls), 0.5);
    EXPECT_LT(calls, 300);
  }
}

TEST(ApexSearch, IntervalAboveTheFloorFoundWithoutAGuess) {
  // Not causal at the floor, and no usable guess: the search must still find the interval
  // when it is not tiny, anywhere in the range.
  int calls = 0;
  EXPECT_EQ(search(-1e300, 1e300, kNoGuess, 1e100, 1e299, &calls), 1e299);
  calls = 0;
  EXPECT_EQ(search(0.0, 1.0, kNoGuess, 0.25, 0.75, &calls), 0.75);
  calls = 0;
  EXPECT_EQ(search(0.0, 1.0, kNoGuess, 2.0, 3.0, &calls), std::nullopt);
  EXPECT_LT(calls, 300);
}

TEST(ApexSearch, GuessedWindowAboveTheFloor) {
  int calls = 0;
  EXPECT_EQ(search(0.0, 10.0, ApexWindow{2.0, 3.0}, 2.0, 3.0, &calls), 3.0);
  calls = 0;
  const double below_three = std::nextafter(3.0, 0.0);
  EXPECT_EQ(search(0.0, 10.0, ApexWindow{2.0, 3.0}, 2.0, below_three, &calls), below_three);
}

TEST(ApexSearch, AnswerIsTheLargestCausalDouble) {
  for (const double top :
       {1.0, std::nextafter(1.0, 0.0), std::nextafter(1.0, 2.0), 1e-310, -1e-310, 0.0}) {
    int calls = 0;
    const auto found = search(-1.0, 2.0, ApexWindow{-1.0, 1.0}, -HUGE_VAL, top, &calls);
    ASSERT_TRUE(found);
    EXPECT_EQ(*found, top);
  }
}

}  // namespace
}  // namespace tents
