// The plain-double reference pitcher of `tents bench pitch` (issue 14): it must pitch what
// the exact kernel pitches, or the benchmark's ratio compares different work.

#include "tents/pitch/double_reference_pitcher.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "tents/field/cone_field.hpp"
#include "tents/number/sign.hpp"
#include "tents/pitch/double_decision_pitcher.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "tents/support/acute_meshes.hpp"

namespace tents {
namespace {

struct NullSink final : TentSink {
  long vertices = 0;
  long add_vertex(std::span<const double>, double, const Cone&) override { return vertices++; }
  void add_tent(const TentView&) override {}
};

// Three points 1 apart, speed 2 and slope 1 (|grad t| <= 1/2), T = 1, by hand, lowest
// (then smallest index) first: 0 -> 1/2; 1 -> 1/2 (vertex 2 still at 0); 2 -> 1 (vertex 1 at
// 1/2); 0 -> 1; 1 -> 1 (capped). Five tents, apexes summing to 4. A bound read as the slope
// alone (1) would give three tents.
TEST(DoubleReferencePitcher, OneDimensionByHand) {
  const SpaceMesh mesh = SpaceMesh::build(support::interval(2, 2.0), {});
  Cone cone;
  cone.speed = 2.0;
  cone.slope = 1.0;
  const std::vector<Cone> cones(3, cone);
  const DoubleReferenceResult r = pitch_double_reference(mesh, {}, 0.0, 1.0, cones);
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.tents, 5);
  EXPECT_EQ(r.simplices, 7);  // stars of 1, 2, 1, 1 and 2 elements
  EXPECT_DOUBLE_EQ(r.apex_sum, 4.0);
}

// On the equilateral lattice both pitchers take the lowest vertex first with causality as
// the only rule: their tent counts agree to a few percent (ties between equal times are
// broken differently, and the reference's apexes are not confirmed).
TEST(DoubleReferencePitcher, PitchesAsManyTentsAsTheKernel) {
  const SpaceMesh mesh = SpaceMesh::build(support::equilateral_patch(16, 16, 0.25), {});
  const auto field = constant_slope_field(1.0);
  PitchOptions options;
  options.end_time = 2.0;
  options.heuristic = Heuristic::lowest_node;
  NullSink sink;
  const SlabResult exact = pitch_slab(mesh, *field, {}, 0.0, options, sink);
  ASSERT_TRUE(exact.completed);
  const std::vector<Cone> cones(mesh.vertex_count(), Cone::from_slope(1.0));
  const DoubleReferenceResult plain = pitch_double_reference(mesh, {}, 0.0, 2.0, cones);
  ASSERT_TRUE(plain.completed);
  EXPECT_GT(plain.tents, mesh.vertex_count());
  EXPECT_NEAR(static_cast<double>(plain.tents), static_cast<double>(exact.stats.tents),
              0.05 * static_cast<double>(exact.stats.tents));
}

// The kernel's Pitcher with double decisions (the bench's double_seconds) pitches the same
// slab as the exact one, give or take the tents that rounding moves by an ulp, and reaches
// T.
TEST(DoubleDecisionPitcher, PitchesTheSlabLikeTheExactPitcher) {
  const SpaceMesh mesh = SpaceMesh::build(support::equilateral_patch(16, 16, 0.25), {});
  const std::vector<double> times(mesh.vertex_count(), 0.0);
  const std::vector<Cone> cones(mesh.vertex_count(), Cone::from_slope(1.0));
  PitchOptions options;
  options.end_time = 2.0;
  options.heuristic = Heuristic::lowest_node;
  long tents[2] = {0, 0};
  for (int plain = 0; plain < 2; ++plain) {
    NullSink sink;
    const auto pitcher = plain ? make_double_decision_pitcher(mesh, times, cones, options, sink)
                               : make_pitcher(mesh, times, cones, options, sink);
    filter_stats() = {};
    while (auto tent = pitcher->propose()) pitcher->commit(*tent, cones[tent->base]);
    EXPECT_TRUE(pitcher->finished());
    tents[plain] = pitcher->stats().tents;
    // Double decisions never reach the filter's counters.
    if (plain) {
      EXPECT_EQ(filter_stats().decided_by_filter + filter_stats().needed_exact, 0u);
    }
  }
  EXPECT_GT(tents[0], mesh.vertex_count());
  EXPECT_NEAR(static_cast<double>(tents[1]), static_cast<double>(tents[0]),
              0.02 * static_cast<double>(tents[0]));
}

TEST(DoubleReferencePitcher, RejectsAnisotropicCones) {
  const SpaceMesh mesh = SpaceMesh::build(support::interval(2), {});
  std::vector<Cone> cones(3);
  cones[1].isotropic = false;
  EXPECT_THROW(pitch_double_reference(mesh, {}, 0.0, 1.0, cones), std::invalid_argument);
  EXPECT_THROW(pitch_double_reference(mesh, {}, 0.0, 1.0, std::vector<Cone>(2)),
               std::invalid_argument);
}

}  // namespace
}  // namespace tents
