// The same mesh and slab scaled by a power of two give the same tents (issue 17, items 2 and
// 9): the filters decide as often at any scale, the apex guesses stay finite, and the
// heuristic keys keep their order. Scaling space and time by 2^k keeps the cones (a slope
// is time over space); scaling space alone by 2^k and the slope by 2^-k is the same
// geometry too.

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "tents/field/cone_field.hpp"
#include "tents/number/sign.hpp"
#include "tents/pitch/apex_guess.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "test_meshes.hpp"

namespace tents {
namespace {

using testing::CollectingSink;

constexpr int kScales[] = {-1000, -500, -100, 0, 100, 500, 1000};
constexpr Heuristic kHeuristics[] = {Heuristic::lowest_apex, Heuristic::optimal_face_angle,
                                     Heuristic::max_volume, Heuristic::lowest_node};

SpaceMeshData scaled_mesh(SpaceMeshData data, int k) {
  const Rational factor = to_rational(std::ldexp(1.0, k));
  for (Rational& x : data.coordinates) x *= factor;
  return data;
}

struct Run {
  SlabResult result;
  CollectingSink sink;
  FilterStats filter;
};

Run pitch_scaled(const SpaceMeshData& data, int space_exponent, int time_exponent, double until,
                 Heuristic heuristic) {
  Run run;
  const SpaceMesh mesh = SpaceMesh::build(scaled_mesh(data, space_exponent), {});
  run.sink.dimension = mesh.dimension();
  const auto field = constant_slope_field(std::ldexp(1.0, time_exponent - space_exponent));
  PitchOptions options;
  options.end_time = std::ldexp(until, time_exponent);
  options.heuristic = heuristic;
  filter_stats() = {};
  run.result = pitch_slab(mesh, *field, {}, 0.0, options, run.sink);
  run.filter = filter_stats();
  return run;
}

double decided_share(const FilterStats& f) {
  return static_cast<double>(f.decided_by_filter) /
         static_cast<double>(f.decided_by_filter + f.needed_exact);
}

// Same bases in the same order, the same bottoms and apexes times 2^time_exponent, and the
// filter deciding (nearly) as often as at scale 1.
void expect_same_tents(const Run& reference, const Run& run, int time_exponent,
                       const std::string& what) {
  ASSERT_TRUE(run.result.completed) << what;
  ASSERT_EQ(run.sink.tents.size(), reference.sink.tents.size()) << what;
  for (std::size_t i = 0; i < run.sink.tents.size(); ++i) {
    const TentView& a = reference.sink.tents[i];
    const TentView& b = run.sink.tents[i];
    ASSERT_EQ(b.base, a.base) << what << ", tent " << i;
    ASSERT_EQ(b.bottom, std::ldexp(a.bottom, time_exponent)) << what << ", tent " << i;
    ASSERT_EQ(b.top, std::ldexp(a.top, time_exponent)) << what << ", tent " << i;
    ASSERT_EQ(b.level, a.level) << what << ", tent " << i;
  }
  EXPECT_EQ(run.sink.simplices, reference.sink.simplices) << what;
  EXPECT_GE(decided_share(run.filter), 0.9 * decided_share(reference.filter))
      << what << ": " << run.filter.decided_by_filter << " decided ("
      << run.filter.decided_by_double_word << " by the second filter), " << run.filter.needed_exact
      << " exact (at scale 1: " << reference.filter.decided_by_filter << " ("
      << reference.filter.decided_by_double_word << "), " << reference.filter.needed_exact << ")";
}

void expect_scale_invariant(const SpaceMeshData& data, double until, const std::string& name) {
  for (Heuristic h : kHeuristics) {
    const Run reference = pitch_scaled(data, 0, 0, until, h);
    ASSERT_TRUE(reference.result.completed);
    ASSERT_GT(reference.sink.tents.size(), 10u);
    for (int k : kScales) {
      const std::string what = name + " " + heuristic_name(h) + " at 2^" + std::to_string(k);
      expect_same_tents(reference, pitch_scaled(data, k, k, until, h), k, what + " (space, time)");
      // Space alone, the slope scaled the other way: the same cones in the mesh's units.
      // The face-angle key compares angles in the (x, t) plane, which this changes.
      if (h != Heuristic::optimal_face_angle) {
        expect_same_tents(reference, pitch_scaled(data, k, 0, until, h), 0, what + " (space)");
      }
    }
  }
}

TEST(ScaleInvariance, OneDimensionSameTentsAtEveryScale) {
  expect_scale_invariant(testing::interval(30), 2.0, "interval");
}

TEST(ScaleInvariance, TwoDimensionSameTentsAtEveryScale) {
  expect_scale_invariant(testing::equilateral_patch(5, 5), 2.0, "equilateral patch");
}

TEST(ScaleInvariance, ThreeDimensionSameTentsAtEveryScale) {
  expect_scale_invariant(testing::icosahedral_star(), 2.0, "icosahedral star");
}

// Decimal scales (not powers of two) near the top and bottom of the doubles: the double
// gradients overflowed (2D above about 1e154, 3D above about 1e102) and every guess was NaN,
// so that the search probed blindly. The guesses are finite now, and the search costs about
// what it costs at scale 1.
void expect_guided_search(const SpaceMeshData& data, double scale, double until,
                          const std::string& what) {
  SpaceMeshData big = data;
  const Rational factor = to_rational(scale);
  for (Rational& x : big.coordinates) x *= factor;
  const Run reference = pitch_scaled(data, 0, 0, until, Heuristic::lowest_apex);
  Run run;
  const SpaceMesh mesh = SpaceMesh::build(big, {});
  const auto field = constant_slope_field(1.0);
  PitchOptions options;
  options.end_time = until * scale;
  filter_stats() = {};
  run.result = pitch_slab(mesh, *field, {}, 0.0, options, run.sink);
  run.filter = filter_stats();
  ASSERT_TRUE(run.result.completed) << what;
  const double per_tent =
      static_cast<double>(run.filter.decided_by_filter + run.filter.needed_exact) /
      static_cast<double>(run.result.stats.tents);
  const double per_tent_at_one =
      static_cast<double>(reference.filter.decided_by_filter + reference.filter.needed_exact) /
      static_cast<double>(reference.result.stats.tents);
  EXPECT_LE(per_tent, 2.0 * per_tent_at_one) << what;
  // A decimal scale rounds the coordinates: not quite the same geometry, not quite the same
  // tents, so only "about as often" (before, the filter decided almost nothing there).
  EXPECT_GE(decided_share(run.filter), 0.75 * decided_share(reference.filter)) << what;
}

TEST(ScaleInvariance, TriangleAt1e200AndTetrahedraAt1e110SearchWithFiniteGuesses) {
  const double h = std::sqrt(3.0) / 2;
  const SpaceMeshData triangle = support::mesh_data(2, {0, 0, 1, 0, 0.5, h}, {0, 1, 2});
  expect_guided_search(triangle, 1e200, 10.0, "triangle at 1e200");
  expect_guided_search(testing::equilateral_patch(4, 4), 1e300, 3.0, "patch at 1e300");
  expect_guided_search(testing::equilateral_patch(4, 4), 1e-300, 3.0, "patch at 1e-300");
  expect_guided_search(testing::icosahedral_star(), 1e110, 3.0, "icosahedral star at 1e110");
  expect_guided_search(testing::icosahedral_star(), 1e300, 3.0, "icosahedral star at 1e300");
  expect_guided_search(testing::icosahedral_star(), 1e-300, 3.0, "icosahedral star at 1e-300");
}

// The construction itself: finite at 1e300 and 1e-300, and scaled exactly with the input.
TEST(ApexGuess, WindowScalesExactlyAndStaysFinite) {
  // One edge of a unit equilateral triangle at times 0 and 0.25, the third vertex raised:
  // scaled gradients near 1 with the element's exponent.
  const double h = std::sqrt(3.0) / 2;
  const std::array<double, 2> a{0.25 * 1.0, 0.25 * (-1.0 / (2 * h))};
  const std::array<double, 2> b{0.0, 1.0 / h};
  const Cone cone = Cone::from_slope(1.0);
  const ApexWindow unit = guess_apex_window<2>(0.0, std::span<const double, 2>(a),
                                               std::span<const double, 2>(b), 0, cone);
  ASSERT_TRUE(std::isfinite(unit.low) && std::isfinite(unit.high));
  EXPECT_GT(unit.high, 0.25);
  EXPECT_LT(unit.low, 0.0);
  for (int k : {-1020, -1000, -500, -1, 1, 500, 997, 1000, 1020}) {
    std::array<double, 2> ak{std::ldexp(a[0], k), std::ldexp(a[1], k)};
    const ApexWindow w = guess_apex_window<2>(std::ldexp(1.5, k), std::span<const double, 2>(ak),
                                              std::span<const double, 2>(b), k, cone);
    const ApexWindow w1 = guess_apex_window<2>(1.5, std::span<const double, 2>(a),
                                               std::span<const double, 2>(b), 0, cone);
    EXPECT_EQ(w.high, std::ldexp(w1.high, k)) << k;
    EXPECT_EQ(w.low, std::ldexp(w1.low, k)) << k;
    // The slope instead of the times: the same window in the unscaled times.
    const ApexWindow ws =
        guess_apex_window<2>(1.5, std::span<const double, 2>(a), std::span<const double, 2>(b), k,
                             Cone::from_slope(std::ldexp(1.0, -k)));
    EXPECT_EQ(ws.high, w1.high) << k;
  }
  // An empty window (a cone narrower than the front): NaN, as before.
  const ApexWindow empty = guess_apex_window<2>(
      0.0, std::span<const double, 2>(a), std::span<const double, 2>(b), 0, Cone::from_slope(0.01));
  EXPECT_TRUE(std::isnan(empty.high));
}

}  // namespace
}  // namespace tents
