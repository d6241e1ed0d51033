// The certifier's own cone test (cone_test.hpp: the normal by cofactors) on hand-built faces
// exactly on the cone, one ulp inside and one ulp outside, isotropic and anisotropic, in 1D,
// 2D and 3D x TIME, for double and rational inputs; its slope ratio rounded correctly; and
// the report's largest ratio on meshes whose exact largest ratio is 1.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cone_test.hpp"
#include "tents/predicates/orientation.hpp"
#include "test_meshes.hpp"

namespace tents::verify {
namespace {

using namespace testing;
using detail::ConeFace;
using detail::ConeTest;

using Points = std::vector<std::vector<double>>;

template <int N, class Input>
ConeFace<N, Input> face_of(const std::vector<std::vector<Input>>& points,
                           const std::vector<BasicCone<Input>>& cones) {
  ConeFace<N, Input> face;
  for (int i = 0; i <= N; ++i) {
    for (int j = 0; j <= N; ++j) face.points[i][j] = points[i][j];
    face.cones[i] = cones.size() == 1 ? cones[0] : cones[i];
  }
  return face;
}

ExactCone exact_cone(const Cone& c) {
  ExactCone e;
  e.speed = to_rational(c.speed);
  e.slope = to_rational(c.slope);
  e.isotropic = c.isotropic;
  for (int k = 0; k < 6; ++k) e.metric[k] = to_rational(c.metric[k]);
  return e;
}

std::vector<std::vector<Rational>> exact_points(const Points& points) {
  std::vector<std::vector<Rational>> out;
  for (const auto& p : points) {
    out.emplace_back();
    for (const double x : p) out.back().push_back(to_rational(x));
  }
  return out;
}

// The reference, written apart from both formulations: g solves (y_i - y_0) . g = t_i - t_0
// by Gauss-Jordan over rationals; ratio^2 = max over the vertices of speed^2 g^T M g / slope^2.
template <int N>
Rational reference_ratio_squared(const std::vector<std::vector<Rational>>& points,
                                 const std::vector<ExactCone>& cones) {
  std::vector<std::vector<Rational>> a(N, std::vector<Rational>(N + 1));
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) a[i][j] = points[i + 1][j] - points[0][j];
    a[i][N] = points[i + 1][N] - points[0][N];
  }
  for (int c = 0; c < N; ++c) {
    int pivot = c;
    while (a[pivot][c] == 0) ++pivot;  // the test faces are never degenerate
    std::swap(a[c], a[pivot]);
    for (int r = 0; r < N; ++r) {
      if (r == c) continue;
      const Rational f = a[r][c] / a[c][c];
      for (int k = c; k <= N; ++k) a[r][k] -= f * a[c][k];
    }
  }
  std::vector<Rational> g(N);
  for (int i = 0; i < N; ++i) g[i] = a[i][N] / a[i][i];
  Rational largest(0);
  for (int v = 0; v <= N; ++v) {
    const ExactCone& cone = cones.size() == 1 ? cones[0] : cones[v];
    Rational quadratic(0);
    for (int i = 0; i < N; ++i) {
      for (int j = 0; j < N; ++j) {
        const Rational m = cone.isotropic
                               ? Rational(i == j ? 1 : 0)
                               : cone.metric[packed_index(std::min(i, j), std::max(i, j))];
        quadratic += g[i] * m * g[j];
      }
    }
    largest = std::max(largest,
                       Rational(cone.speed * cone.speed * quadratic / (cone.slope * cone.slope)));
  }
  return largest;
}

// r is the double nearest sqrt(r2): r2 lies between the squares of the midpoints around r.
void expect_rounded_root(double r, const Rational& r2) {
  const Rational below = (to_rational(std::nextafter(r, 0.0)) + to_rational(r)) / 2;
  const Rational above = (to_rational(r) + to_rational(std::nextafter(r, 2 * r + 1))) / 2;
  EXPECT_LE(below * below, r2) << r;
  EXPECT_GE(above * above, r2) << r;
}

// side(f_0 + e_t) of causality.cpp: the orientation of the face's points and f_0 + e_t.
template <int N>
int up_side(const std::vector<std::vector<Rational>>& points) {
  SimplexPoints<N + 1, Rational> p;
  for (int i = 0; i <= N; ++i) {
    for (int j = 0; j <= N; ++j) p[i][j] = points[i][j];
  }
  p[N + 1] = p[0];
  p[N + 1][N] += 1;
  return orientation_sign<N + 1>(p);
}

