// ngstents' "edge" and "vol" progress rules (kernel/src/pitch/ngstents_rules.cpp,
// ngstents_vol_rule.cpp): exact ceilings on hand-computed cases, readiness, and whole slabs.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "progress_rule.hpp"
#include "tents/field/cone_field.hpp"
#include "tents/number/rational.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "test_meshes.hpp"

namespace tents {
namespace {

using testing::CollectingSink;

// The largest double <= q.
double largest_double_at_most(const Rational& q) {
  const double x = nearest_double(q);
  return to_rational(x) > q ? std::nextafter(x, -HUGE_VAL) : x;
}

double up(double x) {
  return std::nextafter(x, HUGE_VAL);
}

SpaceMesh build(const SpaceMeshData& data) {
  MeshOptions options;
  options.require_acute = false;
  return SpaceMesh::build(data, options);
}

struct Front {
  std::vector<double> time;
  std::vector<Cone> cone;
  double end_time;
  FrontView view(const SpaceMesh& mesh) const { return FrontView{mesh, time, cone, end_time}; }
};

Front flat(const SpaceMesh& mesh, const Cone& cone, double end_time) {
  return {std::vector<double>(mesh.vertex_count(), 0.0),
          std::vector<Cone>(mesh.vertex_count(), cone), end_time};
}

// The vertex of `mesh` at (x, y).
int vertex_at(const SpaceMesh& mesh, double x, double y) {
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    if (mesh.point(v)[0] == x && mesh.point(v)[1] == y) return v;
  }
  return -1;
}

TEST(NgstentsEdge, OneDimensionEdgeOverWaveSpeed) {
  const SpaceMesh mesh = build(testing::interval(1));
  for (double speed : {2.0, 3.0, 7.0}) {
    const Front front = flat(mesh, Cone::from_wave_speed(speed), 100.0);
    const auto rule = make_ngstents_edge_rule(mesh, front.cone);
    const double expected = largest_double_at_most(Rational(1) / to_rational(speed));
    EXPECT_EQ(rule->ceiling(0, front.view(mesh)), expected) << speed;
    EXPECT_EQ(rule->ceiling(1, front.view(mesh)), expected) << speed;
  }
  // 1 / 2 is a double: the ceiling is exactly it.
  const Front front = flat(mesh, Cone::from_wave_speed(2.0), 100.0);
  EXPECT_EQ(make_ngstents_edge_rule(mesh, front.cone)->ceiling(0, front.view(mesh)), 0.5);
}

TEST(NgstentsEdge, CeilingStopsAtTheSlabEnd) {
  const SpaceMesh mesh = build(testing::interval(1));
  Front front = flat(mesh, Cone::from_slope(3.0), 1.25);  // the rule allows 3
  const auto rule = make_ngstents_edge_rule(mesh, front.cone);
  EXPECT_EQ(rule->ceiling(0, front.view(mesh)), 1.25);
  front.time = {1.0, 1.25};
  EXPECT_EQ(rule->ceiling(0, front.view(mesh)), 1.25);
}

// The right triangle (0,0), (1,0), (0,1) at slope 1: both edges at the right angle have the
// local length 1/sqrt(2) (the height of (0,0) over the hypotenuse, below that of the other
// end, 1). The ceiling is the largest double below tau(u) + 1/sqrt(2), checked exactly
// against the next double up.
TEST(NgstentsEdge, IrrationalLengthIsDecidedExactly) {
  const SpaceMesh mesh = build(testing::mesh_data(2, {0, 0, 1, 0, 0, 1}, {0, 1, 2}));
  Front front = flat(mesh, Cone{}, 100.0);
  const auto rule = make_ngstents_edge_rule(mesh, front.cone);
  const int p = vertex_at(mesh, 0, 0);
  auto within = [](double t, double below) {
    const Rational d = to_rational(t) - to_rational(below);
    return d <= 0 || 2 * d * d <= 1;
  };
  double t = rule->ceiling(p, front.view(mesh));
  EXPECT_TRUE(within(t, 0.0));
  EXPECT_FALSE(within(up(t), 0.0));
  front.time[vertex_at(mesh, 1, 0)] = 0.1;
  front.time[vertex_at(mesh, 0, 1)] = 0.3;
  t = rule->ceiling(p, front.view(mesh));
  EXPECT_TRUE(within(t, 0.1));
  EXPECT_FALSE(within(up(t), 0.1));
  EXPECT_TRUE(within(t, 0.3));
}

// The corner tetrahedron: on the edge from the origin to (1,0,0), the face z = 0 gives the
// origin |P_f grad phi|^2 / |grad phi|^4 = (3 - 1) / 9, the other end 1: the local length
// is sqrt(2) / 3 on each of the origin's edges.
TEST(NgstentsEdge, LocalLengthInThreeDimensions) {
  const SpaceMesh mesh =
      build(testing::mesh_data(3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 1, 2, 3}));
  const Front front = flat(mesh, Cone{}, 100.0);
  const auto rule = make_ngstents_edge_rule(mesh, front.cone);
  int origin = -1;
  for (int v = 0; v < 4; ++v) {
    if (mesh.point(v)[0] == 0 && mesh.point(v)[1] == 0 && mesh.point(v)[2] == 0) origin = v;
  }
  auto within = [](double t) { return 9 * to_rational(t) * to_rational(t) <= 2; };
  const double t = rule->ceiling(origin, front.view(mesh));
  EXPECT_TRUE(within(t));
  EXPECT_FALSE(within(up(t)));
}

