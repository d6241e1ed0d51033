#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <span>
#include <stdexcept>

#include "tents/predicates/acute.hpp"
#include "tents/predicates/causal_face.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents {
namespace {

double naive_orientation(const SimplexPoints<2, double>& p) {
  return (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
}

TEST(Orientation, BasicSigns) {
  EXPECT_EQ(orientation_sign<2>(SimplexPoints<2, double>{{{0, 0}, {1, 0}, {0, 1}}}), 1);
  EXPECT_EQ(orientation_sign<2>(SimplexPoints<2, double>{{{0, 0}, {0, 1}, {1, 0}}}), -1);
  EXPECT_EQ(orientation_sign<2>(SimplexPoints<2, double>{{{0, 0}, {1, 1}, {2, 2}}}), 0);
  EXPECT_EQ(orientation_sign<1>(SimplexPoints<1, double>{{{3}, {2}}}), -1);
  EXPECT_EQ(
      orientation_sign<3>(SimplexPoints<3, double>{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}),
      1);
  EXPECT_EQ(orientation_sign<4>(SimplexPoints<4, double>{
                {{0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}}),
            1);
}

// Near-collinear points (Kettner et al.'s classroom example): plain doubles get the sign
// wrong for many of them; the filtered predicate must agree with exact rationals on all.
TEST(Orientation, RightWhereDoublesAreWrong) {
  int doubles_wrong = 0;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 64; ++j) {
      double x = 0.5, y = 0.5;
      for (int k = 0; k < i; ++k) x = std::nextafter(x, 1.0);
      for (int k = 0; k < j; ++k) y = std::nextafter(y, 1.0);
      const SimplexPoints<2, double> p{{{x, y}, {12, 12}, {24, 24}}};
      const int exact = orientation_determinant<Rational, 2>(p).sign();
      EXPECT_EQ(orientation_sign<2>(p), exact);
      const double naive = naive_orientation(p);
      if ((naive > 0) - (naive < 0) != exact) ++doubles_wrong;
    }
  }
  EXPECT_GT(doubles_wrong, 0) << "the example no longer defeats plain doubles";
}

TEST(CausalFace, OneDimensionalSlopes) {
  const Cone slope_one = Cone::from_slope(1.0);
  const Cone cones[2] = {slope_one, slope_one};
  FaceCoordinates<1, double> face{{{{0.0}, {1.0}}}, {0.0, 1.0}};
  EXPECT_TRUE((face_is_causal<1, double, double>(face, cones)));  // exactly on the cone
  face.time[1] = std::nextafter(1.0, 2.0);
  EXPECT_FALSE((face_is_causal<1, double, double>(face, cones)));
  face.time[1] = -1.0;  // |slope| counts, downward too
  EXPECT_TRUE((face_is_causal<1, double, double>(face, cones)));
  FaceCoordinates<1, double> vertical{{{{0.5}, {0.5}}}, {0.0, 1.0}};
  EXPECT_FALSE((face_is_causal<1, double, double>(vertical, cones)));
}

// Found by fuzz_causal_face (regressions/causal_face/slope-dbl-max-mantissa-lost): a slope
// of at least 2^1023 lost its mantissa in the scaled filter (2^-1023 is no normal factor), so
// a face far inside the cone was decided "not causal" by the filter.
TEST(CausalFace, SlopesAtTheTopOfTheDoubleRange) {
  FaceCoordinates<1, double> face{};
  face.space = {{{0x1.032303230323p+2}, {-0x1.ef41ef41ef42p+0}}};
  face.time = {-0x1.12b992b992b9ap+1, 0x1.c4b9c4b9c4bap-3};
  for (const double slope : {0x1p1023, 0x1.fffffffffffffp+1023}) {
    Cone cone = Cone::from_slope(slope);
    cone.speed = 0x1.bdb1858cp+14;
    const Cone cones[1] = {cone};
    EXPECT_TRUE((face_is_causal<1, double, double>(face, cones))) << slope;
    const std::optional<bool> quick = face_causality_by_filter<1>(face, cones);
    EXPECT_TRUE(!quick || *quick) << slope;
  }
  const PowerOfTwoSplit top = split_power_of_two(0x1.fffffffffffffp+1023);
  EXPECT_EQ(std::ldexp(top.mantissa, top.exponent), 0x1.fffffffffffffp+1023);
}

// Faces within an ulp of the cone: for each triangle the largest causal apex time (found by
// bisection on the exact predicate) and its two neighbouring doubles. Plain double
// evaluation of |g|^2 <= s^2 misjudges a good share of them (it is why ngstents tests with
// a factor 0.999); the filtered predicate must agree with exact rationals on every one.
TEST(CausalFace, ExactAtTheConeWhereDoublesAreWrong) {
  const double s = 0.9;
  const Cone c[3] = {Cone::from_slope(s), Cone::from_slope(s), Cone::from_slope(s)};
  int doubles_wrong = 0;
  for (int j = 1; j < 200; ++j) {
    const double q1[2] = {0.1 * j, 0.3}, q2[2] = {0.1 * j + 0.7, 0.35 + 0.01 * j};
    const double p[2] = {0.1 * j + 0.3, -0.5};
    const double t1 = 0.3, t2 = 0.5;
    auto face = [&](double t) {
      return FaceCoordinates<2, double>{{{{q1[0], q1[1]}, {q2[0], q2[1]}, {p[0], p[1]}}},
                                        {t1, t2, t}};
    };
    auto exact = [&](double t) {
      const auto g = face_gradient<Rational, 2>(face(t));
      return !g.det.is_zero() &&
             cone_margin(g, BasicCone<Rational>::from_slope(to_rational(s))) >= 0;
    };
    auto naive = [&](double t) {
      const double a = q2[0] - q1[0], b = q2[1] - q1[1], cc = p[0] - q1[0], d = p[1] - q1[1];
      const double det = a * d - b * cc, r1 = t2 - t1, r2 = t - t1;
      const double gx = (d * r1 - b * r2) / det, gy = (-cc * r1 + a * r2) / det;
      return gx * gx + gy * gy <= s * s;
    };
    double lo = 0.3, hi = 10.0;
    for (;;) {
      const double mid = 0.5 * (lo + hi);
      if (mid == lo || mid == hi) break;
      (exact(mid) ? lo : hi) = mid;
    }
    for (double t : {lo, std::nextafter(lo, 100.0), std::nextafter(lo, -100.0)}) {
      EXPECT_EQ((face_is_causal<2, double, double>(face(t), c)), exact(t));
      if (naive(t) != exact(t)) ++doubles_wrong;
    }
  }
  EXPECT_GT(doubles_wrong, 0) << "the example no longer defeats plain doubles";
}

TEST(CausalFace, TwoDimensionalAnisotropic) {
  // g = (1, 0) on a right triangle in space: |g| = 1.
  FaceCoordinates<2, double> face{{{{0, 0}, {1, 0}, {0, 1}}}, {0.0, 1.0, 0.0}};
  const Cone iso = Cone::from_slope(1.0);
  Cone narrow_x = Cone::from_slope(1.0);
  narrow_x.isotropic = false;
  narrow_x.metric = {4.0, 0.0, 1.0, 0, 0, 1};  // 4 g_x^2 + g_y^2 <= 1
  const Cone ok[3] = {iso, iso, iso};
  EXPECT_TRUE((face_is_causal<2, double, double>(face, ok)));
  const Cone bad[3] = {iso, narrow_x, iso};
  EXPECT_FALSE((face_is_causal<2, double, double>(face, bad)));
  face.time = {0.0, 0.0, 1.0};  // g = (0, 1): fine for narrow_x
  EXPECT_TRUE((face_is_causal<2, double, double>(face, bad)));
}

TEST(CausalFace, RationalInputsAreExact) {
  const BasicCone<Rational> third = BasicCone<Rational>::from_slope(Rational(1, 3));
  const BasicCone<Rational> cones[2] = {third, third};
  FaceCoordinates<1, Rational> face{{{{Rational(0)}, {Rational(1, 10)}}},
                                    {Rational(0), Rational(1, 30)}};
  EXPECT_TRUE((face_is_causal<1, Rational, Rational>(face, cones)));
  face.time[1] = Rational(1, 30) + Rational(1, 1000000000);
  EXPECT_FALSE((face_is_causal<1, Rational, Rational>(face, cones)));
}

TEST(Acute, TrianglesAndTetrahedra) {
  const double h = std::sqrt(3.0) / 2;
  EXPECT_TRUE((is_acute<2>(SimplexPoints<2, double>{{{0, 0}, {1, 0}, {0.5, h}}})));
  EXPECT_FALSE((is_acute<2>(SimplexPoints<2, double>{{{0, 0}, {1, 0}, {0, 1}}})));  // right angle
  EXPECT_FALSE((is_acute<2>(SimplexPoints<2, double>{{{0, 0}, {1, 0}, {2, 0.1}}})));
  // Right angle decided exactly even with awkward coordinates: (0,0), (0.1, 0.3), (-0.3, 0.1).
  EXPECT_FALSE((is_acute<2>(SimplexPoints<2, Rational>{{{Rational(0), Rational(0)},
                                                        {Rational(1, 10), Rational(3, 10)},
                                                        {Rational(-3, 10), Rational(1, 10)}}})));
  EXPECT_TRUE((is_acute<3>(SimplexPoints<3, double>{
      {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}})));  // regular tetrahedron
  EXPECT_FALSE(
      (is_acute<3>(SimplexPoints<3, double>{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}})));
}

}  // namespace
// NaN and infinity are not points: every predicate throws instead of deciding them, even
// where the projection alone (a degenerate base) would decide the face (found by
// fuzz_causal_face's rejection check).
TEST(NonFiniteInput, EveryPredicateRejectsNaNAndInfinity) {
  const double nan = std::nan("");
  const double inf = HUGE_VAL;
  for (const double bad : {nan, inf, -inf}) {
    EXPECT_THROW((orientation_sign<2>(SimplexPoints<2, double>{{{0, 0}, {1, 0}, {bad, 1}}})),
                 std::domain_error);
    EXPECT_THROW((orientation_sign<1>(SimplexPoints<1, double>{{{0}, {bad}}})), std::domain_error);
    EXPECT_THROW((is_acute<3>(SimplexPoints<3, double>{
                     {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, bad}}})),
                 std::domain_error);
    const Cone cones[1] = {Cone::from_slope(1.0)};
    FaceCoordinates<2, double> face{{{{0, 0}, {1, 0}, {0.5, 1}}}, {0, 0, bad}};
    EXPECT_THROW((face_is_causal<2, double, double>(face, cones)), std::domain_error);
    // A degenerate (collinear) base with a non-finite time: still rejected, not "false".
    FaceCoordinates<2, double> flat{{{{0, 0}, {1, 0}, {2, 0}}}, {0, bad, 0}};
    EXPECT_THROW((face_is_causal<2, double, double>(flat, cones)), std::domain_error);
  }
}

}  // namespace tents