enum class Where { on, inside, outside };

// Decides the face with double and with rational inputs; checks the verdict, the side above,
// the exact comparison of the ratio with 1 and the rounded ratio against the reference.
template <int N>
void check_face(const Points& points, const std::vector<Cone>& cones, Where where) {
  SCOPED_TRACE(where == Where::on ? "on the cone" : where == Where::inside ? "inside" : "outside");
  const auto exact = exact_points(points);
  std::vector<ExactCone> exact_cones;
  for (const Cone& c : cones) exact_cones.push_back(exact_cone(c));
  const Rational r2 = reference_ratio_squared<N>(exact, exact_cones);
  const int expected_compare = where == Where::on ? 0 : where == Where::inside ? -1 : 1;

  const ConeFace<N, double> quick =
      face_of<N, double>(std::vector<std::vector<double>>(points.begin(), points.end()), cones);
  const ConeFace<N, Rational> slow = face_of<N, Rational>(exact, exact_cones);
  const ConeTest a = detail::test_face<N>(quick, nullptr);
  const ConeTest b = detail::test_face<N>(slow, nullptr);
  EXPECT_EQ(a.causal, where != Where::outside);
  EXPECT_EQ(b.causal, where != Where::outside);
  EXPECT_FALSE(a.vertical);
  if (a.causal) {
    EXPECT_EQ(a.up, up_side<N>(exact));
    EXPECT_EQ(b.up, a.up);
  }
  EXPECT_EQ(detail::compare_ratio<N>(quick, nullptr, 1.0), expected_compare);
  EXPECT_EQ(detail::compare_ratio<N>(slow, nullptr, 1.0), expected_compare);
  const double ra = detail::rounded_ratio<N>(quick, nullptr, a.ratio);
  const double rb = detail::rounded_ratio<N>(slow, nullptr, b.ratio);
  EXPECT_EQ(ra, rb);
  expect_rounded_root(ra, r2);
  if (where == Where::on) {
    EXPECT_EQ(ra, 1.0);
  }
  // The bounds the test reports hold.
  EXPECT_LE(a.ratio.lo, ra);
  EXPECT_GE(a.ratio.hi, ra);
  // No hint needed: the bisection finds the same double from the widest bounds.
  EXPECT_EQ(detail::rounded_ratio<N>(quick, nullptr, {}), ra);
}

// Moves coordinate j of vertex v one ulp towards +infinity (up) or -infinity.
Points nudged(Points p, int v, int j, bool up) {
  p[v][j] = std::nextafter(p[v][j], up ? HUGE_VAL : -HUGE_VAL);
  return p;
}

// `inside_up`: whether the nudge towards +infinity moves the face inside the cone.
template <int N>
void check_on_inside_outside(const Points& on, const std::vector<Cone>& cones, int v, int j,
                             bool inside_up) {
  check_face<N>(on, cones, Where::on);
  check_face<N>(nudged(on, v, j, inside_up), cones, Where::inside);
  check_face<N>(nudged(on, v, j, !inside_up), cones, Where::outside);
}

Cone anisotropic(std::array<double, 6> metric, double slope = 1.0, double speed = 1.0) {
  Cone c;
  c.isotropic = false;
  c.metric = metric;
  c.slope = slope;
  c.speed = speed;
  return c;
}

TEST(CausalityFormulation, OneDimensionIsotropic) {
  // Slope 3/4: the face from (0, 0) to (1, 3/4) is on the cone.
  check_on_inside_outside<1>({{0, 0}, {1, 0.75}}, {Cone::from_slope(0.75)}, 1, 1, false);
}

TEST(CausalityFormulation, OneDimensionWaveSpeed) {
  // Wave speed 3: rising 1 over 3 is on the cone; a longer run is inside.
  check_on_inside_outside<1>({{0, 0}, {3, 1}}, {Cone::from_wave_speed(3)}, 1, 0, true);
}

TEST(CausalityFormulation, OneDimensionAnisotropic) {
  // M = (4): 4 g^2 <= 1, g = 1/2 on the cone.
  check_on_inside_outside<1>({{0, 0}, {1, 0.5}}, {anisotropic({4, 0, 0, 0, 0, 0})}, 1, 1, false);
}

