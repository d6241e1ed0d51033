// The shortcuts the pitcher takes for speed (issue 14) give the same numbers as the plain
// forms they replace: the tents stay the same, bit for bit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <span>
#include <utility>
#include <vector>

#include "indexed_heap.hpp"
#include "tents/pitch/apex_guess.hpp"

namespace tents {
namespace {

bool same_long_double(long double a, long double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return a == b && std::signbit(a) == std::signbit(b);
}

bool same_double(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return a == b && std::signbit(a) == std::signbit(b);
}

// Across and beyond the range where the product of two double powers is used, and for
// values whose products overflow, underflow into the subnormal long doubles, or are zero.
TEST(PitcherSpeed, WidePowerOfTwoIsLdexp) {
  const long double big = std::numeric_limits<long double>::max();
  const long double tiny = std::numeric_limits<long double>::min();
  const std::vector<long double> values{1.0L,
                                        -1.5L,
                                        0.0L,
                                        -0.0L,
                                        0.1L,
                                        -3.0e300L,
                                        1.0e-300L,
                                        big,
                                        big / 3.0L,
                                        tiny,
                                        tiny * 0.75L,
                                        -tiny / 1e10L,
                                        std::numeric_limits<long double>::infinity()};
  for (int k = -2300; k <= 2300; ++k) {
    const WidePowerOfTwo power(k);
    for (long double x : values) {
      ASSERT_TRUE(same_long_double(power.times(x), std::ldexp(x, k))) << "k = " << k;
    }
  }
  // At the ends of the long double range, where the fallback runs.
  for (int k : {-16500, -16445, -16382, 16383, 16384, 20000}) {
    const WidePowerOfTwo power(k);
    for (long double x : values) {
      ASSERT_TRUE(same_long_double(power.times(x), std::ldexp(x, k))) << "k = " << k;
    }
  }
}

// guess_apex_window as it was before its shortcuts (a split of the cone per call, and
// std::ldexp for every power of two): the reference its windows must equal bit for bit.
ApexWindow reference_window(double base, const std::array<double, 2>& a,
                            const std::array<double, 2>& b, int exponent, const Cone& cone) {
  using Wide = long double;
  if (!(std::isfinite(cone.slope) && std::isfinite(cone.speed)) || cone.slope == 0.0 ||
      cone.speed == 0.0) {
    return {};
  }
  const PowerOfTwoSplit slope = split_power_of_two(std::fabs(cone.slope));
  const PowerOfTwoSplit speed = split_power_of_two(std::fabs(cone.speed));
  const int k = exponent + slope.exponent - speed.exponent;
  std::array<Wide, 2> u{};
  std::array<Wide, 2> v{};
  for (int i = 0; i < 2; ++i) {
    u[i] = std::ldexp(Wide(a[i]), -k);
    v[i] = Wide(b[i]);
  }
  auto form = [&](const std::array<Wide, 2>& x, const std::array<Wide, 2>& y) {
    Wide sum = 0.0L;
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        const Wide m =
            cone.isotropic ? (i == j ? 1.0L : 0.0L) : Wide(cone.metric[packed_index(i, j)]);
        sum += x[i] * m * y[j];
      }
    }
    return sum;
  };
  const Wide radius = Wide(slope.mantissa) / Wide(speed.mantissa);
  const Wide quadratic = form(v, v);
  const Wide linear = form(u, v);
  const Wide constant = form(u, u) - radius * radius;
  const Wide discriminant = linear * linear - quadratic * constant;
  if (!(discriminant >= 0.0L) || !(quadratic > 0.0L)) return {};
  const Wide root = std::sqrt(discriminant);
  const Wide q = linear > 0.0L ? -(linear + root) : root - linear;
  Wide low = 0.0L;
  Wide high = 0.0L;
  if (q != 0.0L) {
    const Wide r1 = q / quadratic;
    const Wide r2 = constant / q;
    low = r1 < r2 ? r1 : r2;
    high = r1 < r2 ? r2 : r1;
  }
  auto absolute = [&](Wide rise) { return static_cast<double>(Wide(base) + std::ldexp(rise, k)); };
  return {absolute(low), absolute(high)};
}

