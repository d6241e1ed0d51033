// The double-word stage of the decision ladder: its bound holds against exact rationals, its
// certain signs are the exact ones, and it decides the last-bit apex probes the filter cannot.

#include "tents/number/double_word.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include "largest_true_double.hpp"
#include "tents/predicates/causal_face.hpp"
#include "tents/predicates/decide.hpp"
#include "tents/predicates/orientation.hpp"
#include "tie_difference.hpp"

namespace tents {
namespace {

Rational exact_value(const DoubleWord& x) {
  return to_rational(x.hi) + to_rational(x.lo);
}

// |exact - (hi + lo)| <= error, checked in rationals.
::testing::AssertionResult bound_holds(const DoubleWord& x, const Rational& exact) {
  if (!std::isfinite(x.error) || !std::isfinite(x.hi)) return ::testing::AssertionSuccess();
  Rational gap = exact - exact_value(x);
  if (gap < 0) gap = -gap;
  if (gap <= to_rational(x.error)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "bound " << x.error << " below the gap " << approximate_decimal(gap);
}

// A double of random sign and mantissa and a binary exponent in [lo, hi] (subnormals when
// lo is below -1022: the mantissa then loses its low bits, still a double).
double random_double(std::mt19937_64& rng, int lo, int hi) {
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(lo, hi);
  const double m = rng() % 2 == 0 ? mantissa(rng) : -mantissa(rng);
  return std::ldexp(m, exponent(rng));
}

// Regression (found by proofs/gappa/DoubleWord.v): (1 - 2^-53) 2^-1022 rounds by a tie onto
// 2^-1022, and scaled() took that result for exact, so the difference below came out 0.
TEST(DoubleWord, SignOfDifferenceAcrossTheSmallestNormalTie) {
  test::expect_sign_of_difference_across_the_smallest_normal_tie<DoubleWord>();
}

TEST(DoubleWord, BoundHoldsForSumsAndProductsAtEveryScale) {
  std::mt19937_64 rng(14);
  const std::array<std::array<int, 2>, 5> ranges{
      {{-4, 4}, {-60, 60}, {-1074, -1000}, {-960, -880}, {880, 1000}}};
  for (const auto& range : ranges) {
    for (int trial = 0; trial < 400; ++trial) {
      // A random polynomial: (a b - c d) (e + f) - g h h, built step by step.
      std::array<double, 8> v{};
      for (double& x : v) x = random_double(rng, range[0], range[1]);
      const DoubleWord ab = DoubleWord(v[0]) * DoubleWord(v[1]);
      const DoubleWord cd = DoubleWord(v[2]) * DoubleWord(v[3]);
      const DoubleWord diff = ab - cd;
      const DoubleWord sum = DoubleWord(v[4]) + DoubleWord(v[5]);
      const DoubleWord left = diff * sum;
      const DoubleWord gh = DoubleWord(v[6]) * DoubleWord(v[7]) * DoubleWord(v[7]);
      const DoubleWord all = left - gh;
      auto q = [&](int i) { return to_rational(v[i]); };
      EXPECT_TRUE(bound_holds(ab, q(0) * q(1)));
      EXPECT_TRUE(bound_holds(diff, q(0) * q(1) - q(2) * q(3)));
      EXPECT_TRUE(bound_holds(sum, q(4) + q(5)));
      const Rational exact = (q(0) * q(1) - q(2) * q(3)) * (q(4) + q(5)) - q(6) * q(7) * q(7);
      EXPECT_TRUE(bound_holds(left, (q(0) * q(1) - q(2) * q(3)) * (q(4) + q(5))));
      EXPECT_TRUE(bound_holds(all, exact));
      const std::optional<int> s = certain_sign(all);
      if (s) {
        EXPECT_EQ(*s, exact.sign());
      }
    }
  }
}

// Cancellation to the last bit: a b - c with c the double nearest a b and its neighbours.
// The exact value is far below a double's precision but far above the stage's bound.
TEST(DoubleWord, DecidesLastBitCancellation) {
  std::mt19937_64 rng(7);
  int decided = 0;
  int total = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double a = random_double(rng, -30, 30);
    const double b = random_double(rng, -30, 30);
    double c = a * b;
    for (int step = 0; step < 3; ++step) {
      const DoubleWord x = DoubleWord(a) * DoubleWord(b) - DoubleWord(c);
      const Rational exact = to_rational(a) * to_rational(b) - to_rational(c);
      EXPECT_TRUE(bound_holds(x, exact));
      const std::optional<int> s = certain_sign(x);
      ++total;
      if (s) {
        ++decided;
        EXPECT_EQ(*s, exact.sign());
      }
      c = std::nextafter(c, step == 0 ? HUGE_VAL : -HUGE_VAL);
      if (step == 1) c = std::nextafter(c, -HUGE_VAL);
    }
  }
  // Undecided only when the product is exactly a double (then the value is zero, and the
  // bound of a rounded low part is not).
  EXPECT_GT(decided, total * 9 / 10);
}

TEST(DoubleWord, ExactZeroAndNonFinite) {
  EXPECT_EQ(certain_sign(DoubleWord(0.0) * DoubleWord(3.0)), 0);
  EXPECT_EQ(certain_sign(DoubleWord(2.0) - DoubleWord(2.0)), 0);
  EXPECT_FALSE(certain_sign(DoubleWord(HUGE_VAL) * DoubleWord(1.0)));
  EXPECT_FALSE(certain_sign(DoubleWord(NAN) + DoubleWord(1.0)));
  EXPECT_FALSE(certain_sign(DoubleWord(0x1p600) * DoubleWord(0x1p600)));  // overflows
  EXPECT_FALSE(certain_sign(DoubleWord(0.0) * DoubleWord(NAN)));
}

// The exact margin signs, from rationals: the reference every stage must agree with.
template <int Dim>
bool exactly_causal(const FaceCoordinates<Dim, double>& face, std::span<const Cone> cones) {
  const FaceGradient<Rational, Dim> g = face_gradient<Rational, Dim>(face);
  if (g.det.is_zero()) return false;
  for (const Cone& c : cones) {
    if (cone_margin(g, c).sign() < 0) return false;
  }
  return true;
}

template <int Dim>
Cone random_cone(std::mt19937_64& rng, bool isotropic) {
  std::uniform_real_distribution<double> u(0.5, 2.0);
  Cone c;
  c.slope = u(rng);
  c.speed = u(rng);
  if (!isotropic) {
    // M = L L^T + small, positive definite.
    c.isotropic = false;
    std::array<std::array<double, 3>, 3> l{};
    std::uniform_real_distribution<double> e(-0.5, 0.5);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j <= i; ++j) l[i][j] = i == j ? u(rng) : e(rng);
    }
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i <= j; ++i) {
        double m = 0.0;
        for (int k = 0; k < 3; ++k) m += l[i][k] * l[j][k];
        c.metric[packed_index(i, j)] = m;
      }
    }
  }
  return c;
}

