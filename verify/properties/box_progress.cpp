// The element-box progress rule on NON-acute meshes (issue 11; tents/pitch/progress_mode.hpp).
// The paper's rule proves progress on acute meshes only; the box rule claims it on any valid
// simplicial mesh in 1D, 2D and 3D, with an a-priori bound on the number of tents. These
// properties check that claim on the meshes that break acuteness most plainly: graded and
// shuffled intervals, jittered and graded right-triangle grids, Kuhn-cube tetrahedral
// grids, and Delaunay meshes of random points (slivers included; CGAL, when built with it).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <string>

#include "property_support.hpp"
#include "tents/support/non_acute_generators.hpp"
#include "tents/support/non_acute_meshes.hpp"

namespace tents::properties {
namespace {

// The scenario pitched with `mode` on its mesh as SpaceMesh::build accepts it without the
// acuteness requirement.
std::unique_ptr<Pitched> pitch_in_mode(const Scenario& sc, ProgressMode mode) {
  auto out = std::unique_ptr<Pitched>(
      new Pitched{SpaceMesh::build(sc.mesh.data, {false}), sc.field.make(), {}, {}});
  PitchOptions options = sc.options();
  options.mode = mode;
  out->result = pitch_slab(out->mesh, *out->field, sc.initial_times, 0.0, options, out->sink);
  return out;
}

std::string stuck_message(const Pitched& run, ProgressMode mode) {
  return std::string("mode ") + progress_mode_name(mode) + " stopped before T at " +
         describe_stuck_bases(run.result) + ":\n" + describe_stuck_details(run.result);
}

// The claims shared by both modes: the slab completes (every vertex reaches T), the output
// certifies with k <= the largest star, and it covers the domain's slab exactly once with
// the slab's exact volume.
void check_reaches_t_and_certifies(const Scenario& sc, const Pitched& run, ProgressMode mode) {
  TENTS_PROP_CHECK(sc, run.result.completed, stuck_message(run, mode));
  TENTS_PROP_CHECK(sc, run.result.stats.tents == static_cast<long>(run.sink.tents.size()),
                   "stats.tents != tents emitted");
  const verify::Certificate c = certify_pitched(run, sc, run.mesh.largest_star());
  TENTS_PROP_CHECK(sc, c.coverage_ok.value_or(false),
                   std::string(progress_mode_name(mode)) +
                       ": the output does not cover the domain's slab exactly once (--domain)");
  const Rational expected = expected_slab_volume(run.mesh, sc.initial_times, sc.end_time);
  TENTS_PROP_CHECK(sc, c.total_volume == expected,
                   "total volume " + approximate_decimal(c.total_volume) + " != slab " +
                       approximate_decimal(expected));
  TENTS_PROP_CHECK(
      sc, c.certified,
      std::string(progress_mode_name(mode)) + ": the output does not certify (k, volume, order)");
}

// Box mode, Theorem B of docs/progress-rules.md: from a flat front or one that keeps the
// invariant I (box_front), every vertex reaches T, tents <= the a-priori bound (which box mode
// must then report as SlabResult::tent_bound), and the output certifies with coverage.
void check_box(const Scenario& sc) {
  classify(sc);
  run_case(sc, [&] {
    const auto run = pitch_in_mode(sc, ProgressMode::box);
    check_reaches_t_and_certifies(sc, *run, ProgressMode::box);
    TENTS_PROP_CHECK(sc, run->result.tent_bound.has_value(), "box mode reports no tent bound");
    const double bound = *run->result.tent_bound;
    TENTS_PROP_CHECK(sc, static_cast<double>(run->result.stats.tents) <= bound,
                     std::to_string(run->result.stats.tents) + " tents > the box bound " +
                         std::to_string(bound));
    // Lemma B3: on a front that keeps I every apex is the rule's ceiling itself.
    TENTS_PROP_CHECK(sc, run->result.stats.below_rule_ceiling == 0,
                     std::to_string(run->result.stats.below_rule_ceiling) +
                         " apexes below the box rule's ceiling");
    RC_CLASSIFY(static_cast<double>(run->result.stats.tents) > 0.9 * bound, "tents > 0.9 bound");
  });
}

// Hybrid mode (boxes on the non-acute elements only, Theorem H of docs/progress-rules.md):
// reaches T and certifies with coverage; when it reports a tent bound, tents <= it.
void check_hybrid(const Scenario& sc) {
  classify(sc);
  run_case(sc, [&] {
    const auto run = pitch_in_mode(sc, ProgressMode::hybrid);
    check_reaches_t_and_certifies(sc, *run, ProgressMode::hybrid);
    if (run->result.tent_bound) {
      TENTS_PROP_CHECK(sc, static_cast<double>(run->result.stats.tents) <= *run->result.tent_bound,
                       std::to_string(run->result.stats.tents) + " tents > the hybrid bound " +
                           std::to_string(*run->result.tent_bound));
    }
    RC_CLASSIFY(run->result.tent_bound.has_value(), "bound reported");
  });
}

using support::gen::non_acute_scenario;
namespace g = support::gen;

// ---- box mode: "reaches T on any valid simplicial mesh, within the a-priori bound" ----

// 1D intervals graded or shuffled with length ratios up to 2^10 (every 1D mesh is acute, but
// the box rule's bound is checked there too).
RC_GTEST_PROP(BoxProgress, GradedIntervalsReachTWithinBound, ()) {
  check_box(*non_acute_scenario(g::graded_interval()));
}

// Right triangles (the paper's Lemma 1 degenerates: a foot weight is exactly 0), jittered.
RC_GTEST_PROP(BoxProgress, RightTriangleGridsReachTWithinBound, ()) {
  check_box(*non_acute_scenario(g::right_grid()));
}

// Graded right-triangle grids: element sizes and aspect ratios up to 2^10.
RC_GTEST_PROP(BoxProgress, GradedGridsReachTWithinBound, ()) {
  check_box(*non_acute_scenario(g::graded_grid(), 5));
}

// Delaunay triangulations of random lattice points: obtuse and thin triangles.
RC_GTEST_PROP(BoxProgress, Delaunay2dReachesTWithinBound, ()) {
  if (!support::have_delaunay()) RC_SUCCEED("built without CGAL");
  check_box(*non_acute_scenario(g::delaunay_2d()));
}

// Kuhn-cube tetrahedra (right dihedral angles), jittered.
RC_GTEST_PROP(BoxProgress, KuhnGridsReachTWithinBound, ()) {
  check_box(*non_acute_scenario(g::kuhn_grid()));
}

// Graded Kuhn grids: ratios up to 2^10 per axis.
RC_GTEST_PROP(BoxProgress, GradedKuhnGridsReachTWithinBound, ()) {
  check_box(*non_acute_scenario(g::graded_kuhn(), 5));
}

// Delaunay tetrahedralizations of random lattice points: slivers.
RC_GTEST_PROP(BoxProgress, Delaunay3dReachesTWithinBound, ()) {
  if (!support::have_delaunay()) RC_SUCCEED("built without CGAL");
  check_box(*non_acute_scenario(g::delaunay_3d()));
}

// ---- hybrid mode: "boxes on the non-acute elements are enough to reach T" ----

RC_GTEST_PROP(HybridProgress, RightTriangleGridsReachT, ()) {
  check_hybrid(*non_acute_scenario(g::right_grid()));
}

RC_GTEST_PROP(HybridProgress, GradedGridsReachT, ()) {
  check_hybrid(*non_acute_scenario(g::graded_grid(), 5));
}

RC_GTEST_PROP(HybridProgress, Delaunay2dReachesT, ()) {
  if (!support::have_delaunay()) RC_SUCCEED("built without CGAL");
  check_hybrid(*non_acute_scenario(g::delaunay_2d()));
}

RC_GTEST_PROP(HybridProgress, KuhnGridsReachT, ()) {
  check_hybrid(*non_acute_scenario(g::kuhn_grid()));
}

RC_GTEST_PROP(HybridProgress, GradedKuhnGridsReachT, ()) {
  check_hybrid(*non_acute_scenario(g::graded_kuhn(), 5));
}

RC_GTEST_PROP(HybridProgress, Delaunay3dReachesT, ()) {
  if (!support::have_delaunay()) RC_SUCCEED("built without CGAL");
  check_hybrid(*non_acute_scenario(g::delaunay_3d()));
}

// ---- the generators themselves ----

// Every family gives a valid, positively oriented mesh that SpaceMesh::build accepts without
// the acuteness requirement (the builders check it too; this states it as a property), and
// the grids and Delaunay meshes are in fact non-acute whenever they are not jittered.
RC_GTEST_PROP(NonAcuteMeshes, EveryFamilyIsAValidMesh, ()) {
  std::vector<rc::Gen<support::MeshCase>> families = {
      g::graded_interval(), g::right_grid(), g::graded_grid(), g::kuhn_grid(), g::graded_kuhn()};
  if (support::have_delaunay()) {
    families.push_back(g::delaunay_2d());
    families.push_back(g::delaunay_3d());
  }
  // Full size: inRange scales with RapidCheck's size, which would favour the first families.
  const std::size_t which =
      *rc::gen::resize(rc::kNominalSize, rc::gen::inRange<std::size_t>(0, families.size()));
  const support::MeshCase m = *families[which];
  RC_TAG(m.family.substr(0, m.family.find(' ', 3)));
  RC_ASSERT(support::is_valid_mesh(m.data));
  RC_ASSERT(support::positively_oriented(m.data));
  if (m.dimension >= 2 && !m.jittered) RC_ASSERT(!support::is_acute_mesh(m.data));
}

// ---- why box mode exists ----

// Two unit squares side by side, each cut by the same diagonal into two right triangles,
// cone slope 1, flat front at 0, T = 2, the lowest-node heuristic. The paper's rule (the
// largest causal apex, nothing more) stalls with the two middle vertices at t = 1, the
// legal bases left, and no causal apex above either (Lemma 1's progress needs acute
// elements: here the foot of an altitude falls on a vertex). The box rule reaches T on the same
// input and certifies with coverage, within its bound.
TEST(BoxProgressRegression, PaperStallsOnRightTriangleGridWhereBoxCompletes) {
  Scenario sc;
  sc.mesh = support::right_grid_case(2, 1, support::Diagonals::parallel, 0, 0, 0);
  sc.field.kind = support::FieldKind::slope;
  sc.field.parameters = {1.0};
  sc.end_time = 2.0;
  sc.heuristic = Heuristic::lowest_node;
  ASSERT_FALSE(support::is_acute_mesh(sc.mesh.data));

  const auto paper = pitch_in_mode(sc, ProgressMode::paper);
  EXPECT_FALSE(paper->result.completed);
  ASSERT_FALSE(paper->result.stuck_details.empty());
  EXPECT_EQ(paper->result.stuck_base_count, 2);
  for (const SlabResult::StuckBase& stuck : paper->result.stuck_details) {
    EXPECT_LT(stuck.time, sc.end_time);
    EXPECT_EQ(stuck.rule_allows, sc.end_time);      // the paper's rule sets no ceiling
    EXPECT_EQ(stuck.causality_allows, stuck.time);  // no causal apex above the base
  }

  const auto box = pitch_in_mode(sc, ProgressMode::box);
  ASSERT_TRUE(box->result.completed) << describe_stuck_details(box->result);
  ASSERT_TRUE(box->result.tent_bound.has_value());
  EXPECT_LE(static_cast<double>(box->result.stats.tents), *box->result.tent_bound);
  const verify::Certificate c = certify_pitched(*box, sc, box->mesh.largest_star());
  EXPECT_TRUE(c.coverage_ok.value_or(false));
  EXPECT_TRUE(c.certified);
}

}  // namespace
}  // namespace tents::properties