// The window, with the cone's frame worked out per call or once, is the reference window.
TEST(PitcherSpeed, GuessWindowIsTheLdexpWindow) {
  std::mt19937_64 random(14);
  std::uniform_real_distribution<double> unit(-2.0, 2.0);
  std::uniform_int_distribution<int> exponent(-1100, 1100);
  std::vector<Cone> cones{Cone::from_slope(1.0), Cone::from_slope(0.01), Cone::from_wave_speed(3.0),
                          Cone::from_slope(std::ldexp(1.0, -1070)), Cone::from_slope(0.0)};
  Cone aniso = Cone::from_slope(0.7);
  aniso.isotropic = false;
  aniso.metric = {2.0, 0.3, 0.5, 0.0, 0.0, 1.0};
  cones.push_back(aniso);
  int finite = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int k = exponent(random);
    const std::array<double, 2> a{std::ldexp(unit(random), k), std::ldexp(unit(random), k)};
    const std::array<double, 2> b{unit(random), unit(random)};
    const double base = std::ldexp(unit(random), k);
    // Mostly the exponent the a go with (windows of every shape), sometimes any.
    const int e = trial % 4 == 0 ? exponent(random) / 2 : k + trial % 7 - 3;
    for (const Cone& cone : cones) {
      const ApexWindow plain = guess_apex_window<2>(base, std::span<const double, 2>(a),
                                                    std::span<const double, 2>(b), e, cone);
      const ApexWindow cached =
          guess_apex_window<2>(base, std::span<const double, 2>(a), std::span<const double, 2>(b),
                               e, cone, guess_cone(cone));
      const ApexWindow reference = reference_window(base, a, b, e, cone);
      ASSERT_TRUE(same_double(plain.low, reference.low)) << trial;
      ASSERT_TRUE(same_double(plain.high, reference.high)) << trial;
      ASSERT_TRUE(same_double(cached.low, reference.low)) << trial;
      ASSERT_TRUE(same_double(cached.high, reference.high)) << trial;
      if (std::isfinite(reference.high)) ++finite;
    }
  }
  EXPECT_GT(finite, 20000);  // not only empty windows
  // Entries that are not finite (the isotropic shortcut must not take them).
  const double inf = HUGE_VAL;
  for (const std::array<double, 2>& a :
       {std::array<double, 2>{inf, 0.5}, std::array<double, 2>{0.25, -inf},
        std::array<double, 2>{NAN, 0.0}}) {
    const std::array<double, 2> b{0.0, 1.0};
    for (const Cone& cone : cones) {
      const ApexWindow fast = guess_apex_window<2>(0.5, std::span<const double, 2>(a),
                                                   std::span<const double, 2>(b), 0, cone);
      const ApexWindow reference = reference_window(0.5, a, b, 0, cone);
      EXPECT_TRUE(same_double(fast.low, reference.low));
      EXPECT_TRUE(same_double(fast.high, reference.high));
    }
  }
}

// Entries that carry their keys: the heap still yields the least key first, ties by vertex.
TEST(PitcherSpeed, IndexedHeapOrdersByKeyThenVertex) {
  constexpr int kVertices = 300;
  std::mt19937_64 random(7);
  std::uniform_int_distribution<int> vertex(0, kVertices - 1);
  std::uniform_int_distribution<int> key(0, 20);  // many ties
  IndexedHeap heap(kVertices);
  std::vector<double> keys(kVertices, -1.0);  // -1: not in the heap
  for (int step = 0; step < 20000; ++step) {
    const int v = vertex(random);
    if (step % 3 == 0) {
      heap.remove(v);
      keys[v] = -1.0;
    } else {
      keys[v] = key(random);
      heap.set(v, keys[v]);
    }
    ASSERT_EQ(heap.contains(v), keys[v] >= 0.0);
    if (step % 50 == 0 && !heap.empty()) {
      std::pair<double, int> least{HUGE_VAL, -1};
      for (int u = 0; u < kVertices; ++u) {
        if (keys[u] >= 0.0) least = std::min(least, std::pair<double, int>{keys[u], u});
      }
      ASSERT_EQ(heap.top(), least.second) << step;
    }
  }
  while (!heap.empty()) {
    const int v = heap.top();
    for (int u = 0; u < kVertices; ++u) {
      if (keys[u] >= 0.0 && u != v) {
        ASSERT_TRUE(keys[v] < keys[u] || (keys[v] == keys[u] && v < u));
      }
    }
    heap.remove(v);
    keys[v] = -1.0;
  }
}

}  // namespace
}  // namespace tents