// Scale: the filters run on inputs scaled by exact powers of two, so that they decide at any
// magnitude as they do near 1 (issue 17, item 9: at 1e300 or 2^500 the filter never
// decided, and every decision went to the exact stages).
namespace tents {
namespace {

Rational exact_margin(const FaceCoordinates<2, double>& face, const Cone& c) {
  BasicCone<Rational> e;
  e.speed = to_rational(c.speed);
  e.slope = to_rational(c.slope);
  e.isotropic = c.isotropic;
  for (int i = 0; i < 6; ++i) e.metric[i] = to_rational(c.metric[i]);
  return cone_margin(face_gradient<Rational, 2>(face), e);
}

bool exactly_causal(const FaceCoordinates<2, double>& face, std::span<const Cone> cones) {
  if (face_gradient<Rational, 2>(face).det.is_zero()) return false;
  for (const Cone& c : cones) {
    if (exact_margin(face, c) < 0) return false;
  }
  return true;
}

FaceCoordinates<2, double> scaled_face(FaceCoordinates<2, double> face, int space, int time) {
  for (auto& y : face.space) {
    for (double& x : y) x = std::ldexp(x, space);
  }
  for (double& t : face.time) t = std::ldexp(t, time);
  return face;
}

TEST(Filtered, ScaledBoundHoldsIntoTheSubnormalRange) {
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int n = 0; n < 2000; ++n) {
    const Filtered x = Filtered(unit(random)) * Filtered(unit(random)) + Filtered(unit(random));
    const int k = -1022 + static_cast<int>(random() % 60);  // results near 2^-1022 and below
    const Filtered y = scaled(x, power_of_two(k));
    // The exact value of the scaled expression is 2^k times that of x: within y's bound.
    const Rational exact_x_low = to_rational(x.value) - to_rational(x.error);
    const Rational exact_x_high = to_rational(x.value) + to_rational(x.error);
    const Rational factor = to_rational(power_of_two(k));
    EXPECT_LE(to_rational(y.value) - to_rational(y.error), exact_x_low * factor);
    EXPECT_GE(to_rational(y.value) + to_rational(y.error), exact_x_high * factor);
  }
  EXPECT_EQ(scaled(Filtered(0.0), 0x1p-1000).error, 0.0);  // exact zero stays exact
  EXPECT_EQ(binary_exponent(0x1p-1074), -1074);
  EXPECT_EQ(binary_exponent(-0x1.8p1023), 1023);
  EXPECT_EQ(binary_exponent(0x1.ffffffffffffep-1023), -1023);
  const PowerOfTwoSplit s = split_power_of_two(0x1.4p-1060);
  EXPECT_EQ(s.mantissa, 1.25);
  EXPECT_EQ(s.exponent, -1060);
}

TEST(Filtered, SignOfDifferenceWithFarApartExponents) {
  // a 2^ea - b 2^eb with exponents thousands apart: decided without overflow or underflow.
  EXPECT_EQ(certain_sign_of_difference(Filtered(1.5), 3000, Filtered(1.0e300), 0), 1);
  EXPECT_EQ(certain_sign_of_difference(Filtered(1.5), -3000, Filtered(1.0), 0), -1);
  EXPECT_EQ(certain_sign_of_difference(Filtered(1.0), 10, Filtered(1024.0), 0), 0);
  EXPECT_EQ(certain_sign_of_difference(Filtered(1.0), 10, Filtered(1025.0), 0), -1);
  // A side exactly zero decides by the other's sign alone, however far apart.
  EXPECT_EQ(certain_sign_of_difference(Filtered(1.0), -5000, Filtered(0.0), 5000), 1);
  EXPECT_EQ(certain_sign_of_difference(Filtered(0.0), -5000, Filtered(-3.0), 5000), 1);
  EXPECT_EQ(certain_sign_of_difference(Filtered(HUGE_VAL), 0, Filtered(1.0), 0), std::nullopt);
}

// One face, its space scaled by 2^ks and its time by 2^kt with the slope scaled by
// 2^(kt - ks) (the same cone in the scaled units): the filter's answer never changes, and
// it is the exact answer.
TEST(CausalFace, FilterDecidesAtAnyScale) {
  const FaceCoordinates<2, double> face{{{{0.1, 0.3}, {0.8, 0.35}, {0.4, -0.5}}}, {0.3, 0.5, 0.95}};
  for (const double slope : {0.55, 0.9, 2.0}) {
    const Cone unit_cone = Cone::from_slope(slope);
    const Cone unit_cones[1] = {unit_cone};
    const std::optional<bool> at_one = face_causality_by_filter<2>(face, unit_cones);
    ASSERT_TRUE(at_one.has_value());
    for (int ks = -1020; ks <= 1020; ks += 60) {
      for (int kt : {-1020, -400, 0, 400, 1020}) {
        if (std::abs(kt - ks) > 1020) continue;  // the slope itself must stay a double
        const FaceCoordinates<2, double> f = scaled_face(face, ks, kt);
        const Cone cones[1] = {Cone::from_slope(std::ldexp(slope, kt - ks))};
        const std::optional<bool> quick = face_causality_by_filter<2>(f, cones);
        ASSERT_TRUE(quick.has_value()) << "space 2^" << ks << " time 2^" << kt;
        EXPECT_EQ(*quick, *at_one);
        EXPECT_EQ(face_is_causal<2>(f, std::span<const Cone>(cones)), exactly_causal(f, cones));
      }
    }
  }
}

// Random faces at random scales, near the cone and away from it, with isotropic and
// anisotropic cones of any magnitude: a filter that decides agrees with rationals, and it
// decides the generic ones.
TEST(CausalFace, ScaledFilterAgreesWithRationals) {
  std::mt19937_64 random(2017);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int decided = 0;
  int generic = 0;
  for (int n = 0; n < 1500; ++n) {
    const int ks = static_cast<int>(random() % 2090) - 1070;
    const int kt = static_cast<int>(random() % 2090) - 1070;
    FaceCoordinates<2, double> face{};
    for (auto& y : face.space) {
      for (double& x : y) x = std::ldexp(unit(random), ks);
    }
    for (double& t : face.time) t = std::ldexp(unit(random), kt);
    // The slope in the face's units (time over space), times the speed and the metric's
    // square root, so that the face's gradients are near the cone.
    const int speed_exponent = static_cast<int>(random() % 41) - 20;
    const int metric_exponent = n % 3 == 0 ? 2 * (static_cast<int>(random() % 600) - 300) : 0;
    Cone cone = Cone::from_slope(
        std::ldexp(0.5 + 0.5 * std::fabs(unit(random)),
                   std::clamp(kt - ks + speed_exponent + metric_exponent / 2, -1070, 1020)));
    cone.speed = std::ldexp(1.0, speed_exponent);
    if (metric_exponent != 0) {
      cone.isotropic = false;
      const double scale = std::ldexp(1.0, metric_exponent);
      cone.metric = {2.0 * scale, 0.5 * scale, 1.5 * scale, 0, 0, 1};
    }
    const bool near = n % 2 == 1;
    if (near) {
      // Put the face on the cone, to 2^-30 to 2^-60 of the time scale, by bisecting on t_2.
      double a = std::ldexp(-1.0, kt), b = std::ldexp(1.0, kt);
      const Cone one[1] = {cone};
      const bool causal_low = exactly_causal(face, one);
      for (int step = 0; step < 30 + n % 30; ++step) {
        face.time[2] = 0.5 * (a + b);
        (exactly_causal(face, one) == causal_low ? a : b) = face.time[2];
      }
    }
    const Cone cones[1] = {cone};
    const std::optional<bool> quick = face_causality_by_filter<2>(face, cones);
    const bool exact = exactly_causal(face, cones);
    if (quick) {
      EXPECT_EQ(*quick, exact) << "n = " << n;
      if (!near) ++decided;
    }
    if (!near) ++generic;
    EXPECT_EQ(face_is_causal<2>(face, std::span<const Cone>(cones)), exact);
  }
  EXPECT_GT(decided, generic * 9 / 10) << decided << " of " << generic;
}

TEST(Orientation, FilterDecidesAtAnyScaleEvenWithSpaceAndTimeApart) {
  // A space-time simplex (x, y, t) with space near 2^k and time near 2^-k: each column is
  // scaled on its own, so the filter decides for every k (it overflowed or underflowed).
  const SimplexPoints<3, double> p{
      {{0.1, 0.2, 0.3}, {1.1, 0.25, 0.5}, {0.3, 0.9, 0.4}, {0.2, 0.4, 1.3}}};
  const int sign = orientation_sign<3>(p);
  ASSERT_NE(sign, 0);
  for (int k = -1000; k <= 1000; k += 100) {
    SimplexPoints<3, double> q = p;
    for (auto& x : q) {
      x[0] = std::ldexp(x[0], k);
      x[1] = std::ldexp(x[1], k);
      x[2] = std::ldexp(x[2], -k);
    }
    filter_stats() = {};
    EXPECT_EQ(orientation_sign<3>(q), sign) << k;
    EXPECT_EQ(filter_stats().needed_exact, 0u) << k;
    EXPECT_EQ((orientation_determinant<Rational, 3>(q).sign()), sign);
  }
}

TEST(Acute, FilterDecidesAtAnyScale) {
  const SimplexPoints<3, double> regular{{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}};
  for (int k : {-1000, -500, 0, 500, 1000}) {
    SimplexPoints<3, double> q = regular;
    for (auto& x : q) {
      for (double& c : x) c = std::ldexp(c, k);
    }
    filter_stats() = {};
    EXPECT_TRUE(is_acute<3>(q)) << k;
    EXPECT_EQ(filter_stats().needed_exact, 0u) << k;
  }
}

}  // namespace
}  // namespace tents