TEST(CausalityFormulation, TwoDimensionsIsotropic) {
  // g = (3/4, 1), |g| = 5/4.
  check_on_inside_outside<2>({{0, 0, 0}, {1, 0, 0.75}, {0, 1, 1}}, {Cone::from_slope(1.25)}, 2, 2,
                             false);
}

TEST(CausalityFormulation, TwoDimensionsIsotropicGeneralPosition) {
  // The same gradient on a triangle in general position (times exact doubles), where the
  // double formulas round: the exact test must still find it on the cone.
  check_on_inside_outside<2>(
      {{34, 1, 0}, {-16, 16.333333333333332, -22.166666666666668}, {8, 5, -15.5}},
      {Cone::from_slope(1.25)}, 2, 2, true);
}

TEST(CausalityFormulation, TwoDimensionsAnisotropic) {
  // M = [[1, 1], [1, 2]], g = (1, -1): g^T M g = 1 - 2 + 2 = 1; moving g_1 towards 0 is
  // inside (the derivative in g_1 is 2 + 4 g_1 = -2).
  check_on_inside_outside<2>({{0, 0, 0}, {1, 0, 1}, {0, 1, -1}}, {anisotropic({1, 1, 2, 0, 0, 0})},
                             2, 2, true);
}

TEST(CausalityFormulation, TwoDimensionsOneStrictVertex) {
  // Causal at vertices 0 and 1 with room to spare; vertex 2's cone is the one it touches.
  const std::vector<Cone> cones = {Cone::from_slope(2), Cone::from_slope(2),
                                   Cone::from_slope(1.25)};
  check_on_inside_outside<2>({{0, 0, 0}, {1, 0, 0.75}, {0, 1, 1}}, cones, 2, 2, false);
}

TEST(CausalityFormulation, ThreeDimensionsIsotropic) {
  // g = (1, 2, 2), |g| = 3.
  check_on_inside_outside<3>({{0, 0, 0, 0}, {1, 0, 0, 1}, {0, 1, 0, 2}, {0, 0, 1, 2}},
                             {Cone::from_slope(3)}, 3, 3, false);
}

TEST(CausalityFormulation, ThreeDimensionsAnisotropic) {
  // M = [[1, 0, 1], [0, 1, 0], [1, 0, 2]], g = (1, 0, -1): 1 - 2 + 2 = 1.
  check_on_inside_outside<3>({{0, 0, 0, 0}, {1, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 1, -1}},
                             {anisotropic({1, 0, 1, 1, 0, 2})}, 3, 3, true);
}

TEST(CausalityFormulation, ThreeDimensionsWaveSpeedAndAnisotropicMix) {
  // Vertex 0: wave speed 2 (|g| <= 1/2); others: M = diag(1, 1, 4), slope 1. g = (0, 0, 1/2)
  // is on both cones.
  const Cone aniso = anisotropic({1, 0, 1, 0, 0, 4});
  check_on_inside_outside<3>({{0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0.5}},
                             {Cone::from_wave_speed(2), aniso, aniso, aniso}, 3, 3, false);
}

TEST(CausalityFormulation, RationalInputsOffTheDoubles) {
  // Slope 1/3 and times 1/3 and 1/3 -+ 10^-30: only the rational instantiation sees them.
  const auto face = [](const char* t) {
    return detail::ConeFace<1, Rational>{
        {{{q("0"), q("0")}, {q("1"), q(t)}}},
        {ExactCone::from_slope(q("1/3")), ExactCone::from_slope(q("1/3"))}};
  };
  const auto on = face("1/3");
  const auto inside = face("0.333333333333333333333333333332");
  const auto outside = face("0.333333333333333333333333333334");
  EXPECT_TRUE(detail::test_face<1>(on, nullptr).causal);
  EXPECT_EQ(detail::compare_ratio<1>(on, nullptr, 1.0), 0);
  EXPECT_EQ(detail::rounded_ratio<1>(on, nullptr), 1.0);
  EXPECT_TRUE(detail::test_face<1>(inside, nullptr).causal);
  EXPECT_EQ(detail::compare_ratio<1>(inside, nullptr, 1.0), -1);
  EXPECT_FALSE(detail::test_face<1>(outside, nullptr).causal);
  EXPECT_EQ(detail::compare_ratio<1>(outside, nullptr, 1.0), 1);
  EXPECT_EQ(detail::rounded_ratio<1>(outside, nullptr), 1.0);  // 1 + 2e-30 rounds to 1
}