// c_e is the largest wave speed on the edge's elements: the fast vertex 2 slows the edge
// 1-2 only.
TEST(NgstentsEdge, WaveSpeedOfAnEdgeIsTheLargestOnItsElements) {
  const SpaceMesh mesh = build(testing::interval(2, 2.0));
  Front front = flat(mesh, Cone::from_wave_speed(1.0), 100.0);
  front.cone[2] = Cone::from_wave_speed(4.0);
  const auto rule = make_ngstents_edge_rule(mesh, front.cone);
  EXPECT_EQ(rule->ceiling(0, front.view(mesh)), 1.0);
  EXPECT_EQ(rule->ceiling(1, front.view(mesh)), 0.25);
  EXPECT_EQ(rule->ceiling(2, front.view(mesh)), 0.25);
}

// M = diag(4, 1) halves the rise along x and keeps it along y: on the right triangle the
// edges at (0,0) allow (1/sqrt(2)) / 2 and 1/sqrt(2).
TEST(NgstentsEdge, AnisotropicConeBoundsTheRiseAlongEachEdge) {
  const SpaceMesh mesh = build(testing::mesh_data(2, {0, 0, 1, 0, 0, 1}, {0, 1, 2}));
  Cone cone;
  cone.isotropic = false;
  cone.metric = {4, 0, 1, 0, 0, 1};
  Front front = flat(mesh, cone, 100.0);
  const auto rule = make_ngstents_edge_rule(mesh, front.cone);
  const int origin = vertex_at(mesh, 0, 0);
  auto square_at_most = [](double t, const Rational& bound) {
    return to_rational(t) * to_rational(t) <= bound;
  };
  double t = rule->ceiling(origin, front.view(mesh));
  EXPECT_TRUE(square_at_most(t, Rational(1, 8)));
  EXPECT_FALSE(square_at_most(up(t), Rational(1, 8)));
  front.time[vertex_at(mesh, 1, 0)] = 0.75;
  t = rule->ceiling(origin, front.view(mesh));
  EXPECT_TRUE(square_at_most(t, Rational(1, 2)));
  EXPECT_FALSE(square_at_most(up(t), Rational(1, 2)));
}

// On a legal base the edge rule's room is never below its flat-front room: always ready.
TEST(NgstentsEdge, LegalBasesAreReady) {
  const SpaceMesh mesh = build(testing::interval(2));
  Front front = flat(mesh, Cone{}, 100.0);
  const auto rule = make_ngstents_edge_rule(mesh, front.cone);
  EXPECT_TRUE(rule->ready(1, 0.0, front.view(mesh)));
  front.time = {0.3, 0.0, 0.01};
  EXPECT_TRUE(rule->ready(1, 0.0, front.view(mesh)));
}

