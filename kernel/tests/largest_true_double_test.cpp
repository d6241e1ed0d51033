// largest_true_double on its own, with predicates whose answer is known, across spans of
// doubles that no mesh of reasonable size reaches (the pitcher relies on it for every apex).

#include "largest_true_double.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace tents {
namespace {

const double kDenorm = std::numeric_limits<double>::denorm_min();

double up(double x) {
  return std::nextafter(x, HUGE_VAL);
}
double down(double x) {
  return std::nextafter(x, -HUGE_VAL);
}

// True on [low, high]; counts its calls and throws past a bound that no search over 64-bit
// keys needs, so that a search that loops fails instead of hanging.
struct Interval {
  double low;
  double high;
  int* calls;
  bool operator()(double t) const {
    if (std::isnan(t)) throw std::logic_error("the search asked about NaN");
    if (++*calls > 400) throw std::runtime_error("the search does not terminate");
    return t >= low && t <= high;
  }
};

struct Search {
  int calls = 0;
  std::optional<double> operator()(double floor, double ceiling, double hint, double low,
                                   double high) {
    calls = 0;
    return largest_true_double(Interval{low, high, &calls}, floor, ceiling, hint);
  }
};

// Without a hint: one call at the ceiling, one at the floor, a bisection of the keys.
constexpr int kBisectionCalls = 2 + 64;
// With a hint: doubling steps and a bisection, twice at most, plus the probes.
constexpr int kBoundedCalls = 3 * 64 + 17 + 48 + 2;

TEST(OrderedKey, NumericOrderWithoutWrapping) {
  const double values[] = {-HUGE_VAL, -DBL_MAX, -1e300, -1.0,    -kDenorm, 0.0,
                           kDenorm,   1.0,      1e300,  DBL_MAX, HUGE_VAL};
  for (std::size_t i = 0; i + 1 < std::size(values); ++i) {
    EXPECT_LT(ordered_key(values[i]), ordered_key(values[i + 1])) << values[i];
  }
  for (const double x : values) EXPECT_EQ(from_ordered_key(ordered_key(x)), x);
  EXPECT_EQ(ordered_key(-0.0), ordered_key(0.0));
  EXPECT_EQ(ordered_key(up(1.0)), ordered_key(1.0) + 1);
  EXPECT_EQ(ordered_key(-kDenorm) + 1, ordered_key(0.0));
  // Even the infinities stay 2^52 away from the ends of the key range: [2^52, 2^64 - 2^52].
  EXPECT_EQ(ordered_key(-HUGE_VAL), OrderedKey{1} << 52);
  EXPECT_EQ(ordered_key(HUGE_VAL), OrderedKey{0xfff0000000000000});
  // The widest span: more than 2^63 keys, and the midpoint does not wrap.
  const OrderedKey lo = ordered_key(-DBL_MAX), hi = ordered_key(DBL_MAX);
  EXPECT_GT(hi - lo, OrderedKey{1} << 63);
  EXPECT_EQ(from_ordered_key(middle_key(lo, hi)), 0.0);
}

TEST(LargestTrueDouble, WholeRangeOfDoublesWithoutAHint) {
  Search search;
  for (const double hint : {double(NAN), HUGE_VAL, -HUGE_VAL}) {
    EXPECT_EQ(search(-DBL_MAX, DBL_MAX, hint, -HUGE_VAL, HUGE_VAL), DBL_MAX);
    EXPECT_LE(search.calls, kBisectionCalls);
    EXPECT_EQ(search(-DBL_MAX, DBL_MAX, hint, -HUGE_VAL, 1e-300), 1e-300);
    EXPECT_LE(search.calls, kBisectionCalls);
    EXPECT_EQ(search(-DBL_MAX, DBL_MAX, hint, -HUGE_VAL, -DBL_MAX), -DBL_MAX);
    EXPECT_LE(search.calls, kBisectionCalls);
    const double just_above = up(-1e300);
    EXPECT_EQ(search(-1e300, 1e300, hint, -HUGE_VAL, just_above), just_above);
    EXPECT_LE(search.calls, kBisectionCalls);
  }
}

TEST(LargestTrueDouble, HintsAnywhereFindTheSameDouble) {
  Search search;
  for (const double hint : {-DBL_MAX, -1e300, -1.0, 0.0, 0.5, up(0.5), 1e300, DBL_MAX, 7.0}) {
    EXPECT_EQ(search(-1e300, 1e300, hint, -HUGE_VAL, 0.5), 0.5) << hint;
    EXPECT_LE(search.calls, kBoundedCalls) << hint;
  }
}

TEST(LargestTrueDouble, SubnormalsAndSignedZeros) {
  Search search;
  for (const double hint : {double(NAN), 0.0, kDenorm, 1.0}) {
    EXPECT_EQ(search(-1.0, 1.0, hint, -HUGE_VAL, kDenorm), kDenorm);
    EXPECT_EQ(search(-1.0, 1.0, hint, -HUGE_VAL, 3 * kDenorm), 3 * kDenorm);
    EXPECT_EQ(search(-1.0, 1.0, hint, -HUGE_VAL, -kDenorm), -kDenorm);
    const auto zero = search(-1.0, 1.0, hint, -HUGE_VAL, -0.0);
    ASSERT_TRUE(zero);
    EXPECT_EQ(*zero, 0.0);
    EXPECT_EQ(search(-0.0, 0.0, hint, -HUGE_VAL, HUGE_VAL), 0.0);
    EXPECT_EQ(search(-1.0, 1.0, hint, -HUGE_VAL, DBL_MIN), DBL_MIN);
    EXPECT_EQ(search(-1.0, 1.0, hint, -HUGE_VAL, down(DBL_MIN)), down(DBL_MIN));
    EXPECT_LE(search.calls, kBoundedCalls);
  }
}

TEST(LargestTrueDouble, IntervalsOfOneDouble) {
  Search search;
  for (const double x : {1.0, -1e-310, 1e300, 0.1}) {
    // The interval is the one double x; the hint points at it, or anywhere else.
    EXPECT_EQ(search(-1e301, 1e301, x, x, x), x);
    EXPECT_EQ(search(x, x, NAN, x, x), x);
    EXPECT_EQ(search(x, x, NAN, up(x), HUGE_VAL), std::nullopt);
    EXPECT_EQ(search(x, 1e301, NAN, x, x), x);         // at the floor
    EXPECT_EQ(search(-1e301, x, NAN, x, x), x);        // at the ceiling
    EXPECT_EQ(search(-1e301, 1e301, up(x), x, x), x);  // one double above the hint
    EXPECT_LE(search.calls, kBoundedCalls);
  }
}

TEST(LargestTrueDouble, IntervalAboveTheFloorWithoutAGuess) {
  // No anchor holds: the probes must still find an interval that is not tiny.
  Search search;
  EXPECT_EQ(search(-1e300, 1e300, NAN, 1e100, 1e299), 1e299);
  EXPECT_EQ(search(0.0, 1.0, NAN, 0.25, 0.75), 0.75);
  EXPECT_EQ(search(0.0, 1.0, NAN, 1e-200, 1e-100), 1e-100);  // tiny in value, wide in keys
  EXPECT_LE(search.calls, kBoundedCalls);
  EXPECT_EQ(search(0.0, 1.0, NAN, 2.0, 3.0), std::nullopt);
  EXPECT_LE(search.calls, kBoundedCalls);
  EXPECT_EQ(search(0.0, 10.0, 2.5, 2.0, 3.0), 3.0);
  EXPECT_EQ(search(0.0, 10.0, 3.5, 2.0, down(3.0)), down(3.0));
}

TEST(LargestTrueDouble, EmptyOrNaNRangeAsksNothing) {
  Search search;
  EXPECT_EQ(search(1.0, 0.0, 0.5, -HUGE_VAL, HUGE_VAL), std::nullopt);
  EXPECT_EQ(search(NAN, 1.0, 0.5, -HUGE_VAL, HUGE_VAL), std::nullopt);
  EXPECT_EQ(search(0.0, NAN, 0.5, -HUGE_VAL, HUGE_VAL), std::nullopt);
  EXPECT_EQ(search.calls, 0);
}

TEST(LargestTrueDouble, NotAnIntervalGivesALocalTop) {
  // True on [0, 1] and on [2, 3]: whatever is returned holds and its next double does not.
  int calls = 0;
  auto twice = [&](double t) {
    ++calls;
    return (t >= 0.0 && t <= 1.0) || (t >= 2.0 && t <= 3.0);
  };
  for (const double hint : {double(NAN), 0.5, 1.5, 2.5, 10.0}) {
    calls = 0;
    const auto found = largest_true_double(twice, 0.0, 2.5, hint);
    ASSERT_TRUE(found) << hint;
    EXPECT_TRUE(twice(*found));
    if (*found != 2.5) {
      EXPECT_FALSE(twice(up(*found))) << hint;
    }
    EXPECT_LE(calls, kBoundedCalls + 1);
  }
}

}  // namespace
}  // namespace tents
