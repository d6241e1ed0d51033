// The double path's cheap exact stages against the definitions: the semi-static
// orientation filter and the fixed-point determinants (fast_orientation.hpp), and the
// fixed-width cone test on faces exactly on the cone (cone_test.cpp, judge_fixed).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "cone_test.hpp"
#include "fast_orientation.hpp"
#include "fixed_point.hpp"

namespace tents::verify::detail {
namespace {

// The kernel's orientation_sign on the same points: the reference.
template <int D>
int reference_orientation(const std::vector<double>& coordinates, const int* ids) {
  SimplexPoints<D, double> points;
  for (int i = 0; i <= D; ++i) {
    for (int j = 0; j < D; ++j) points[i][j] = coordinates[ids[i] * D + j];
  }
  return orientation_sign<D>(points);
}

// Random points with one of them often on (or one unit in the last place off) the
// hyperplane of D others, at the given scale: both stages and every sign are exercised.
template <int D>
void expect_same_orientations(double scale, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<int> small(-8, 8);
  std::vector<double> coordinates;
  for (int v = 0; v < 40; ++v) {
    for (int j = 0; j < D; ++j) coordinates.push_back(std::ldexp(small(random), -3) * scale);
  }
  // Points on lines and planes through the first ones (exact: small dyadic combinations),
  // then nudged by one ulp.
  for (int v = 0; v < 40; ++v) {
    const int a = v % 7, b = (v + 3) % 11;
    for (int j = 0; j < D; ++j) {
      double x = coordinates[a * D + j] + 2 * (coordinates[b * D + j] - coordinates[a * D + j]);
      if (v % 3 == 1) x = std::nextafter(x, 1e300);
      coordinates.push_back(x);
    }
  }
  const int vertices = static_cast<int>(coordinates.size()) / D;
  const long exponent = fixed_point_exponent(coordinates);
  const std::vector<std::int64_t> fixed =
      small_fixed_point(coordinates, exponent).value_or(std::vector<std::int64_t>{});
  std::uniform_int_distribution<int> pick(0, vertices - 1);
  int zero = 0, nonzero = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    std::array<int, D + 1> ids{};
    for (int& id : ids) id = pick(random);
    if (trial % 2 == 0) ids[D] = 40 + trial / 2 % 40;  // a point on a line of the first ones
    const int expected = reference_orientation<D>(coordinates, ids.data());
    EXPECT_EQ(orientation_of<D>(coordinates, fixed, ids.data()), expected);
    EXPECT_EQ(orientation_of<D>(coordinates, {}, ids.data()), expected);
    ++(expected == 0 ? zero : nonzero);
  }
  EXPECT_GT(zero, 100);
  EXPECT_GT(nonzero, 100);
}

TEST(FastPaths, OrientationsAgreeWithTheKernelAtEveryScale) {
  for (const double scale : {1.0, 0x1p-200, 0x1p-260, 0x1p+200, 0x1p+300, 0x1p-1000}) {
    expect_same_orientations<2>(scale, 1);
    expect_same_orientations<3>(scale, 2);
    expect_same_orientations<4>(scale, 3);
  }
}

// The 128-bit sign for D <= 3 against the 256-bit determinant, on random entries up to the
// largest allowed (|x| < 2^61, so differences below 2^62), on exactly singular rows, and on
// rows one unit away from singular.
template <int D>
void expect_same_fixed_signs(unsigned seed) {
  std::mt19937_64 random(seed);
  const std::int64_t top = (std::int64_t{1} << 61) - 1;
  std::uniform_int_distribution<std::int64_t> any(-top, top), small(-3, 3);
  int zero = 0, positive = 0, negative = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int kind = trial % 4;
    std::vector<std::int64_t> fixed;
    for (int v = 0; v <= D; ++v) {
      for (int j = 0; j < D; ++j) {
        fixed.push_back(kind == 0   ? any(random)
                        : kind == 1 ? (random() % 2 ? top : -top) - small(random)
                                    : small(random) * (top / 16));
      }
    }
    if (kind == 3) {  // the last point on the line p_0 p_1 (D = 1: p_1 = p_0), or one off it
      for (int j = 0; j < D; ++j) {
        fixed[D * D + j] = D == 1 ? fixed[j] : 2 * fixed[D + j] - fixed[j];
      }
      if (trial % 8 == 7) fixed[D * D] += 1;
    }
    std::array<int, D + 1> ids{};
    for (int i = 0; i <= D; ++i) ids[i] = i;
    const int expected = fixed_point_determinant<D>(fixed, ids.data()).sign();
    EXPECT_EQ(fixed_point_sign<D>(fixed, ids.data()), expected) << trial;
    ++(expected == 0 ? zero : expected > 0 ? positive : negative);
  }
  EXPECT_GT(zero, 100);
  EXPECT_GT(positive, 100);
  EXPECT_GT(negative, 100);
}