TEST(NgstentsVol, OneDimensionConeRoot) {
  const SpaceMesh mesh = build(testing::interval(1));
  Front front = flat(mesh, Cone::from_wave_speed(2.0), 100.0);
  const auto rule = make_ngstents_vol_rule(mesh, front.cone);
  EXPECT_EQ(rule->ceiling(0, front.view(mesh)), 0.5);
  front.time[1] = 0.2;
  EXPECT_EQ(rule->ceiling(0, front.view(mesh)),
            largest_double_at_most(to_rational(0.2) + Rational(1, 2)));
}

// In 1D the cone root of the element is tau(u) + |e| / c: vol and edge agree on any front
// where the base is legal.
TEST(NgstentsVol, OneDimensionAgreesWithEdge) {
  const SpaceMesh mesh = build(testing::interval(6, 1.7));
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(0.0, 0.3);
  std::vector<Cone> cones(mesh.vertex_count());
  for (Cone& c : cones) c = Cone::from_wave_speed(1.0 + uniform(random));
  const auto edge = make_ngstents_edge_rule(mesh, cones);
  const auto vol = make_ngstents_vol_rule(mesh, cones);
  for (int trial = 0; trial < 200; ++trial) {
    Front front{std::vector<double>(mesh.vertex_count()), cones, 100.0};
    for (double& t : front.time) t = uniform(random);
    for (int p = 0; p < mesh.vertex_count(); ++p) {
      bool legal = true;
      for (int q : mesh.neighbours(p)) legal = legal && front.time[q] >= front.time[p];
      if (!legal) continue;
      EXPECT_EQ(vol->ceiling(p, front.view(mesh)), edge->ceiling(p, front.view(mesh)));
    }
  }
}

// The right triangle (0,0), (1,0), (0,1) at slope 1: at the right angle the cone root is
// 1/sqrt(2) and the local factor sqrt(2) is capped at 1; at (1, 0) the root is 1 and the
// factor 1/sqrt(2). Both ceilings are the largest double below 1/sqrt(2).
TEST(NgstentsVol, LocalFactorOnARightTriangle) {
  const SpaceMesh mesh = build(testing::mesh_data(2, {0, 0, 1, 0, 0, 1}, {0, 1, 2}));
  const Front front = flat(mesh, Cone{}, 100.0);
  const auto rule = make_ngstents_vol_rule(mesh, front.cone);
  auto within = [](double t) { return 2 * to_rational(t) * to_rational(t) <= 1; };
  for (int p : {vertex_at(mesh, 0, 0), vertex_at(mesh, 1, 0)}) {
    const double t = rule->ceiling(p, front.view(mesh));
    EXPECT_TRUE(within(t)) << p;
    EXPECT_FALSE(within(up(t))) << p;
  }
}

// Triangle p = (0,0), a = (1,0), b = (0.5,0.1), obtuse at b: raising a lowers p's cone root
// (grad phi_p . grad phi_a > 0); at tau(a) = 0.15 p's room (about 0.049) is below half its
// flat-front room (0.196 / 2), at 0.05 (about 0.149) it is not.
TEST(NgstentsVol, ReadinessIsHalfTheFlatFrontRoom) {
  const SpaceMesh mesh = build(testing::mesh_data(2, {0, 0, 1, 0, 0.5, 0.1}, {0, 1, 2}));
  Front front = flat(mesh, Cone{}, 100.0);
  const auto rule = make_ngstents_vol_rule(mesh, front.cone);
  const int p = vertex_at(mesh, 0, 0);
  EXPECT_TRUE(rule->ready(p, 0.0, front.view(mesh)));
  front.time[vertex_at(mesh, 1, 0)] = 0.05;
  EXPECT_TRUE(rule->ready(p, 0.0, front.view(mesh)));
  front.time[vertex_at(mesh, 1, 0)] = 0.15;
  EXPECT_FALSE(rule->ready(p, 0.0, front.view(mesh)));
  // The ceiling there: tau(p) + ct u, ct = |ab| / |pa| = sqrt(0.26); u is about 0.049.
  const double t = rule->ceiling(p, front.view(mesh));
  EXPECT_NEAR(t, std::sqrt(0.26) * 0.0489768143232493, 1e-12);
}