struct LastBitCounts {
  int probes = 0;
  int filter = 0;
  int double_word = 0;
};

// Random faces with the apex (vertex `slot`) at the largest double where the face is causal
// and at its neighbours: every decision of every stage agrees with the rationals, and the
// double-word stage decides what the filter leaves.
template <int Dim>
LastBitCounts last_bit_faces(std::mt19937_64& rng, int space_exponent, bool isotropic) {
  LastBitCounts counts;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 150; ++trial) {
    FaceCoordinates<Dim, double> face{};
    for (int i = 0; i <= Dim; ++i) {
      for (int j = 0; j < Dim; ++j) {
        face.space[i][j] = std::ldexp((i == j + 1 ? 1.0 : 0.0) + 0.3 * u(rng), space_exponent);
      }
      face.time[i] = 0.05 * u(rng) + 0.25;
    }
    const int slot = static_cast<int>(rng() % (Dim + 1));
    std::vector<Cone> cones = {random_cone<Dim>(rng, isotropic), random_cone<Dim>(rng, isotropic)};
    // Times in units of the space scale, so that the cone constrains them.
    const double scale = std::ldexp(1.0, space_exponent);
    for (double& t : face.time) t *= scale;
    auto causal_at = [&](double t) {
      FaceCoordinates<Dim, double> f = face;
      f.time[slot] = t;
      return exactly_causal<Dim>(f, cones);
    };
    const double floor = face.time[slot];
    if (!causal_at(floor)) continue;
    const std::optional<double> top =
        largest_true_double(causal_at, floor, floor + 4.0 * scale, HUGE_VAL);
    if (!top) continue;
    double t = *top;
    for (int k = 0; k < 2; ++k) t = std::nextafter(t, -HUGE_VAL);
    for (int k = 0; k < 5; ++k, t = std::nextafter(t, HUGE_VAL)) {
      FaceCoordinates<Dim, double> f = face;
      f.time[slot] = t;
      const bool exact = exactly_causal<Dim>(f, cones);
      ++counts.probes;
      const std::optional<bool> quick = face_causality_by_filter<Dim>(f, cones);
      if (quick) {
        ++counts.filter;
        EXPECT_EQ(*quick, exact) << "filter, t = " << t;
        continue;
      }
      const std::optional<bool> second = face_causality_by_double_word<Dim>(f, cones);
      if (second) {
        ++counts.double_word;
        EXPECT_EQ(*second, exact) << "double word, t = " << t;
      }
      EXPECT_EQ((face_is_causal<Dim, double, double>(f, cones)), exact) << "ladder, t = " << t;
    }
  }
  return counts;
}