TEST(FastPaths, FixedPointSignsAgreeWithTheWideDeterminant) {
  expect_same_fixed_signs<1>(11);
  expect_same_fixed_signs<2>(12);
  expect_same_fixed_signs<3>(13);
}

// A difference of one unit in the last place on a large coordinate: within the filter's
// error bound, decided by the exact stage.
TEST(FastPaths, OrientationOneUlpOffAPlane) {
  const double far = 0x1p+30;
  std::vector<double> c = {0, 0, 0, far, 0, 0, 0, far, 0, far, far, std::nextafter(0.0, 1.0)};
  const int ids[4] = {0, 1, 2, 3};
  const long exponent = fixed_point_exponent(c);
  const auto fixed = small_fixed_point(c, exponent);
  EXPECT_FALSE(fixed.has_value());  // 2^30 * 2^1074 is beyond 2^61: no fixed-point form
  EXPECT_EQ(orientation_of<3>(c, {}, ids), 1);
  c[11] = 0x1p-20;
  const auto fixed2 = small_fixed_point(c, fixed_point_exponent(c));
  ASSERT_TRUE(fixed2.has_value());
  EXPECT_EQ(orientation_of<3>(c, *fixed2, ids), 1);
  c[11] = -0x1p-20;
  EXPECT_EQ(orientation_of<3>(c, *small_fixed_point(c, fixed_point_exponent(c)), ids), -1);
  c[11] = 0;
  EXPECT_EQ(orientation_of<3>(c, *small_fixed_point(c, fixed_point_exponent(c)), ids), 0);
}

// Faces whose slope is exactly the cone's bound (the filter cannot decide them), one unit
// in the last place steeper, or flatter: the fixed-width stage against the dyadic and
// rational ones (the same face without fixed-point coordinates).
template <int N>
void expect_same_cone_tests(double slope, double speed, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<int> small(-6, 6);
  int causal = 0, noncausal = 0, skipped = 0;
  const unsigned long long exact_before = filter_stats().needed_exact;
  for (int trial = 0; trial < 600; ++trial) {
    ConeFace<N, double> face;
    // A gradient of length exactly slope / speed times a rational factor: a Pythagorean
    // direction (3/5, 4/5) in 2D, the axis in 1D and 3D (times +-1).
    std::array<double, N> g{};
    const double length = slope / speed * (trial % 3 == 0 ? 1.0 : trial % 3 == 1 ? 0.75 : 1.25);
    if constexpr (N == 2) {
      g = {0.6 * length, 0.8 * length};
    } else {
      g[trial % N] = (trial % 2 ? -1 : 1) * length;
    }
    for (int i = 0; i <= N; ++i) {
      double t = 0.25;
      for (int j = 0; j < N; ++j) {
        face.points[i][j] = std::ldexp(small(random), -2) + (i == j + 1 ? 1.0 : 0.0);
        t += g[j] * face.points[i][j];
      }
      face.points[i][N] = t;
      face.cones[i].slope = slope;
      face.cones[i].speed = speed;
    }
    if (trial % 7 == 3) face.points[N][N] += 0x1p-20;  // off the cone (or rounded back)
    ConeFace<N, double> with_fixed = face;
    std::vector<double> coordinates;
    for (const auto& p : face.points) coordinates.insert(coordinates.end(), p.begin(), p.end());
    const auto fixed = small_fixed_point(coordinates, fixed_point_exponent(coordinates));
    if (!fixed) {  // a large gradient with small fractions: beyond 2^61
      ++skipped;
      continue;
    }
    for (int i = 0; i <= N; ++i) with_fixed.fixed[i] = fixed->data() + i * (N + 1);
    const ConeTest a = test_face<N, double>(face, nullptr);
    const ConeTest b = test_face<N, double>(with_fixed, nullptr);
    EXPECT_EQ(a.causal, b.causal) << trial;
    EXPECT_EQ(a.up, b.up) << trial;
    EXPECT_EQ(a.vertical, b.vertical) << trial;
    ++(a.causal ? causal : noncausal);
  }
  EXPECT_GT(causal, 50);
  EXPECT_GT(noncausal, 50);
  EXPECT_LT(skipped, 100);
  EXPECT_GT(filter_stats().needed_exact - exact_before, 100u);  // faces on the cone, exactly
}

TEST(FastPaths, ConeTestOnTheConeAgreesWithTheDyadicStage) {
  for (const auto& [slope, speed] :
       {std::pair{1.0, 1.0}, {0.5, 2.0}, {3.0, 0x1p-40}, {0x1p+50, 1.0}}) {
    expect_same_cone_tests<1>(slope, speed, 5);
    expect_same_cone_tests<2>(slope, speed, 6);
    expect_same_cone_tests<3>(slope, speed, 7);
  }
}

}  // namespace
}  // namespace tents::verify::detail