// A front above which the rule cone allows no causal gradient at all on the only element:
// ngstents' "no real root" case; the vertex does not rise.
TEST(NgstentsVol, NoConeRootMeansNoRise) {
  const SpaceMesh mesh = build(testing::mesh_data(2, {0, 0, 1, 0, 0, 1}, {0, 1, 2}));
  Front front = flat(mesh, Cone{}, 100.0);
  const auto rule = make_ngstents_vol_rule(mesh, front.cone);
  // tau(a) - tau(p) = 10, tau(b) = tau(p): raising p by w gives g = (10 - w, -w), and
  // |g|^2 >= 50 > 1 for every w.
  front.time[vertex_at(mesh, 1, 0)] = 5.0;
  front.time[vertex_at(mesh, 0, 1)] = -5.0;
  const int p = vertex_at(mesh, 0, 0);
  front.time[p] = -5.0;
  EXPECT_EQ(rule->ceiling(p, front.view(mesh)), -5.0);
  EXPECT_FALSE(rule->ready(p, -5.0, front.view(mesh)));
}

// p = (0,0), a = (1,0), b = (0,2) with M = 5 I: at tau(a) - tau(b) = 1 the cone is tangent
// to the front's line of gradients, a double root at w = 4/5 (the discriminant is exactly 0,
// which no double filter can tell apart from a small number of either sign). One ulp of
// tau(a) more and there is no root (no rise); one ulp less and two roots close to 4/5.
TEST(NgstentsVol, TangentConeIsDecidedExactly) {
  const SpaceMesh mesh = build(testing::mesh_data(2, {0, 0, 1, 0, 0, 2}, {0, 1, 2}));
  Cone cone;
  cone.isotropic = false;
  cone.metric = {5, 0, 5, 0, 0, 1};
  Front front = flat(mesh, cone, 100.0);
  const auto rule = make_ngstents_vol_rule(mesh, front.cone);
  const int p = vertex_at(mesh, 0, 0);
  const int a = vertex_at(mesh, 1, 0);
  front.time[a] = 1.0;
  EXPECT_EQ(rule->ceiling(p, front.view(mesh)), largest_double_at_most(Rational(4, 5)));
  front.time[a] = up(1.0);
  EXPECT_EQ(rule->ceiling(p, front.view(mesh)), 0.0);
  front.time[a] = std::nextafter(1.0, 0.0);
  const double t = rule->ceiling(p, front.view(mesh));
  EXPECT_NEAR(t, 0.8, 1e-7);
  EXPECT_GT(t, 0.8);
}