TEST(CausalityFormulation, VerticalFaceIsNotCausal) {
  // A face whose projection is a segment (n_t = 0) without a vertical edge.
  const ConeFace<2, double> face =
      face_of<2, double>({{0, 0, 0}, {1, 1, 1}, {2, 2, 5}}, {Cone::from_slope(1)});
  const ConeTest t = detail::test_face<2>(face, nullptr);
  EXPECT_FALSE(t.causal);
  EXPECT_TRUE(t.vertical);
}

// ---- The report's largest ratio: exactly 1 where the exact largest ratio is 1.

// The general-position face above, between a simplex below and one above (slope 5/4).
TEST(CausalityFormulation, LargestRatioOnTheConeIsExactlyOneInDoubles) {
  const std::vector<std::vector<Rational>> face =
      exact_points({{34, 1, 0}, {-16, 16.333333333333332, -22.166666666666668}, {8, 5, -15.5}});
  std::vector<std::vector<Rational>> points = face;
  points.push_back({q("9"), q("7"), q("-1000")});
  points.push_back({q("9"), q("7"), q("1000")});
  CertifyOptions options;
  options.cones = {ExactCone::from_slope(q("1.25"))};
  const Certificate c = certify(make_mesh(2, points, {{0, 1, 2, 3}, {0, 1, 2, 4}}), options);
  EXPECT_EQ(c.arithmetic, "filtered doubles");
  EXPECT_EQ(c.interior_faces, 1);
  EXPECT_EQ(c.causal_faces, 1);
  EXPECT_EQ(c.largest_slope_ratio, 1.0);  // the doubles' formula gave 1.0000000000000002
}

// 1D with decimals that are not doubles: slope exactly 1 from (0.2, 0.1) to (0.5, 0.4).
TEST(CausalityFormulation, LargestRatioOnTheConeIsExactlyOneInRationals) {
  const SpaceTimeMeshData mesh = make_mesh(
      1, {{q("0.2"), q("0.1")}, {q("0.5"), q("0.4")}, {q("0.5"), q("0.1")}, {q("0.2"), q("0.4")}},
      {{0, 2, 1}, {0, 1, 3}});
  const Certificate c = certify(mesh, wave_speed_one());
  EXPECT_EQ(c.arithmetic, "rationals");
  EXPECT_EQ(c.causal_faces, 1);
  EXPECT_EQ(c.largest_slope_ratio, 1.0);  // the rounded doubles gave 1.0000000000000002
}

// Many faces at ratios a few ulps around 1: the largest is rounded correctly, and every
// face's ratio is at most it.
TEST(CausalityFormulation, LargestRatioAmongManyNearOne) {
  // A strip of 1D x TIME triangles: faces from (i, 0) to (i + 1, s_i) with s_i within a few
  // ulps of the slope 3/4; the largest ratio is max s_i / (3/4).
  std::vector<std::vector<Rational>> points;
  std::vector<std::vector<int>> simplices;
  double largest = 0;
  for (int i = 0; i < 12; ++i) {
    double s = 0.75;
    for (int k = 0; k < (i * 7) % 5; ++k) s = std::nextafter(s, i % 2 ? 1.0 : 0.0);
    largest = std::max(largest, s);
    const int b = static_cast<int>(points.size());
    points.push_back({Rational(10 * i), Rational(0)});
    points.push_back({Rational(10 * i + 1), to_rational(s)});
    points.push_back({Rational(10 * i + 1), Rational(-1)});
    points.push_back({Rational(10 * i), Rational(2)});
    simplices.push_back({b, b + 2, b + 1});
    simplices.push_back({b, b + 1, b + 3});
  }
  CertifyOptions options;
  options.cones = {ExactCone::from_slope(q("3/4"))};
  const Certificate c = certify(make_mesh(1, points, simplices), options);
  EXPECT_EQ(c.interior_faces, 12);
  const Rational ratio = to_rational(largest) / q("3/4");
  expect_rounded_root(c.largest_slope_ratio, ratio * ratio);
  EXPECT_GT(c.largest_slope_ratio, 1.0);
}

}  // namespace
}  // namespace tents::verify