template <int Dim>
void expect_last_bit_decided(int space_exponent, bool isotropic) {
  std::mt19937_64 rng(100 + Dim + space_exponent);
  const LastBitCounts c = last_bit_faces<Dim>(rng, space_exponent, isotropic);
  ASSERT_GT(c.probes, 100);
  // The filter leaves some probes next to the root; the double-word stage takes nearly all.
  EXPECT_GT(c.probes - c.filter, 0);
  EXPECT_GE(c.filter + c.double_word, c.probes * 97 / 100)
      << "filter " << c.filter << ", double word " << c.double_word << " of " << c.probes;
}

TEST(DoubleWordStage, DecidesLastBitProbes1D) {
  expect_last_bit_decided<1>(0, true);
}
TEST(DoubleWordStage, DecidesLastBitProbes2D) {
  expect_last_bit_decided<2>(0, true);
  expect_last_bit_decided<2>(-7, false);
}
TEST(DoubleWordStage, DecidesLastBitProbes3D) {
  expect_last_bit_decided<3>(0, true);
  expect_last_bit_decided<3>(3, false);
}

// Far from 1 (products near the bounds of two_product's range, or subnormal): the stage may
// be unsure, but what it decides is exact, and the ladder's answer is the exact one.
TEST(DoubleWordStage, SoundAtExtremeMagnitudes) {
  for (int exponent : {-1040, -500, -300, 200, 400}) {
    std::mt19937_64 rng(static_cast<unsigned>(exponent + 2000));
    last_bit_faces<2>(rng, exponent, (exponent / 100) % 2 == 0);
    last_bit_faces<1>(rng, exponent, true);
  }
}

TEST(DoubleWordStage, LeavesNonFiniteInputsToTheExactStages) {
  const Cone cones[1] = {Cone::from_slope(1.0)};
  FaceCoordinates<1, double> face{{{{0.0}, {0.0}}}, {0.0, NAN}};
  EXPECT_FALSE(face_causality_by_double_word<1>(face, cones));
  EXPECT_THROW((face_is_causal<1, double, double>(face, cones)), std::domain_error);
}

// The ladder counts each decision once: by a filter, or by an exact stage; the double-word
// count is part of decided_by_filter.
TEST(DecisionLadder, CountsTheDoubleWordStage) {
  // Wave speed 3 on a unit segment: margin 1 - 9 t^2, whose root 1/3 is no double; at
  // t = fl(1/3) and its neighbour the margin is a last-bit distance from zero.
  const Cone cones[1] = {Cone::from_wave_speed(3.0)};
  const double third = 1.0 / 3.0;
  filter_stats() = {};
  int decided = 0;
  for (double t : {third, std::nextafter(third, 1.0)}) {
    const FaceCoordinates<1, double> face{{{{0.0}, {1.0}}}, {0.0, t}};
    const bool exact = exactly_causal<1>(face, cones);
    EXPECT_EQ((face_is_causal<1, double, double>(face, cones)), exact);
    ++decided;
  }
  const FilterStats s = filter_stats();
  EXPECT_EQ(s.decided_by_filter + s.needed_exact, static_cast<unsigned long long>(decided));
  EXPECT_GT(s.decided_by_double_word, 0u) << "Filtered decided the last bit: no test";
  EXPECT_LE(s.decided_by_double_word, s.decided_by_filter);
  EXPECT_EQ(s.needed_exact, 0u);
}

TEST(DecisionLadder, OrientationAgreesAtTheLastBit) {
  std::mt19937_64 rng(3);
  filter_stats() = {};
  for (int trial = 0; trial < 500; ++trial) {
    const double x = random_double(rng, -3, 3);
    const double y = random_double(rng, -3, 3);
    // (0, 0), (x, y), (2x, 2y) nudged by one ulp: nearly collinear.
    double x2 = 2.0 * x;
    double y2 = 2.0 * y;
    x2 = std::nextafter(x2, rng() % 2 == 0 ? HUGE_VAL : -HUGE_VAL);
    const SimplexPoints<2, double> p{{{0.5, 0.25}, {x + 0.5, y + 0.25}, {x2 + 0.5, y2 + 0.25}}};
    const int exact = orientation_determinant<Rational, 2>(p).sign();
    EXPECT_EQ(orientation_sign<2>(p), exact);
  }
  EXPECT_GT(filter_stats().needed_exact, 0u);
  // Its formula runs unscaled: the second stage is skipped, at every scale alike.
  EXPECT_EQ(filter_stats().decided_by_double_word, 0u);
}

}  // namespace
}  // namespace tents