// Random triangles and fronts against an independent long-double evaluation of the two
// formulas (heights and the cone root from the triangle's geometry directly): the exact
// ceiling is within a few ulps of it, except where the root is ill-conditioned.
TEST(NgstentsRules, MatchAnIndependentEvaluationOnRandomTriangles) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::uniform_real_distribution<double> rise(0.0, 0.2);
  std::uniform_real_distribution<double> speed(0.5, 2.0);
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::vector<double> xy{
        0.0, 0.0, coordinate(random), coordinate(random), coordinate(random), coordinate(random)};
    using L = long double;
    const L ax = xy[2], ay = xy[3], bx = xy[4], by = xy[5];
    const L cross = ax * by - ay * bx;
    if (std::fabs(static_cast<double>(cross)) < 0.05) continue;
    const std::vector<int> tri = cross > 0 ? std::vector<int>{0, 1, 2} : std::vector<int>{0, 2, 1};
    const SpaceMesh mesh = build(testing::mesh_data(2, xy, tri));
    const double c = speed(random);
    Front front = flat(mesh, Cone::from_wave_speed(c), 100.0);
    const int p = vertex_at(mesh, 0, 0);
    const int a = vertex_at(mesh, xy[2], xy[3]);
    const int b = vertex_at(mesh, xy[4], xy[5]);
    const double ta = rise(random), tb = rise(random);
    front.time[a] = ta;
    front.time[b] = tb;
    // Heights over the opposite sides, and the gradients (grad phi_a = perp(b) / cross...).
    auto length = [](L x, L y) { return std::sqrt(x * x + y * y); };
    const L area2 = std::fabs(cross);
    const L hp = area2 / length(bx - ax, by - ay), ha = area2 / length(bx, by),
            hb = area2 / length(ax, ay);
    const L edge = std::min(ta + std::min(hp, ha) / c, tb + std::min(hp, hb) / c);
    const L gax = by / cross, gay = -bx / cross, gbx = -ay / cross, gby = ax / cross;
    const L gpx = -gax - gbx, gpy = -gay - gby;
    const L g0x = ta * gax + tb * gbx, g0y = ta * gay + tb * gby;
    const L a2 = gpx * gpx + gpy * gpy, a1 = 2 * (g0x * gpx + g0y * gpy),
            a0 = g0x * g0x + g0y * g0y - 1 / (L(c) * c);
    const L disc = a1 * a1 - 4 * a2 * a0;
    const L ct =
        std::min<L>(1, length(bx - ax, by - ay) / std::max(length(ax, ay), length(bx, by)));
    const auto edge_rule = make_ngstents_edge_rule(mesh, front.cone);
    EXPECT_NEAR(edge_rule->ceiling(p, front.view(mesh)), static_cast<double>(edge), 1e-14);
    if (disc < 1e-6 * a1 * a1) continue;
    const L vol = ct * (-a1 + std::sqrt(disc)) / (2 * a2);
    const auto vol_rule = make_ngstents_vol_rule(mesh, front.cone);
    EXPECT_NEAR(vol_rule->ceiling(p, front.view(mesh)), static_cast<double>(std::max<L>(vol, 0)),
                1e-12);
    ++compared;
  }
  EXPECT_GT(compared, 100);
}

// The pitcher under the rule: every apex at most the rule's ceiling, every face causal.
template <int Dim>
void expect_pitch_under_rule(const SpaceMeshData& data, ProgressMode mode, double until) {
  const SpaceMesh mesh = build(data);
  const std::vector<double> times(mesh.vertex_count(), 0.0);
  const std::vector<Cone> cones(mesh.vertex_count(), Cone::from_slope(1.0));
  PitchOptions options;
  options.end_time = until;
  options.mode = mode;
  CollectingSink sink;
  sink.dimension = Dim;
  const auto pitcher = make_pitcher(mesh, times, cones, options, sink);
  long tents = 0;
  while (auto tent = pitcher->propose()) {
    ASSERT_LE(tent->apex, pitcher->rule_ceiling(tent->base));
    pitcher->commit(*tent, cones[tent->base]);
    ASSERT_LT(++tents, 1000000);
  }
  EXPECT_TRUE(pitcher->finished()) << progress_mode_name(mode);
  for (const auto& s : sink.simplices) EXPECT_EQ(sink.orientation<Dim>(s), 1);
}

TEST(NgstentsPitch, EveryApexWithinTheRule) {
  for (ProgressMode mode : {ProgressMode::ngstents_edge, ProgressMode::ngstents_vol}) {
    expect_pitch_under_rule<1>(testing::interval(10), mode, 2.0);
    expect_pitch_under_rule<2>(testing::equilateral_patch(4, 4), mode, 1.0);
    expect_pitch_under_rule<3>(testing::icosahedral_star(), mode, 1.0);
  }
}

SlabResult pitch(const SpaceMeshData& data, const ConeField& field, ProgressMode mode, double until,
                 CollectingSink& sink) {
  const SpaceMesh mesh = build(data);
  sink.dimension = mesh.dimension();
  PitchOptions options;
  options.end_time = until;
  options.mode = mode;
  return pitch_slab(mesh, field, {}, 0.0, options, sink);
}

// Exact checks of a pitched slab (CollectingSink::first_invalid_simplex).
template <int Dim>
void expect_causal_outer_faces(const CollectingSink& sink) {
  EXPECT_EQ(sink.first_invalid_simplex<Dim>(), -1);
}

