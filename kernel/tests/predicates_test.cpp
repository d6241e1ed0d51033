#include <gtest/gtest.h>

#include <cmath>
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