TEST(NgstentsPitch, SlabsReachTheEndOnAcuteMeshes) {
  for (ProgressMode mode : {ProgressMode::ngstents_edge, ProgressMode::ngstents_vol}) {
    for (const char* spec : {"", "sine:0.8,0.3,1", "aniso:1.0,0.5,0.3", "pulse:1,0.3,2"}) {
      const auto field = *spec ? named_field(spec) : wave_speed_field(2.0);
      {
        CollectingSink sink;
        const SlabResult r = pitch(testing::interval(10), *field, mode, 1.0, sink);
        EXPECT_TRUE(r.completed) << progress_mode_name(mode) << " " << spec;
        expect_causal_outer_faces<1>(sink);
      }
      {
        CollectingSink sink;
        const SlabResult r = pitch(testing::equilateral_patch(4, 4), *field, mode, 1.0, sink);
        EXPECT_TRUE(r.completed) << progress_mode_name(mode) << " " << spec;
        expect_causal_outer_faces<2>(sink);
      }
    }
    CollectingSink sink;
    const SlabResult r =
        pitch(testing::icosahedral_star(), *constant_slope_field(1.0), mode, 1.0, sink);
    EXPECT_TRUE(r.completed) << progress_mode_name(mode);
    expect_causal_outer_faces<3>(sink);
  }
}

// A 3 x 3 grid of unit squares, each cut along one diagonal: right triangles, not acute.
SpaceMeshData right_triangle_grid(int n) {
  std::vector<double> xy;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      xy.push_back(i);
      xy.push_back(j);
    }
  std::vector<int> tri;
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      tri.insert(tri.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      tri.insert(tri.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return testing::mesh_data(2, xy, tri);
}

// A fan of four triangles around (0, 0) with one angle of about 127 degrees each side of
// the x axis: obtuse.
SpaceMeshData obtuse_fan() {
  return testing::mesh_data(2, {0, 0, 1, 0, -0.6, 0.8, -1, 0, -0.6, -0.8},
                            {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1});
}

// A deterministic number in [-1, 1) from (seed, i) (splitmix64: the same on every platform,
// unlike the standard distributions).
double scatter(std::uint64_t seed, std::uint64_t i) {
  std::uint64_t z = seed * 0x9e3779b97f4a7c15ULL + i * 0xbf58476d1ce4e5b9ULL + 1;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1p-52 - 1.0;
}

// right_triangle_grid(n) with the interior vertices moved by up to `amount` in x and y:
// obtuse triangles.
SpaceMeshData perturbed_grid(int n, double amount, std::uint64_t seed) {
  SpaceMeshData data = right_triangle_grid(n);
  std::vector<double> xy;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool boundary = i == 0 || j == 0 || i == n || j == n;
      const auto k = static_cast<std::uint64_t>(2 * (j * (n + 1) + i));
      xy.push_back(i + (boundary ? 0.0 : amount * scatter(seed, k)));
      xy.push_back(j + (boundary ? 0.0 : amount * scatter(seed, k + 1)));
    }
  std::vector<int> tri(data.simplices.begin(), data.simplices.end());
  return testing::mesh_data(2, xy, tri);
}

// Non-acute meshes on which the paper's rule stalls (every seed and amount tried: 1-5,
// 0.16-0.32, at T = 5): both rules reach T, with every outer face causal.
TEST(NgstentsPitch, ReachTheEndOnNonAcuteMeshes) {
  const auto field = constant_slope_field(1.0);
  for (ProgressMode mode : {ProgressMode::ngstents_edge, ProgressMode::ngstents_vol}) {
    for (const auto& data : {right_triangle_grid(3), obtuse_fan(), perturbed_grid(8, 0.32, 1),
                             perturbed_grid(8, 0.24, 2)}) {
      CollectingSink sink;
      const SlabResult r = pitch(data, *field, mode, 3.0, sink);
      EXPECT_TRUE(r.completed) << progress_mode_name(mode) << " " << describe_stuck_details(r);
      expect_causal_outer_faces<2>(sink);
    }
  }
}

// No double above the front keeps a face causal (slope times edge below half an ulp of the
// time, as in PitchSlab.StuckBasesAreNamed): under either rule the slab stops, every base
// named with its time and what the rule and causality allow (nothing above it).
TEST(NgstentsPitch, StallEndsWithTheStuckBasesNamed) {
  const auto field = constant_slope_field(1e-3);
  const SpaceMesh mesh = build(testing::interval(4));
  for (ProgressMode mode : {ProgressMode::ngstents_edge, ProgressMode::ngstents_vol}) {
    PitchOptions options;
    options.end_time = 1e15 + 2;
    options.mode = mode;
    CollectingSink sink;
    const SlabResult r = pitch_slab(mesh, *field, {}, 1e15, options, sink);
    ASSERT_FALSE(r.completed);
    EXPECT_EQ(r.stuck_base_count, 5);
    ASSERT_EQ(r.stuck_details.size(), 5u);
    for (const auto& d : r.stuck_details) {
      EXPECT_EQ(d.time, 1e15);
      EXPECT_EQ(d.rule_allows, 1e15);
      EXPECT_EQ(d.causality_allows, 1e15);
    }
  }
}

// The rules' bounds scale with the mesh, and a power of two scales every double exactly: the
// same tents, their times scaled, at 2^-600 and 2^600 (the filters work in each element's
// own unit, so that neither scale falls back to rationals more often).
TEST(NgstentsPitch, SameTentsAtAnyScale) {
  const auto field = constant_slope_field(1.0);
  for (ProgressMode mode : {ProgressMode::ngstents_edge, ProgressMode::ngstents_vol}) {
    for (int dim : {1, 2, 3}) {
      std::vector<double> unit_tops;
      for (int e : {0, -600, 600}) {
        const double h = std::ldexp(1.0, e);
        SpaceMeshData data = dim == 1   ? testing::interval(8, h)
                             : dim == 2 ? perturbed_grid(4, 0.3, 1)
                                        : testing::icosahedral_star();
        if (dim > 1) {
          for (auto& c : data.coordinates) c *= to_rational(h);
        }
        CollectingSink sink;
        const SlabResult r = pitch(data, *field, mode, 2.0 * h, sink);
        ASSERT_TRUE(r.completed) << progress_mode_name(mode) << " " << dim << " " << e;
        std::vector<double> tops;
        for (const auto& t : sink.tents) tops.push_back(std::ldexp(t.top, -e));
        if (e == 0) {
          unit_tops = tops;
        } else {
          EXPECT_EQ(tops, unit_tops) << progress_mode_name(mode) << " " << dim << " " << e;
        }
      }
    }
  }
}

// n^3 unit cubes, each cut into the six tetrahedra around its main diagonal (Kuhn): right
// dihedral angles, not acute; with the interior vertices moved by up to `amount`.
SpaceMeshData kuhn_cubes(int n, double amount, std::uint64_t seed) {
  std::vector<double> xyz;
  auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const bool boundary = i == 0 || j == 0 || k == 0 || i == n || j == n || k == n;
        const auto v = static_cast<std::uint64_t>(3 * id(i, j, k));
        xyz.push_back(i + (boundary ? 0.0 : amount * scatter(seed, v)));
        xyz.push_back(j + (boundary ? 0.0 : amount * scatter(seed, v + 1)));
        xyz.push_back(k + (boundary ? 0.0 : amount * scatter(seed, v + 2)));
      }
  std::vector<int> tets;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& perm : perms) {
          int c[3] = {i, j, k};
          tets.push_back(id(c[0], c[1], c[2]));
          for (int axis : perm) {
            ++c[axis];
            tets.push_back(id(c[0], c[1], c[2]));
          }
        }
  return testing::mesh_data(3, xyz, tets);
}
// Kuhn cubes, plain and moved (the paper's rule stalls on the moved one at T = 3): both
// rules reach T in 3D too.
TEST(NgstentsPitch, ReachTheEndOnKuhnCubes) {
  const auto field = constant_slope_field(1.0);
  for (ProgressMode mode : {ProgressMode::ngstents_edge, ProgressMode::ngstents_vol}) {
    for (const auto& data : {kuhn_cubes(2, 0.0, 1), kuhn_cubes(3, 0.2, 1)}) {
      CollectingSink sink;
      const SlabResult r = pitch(data, *field, mode, 3.0, sink);
      EXPECT_TRUE(r.completed) << progress_mode_name(mode) << " " << describe_stuck_details(r);
      expect_causal_outer_faces<3>(sink);
    }
  }
}

}  // namespace
}  // namespace tents
