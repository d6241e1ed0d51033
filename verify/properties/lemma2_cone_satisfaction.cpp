// Lemma 2 (alpha() satisfaction) of Üngör & Sheffer.
//
// The paper: if alpha() is Lipschitz and Delta < 1/c (c the Lipschitz constant of tan alpha),
// the faces of a tent whose apex is built from the cones on e only satisfy the cone
// constraint everywhere, including at the apex p'. That is false (proofs/
// Lemma2_ConeSatisfaction.v, paper_lemma2_false): the cone at p' can be stricter than the
// cones on e. The kernel implements the corrected form (adjust() lowers the apex for the
// cone at p'), and that is what EveryFaceCausalAtEveryVertex checks; the paper's statement is
// tested by a search that must find a counterexample, and the known one is kept as a
// deterministic regression.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <iostream>

#include "property_support.hpp"
#include "tents/support/acute_meshes.hpp"

namespace tents::properties {
namespace {

// Corrected Lemma 2: every top and bottom face of every tent (every face that does not
// contain a pole, i.e. whose space projection is not degenerate) is causal at the cones of
// ALL its vertices, the apex's own cone included, decided exactly; and the cone the kernel
// stored at each apex is the field's value there (so the check uses the right cones).
RC_GTEST_PROP(Lemma2_ConeSatisfaction, EveryFaceCausalAtEveryVertex, ()) {
  support::gen::ScenarioFilter filter;
  filter.random_split = true;
  const Scenario sc = *support::gen::scenario(filter);
  classify(sc);
  run_case(sc, [&] {
    const auto run = pitch_scenario(sc);
    const CollectingSink& sink = run->sink;
    for (const TentView& t : sink.tents) {
      const Cone expected = run->field->at(t.base, run->mesh.point(t.base), t.top);
      const Cone& stored = sink.cones[t.top_vertex];
      TENTS_PROP_CHECK(sc,
                       stored.slope == expected.slope && stored.speed == expected.speed &&
                           stored.isotropic == expected.isotropic &&
                           stored.metric == expected.metric,
                       "the apex of tent " + std::to_string(t.id) + " carries the wrong cone");
    }
    long faces = 0;
    for (const FaceUse& use : faces_of(sink)) {
      if (sink.vertical(use.face)) continue;
      ++faces;
      const long s = use.simplices.front();
      TENTS_PROP_CHECK(sc, sink.causal(use.face),
                       "a face of simplex " + std::to_string(s) + " (tent " +
                           std::to_string(sink.simplex_tent[s]) + ") is not causal");
    }
    RC_CLASSIFY(run->result.stats.adjustments > 0, "apex adjusted");
    RC_CLASSIFY(faces == 0, "no faces");
  });
}

// The paper's Lemma 2 as stated, as a property: for Lipschitz, time-independent fields
// with Delta * c < 1, the apex built from e's cones only (Pitcher::propose) is causal at the
// cone of the field at the apex. Returns normally when it holds for the whole slab.
void paper_lemma2_holds() {
  support::gen::ScenarioFilter filter;
  filter.dimensions = 3;  // 1D and 2D, where the paper proves it
  filter.field.time_dependent = false;
  filter.field.anisotropic = false;
  filter.field.steep = false;
  const Scenario sc = *support::gen::scenario(filter);
  const SpaceMesh mesh = SpaceMesh::build(sc.mesh.data, {true});
  RC_PRE(sc.field.lipschitz * mesh.largest_edge() < 1.0);  // the paper's precondition
  const auto field = sc.field.make();
  std::vector<double> times =
      sc.flat() ? std::vector<double>(mesh.vertex_count(), 0.0) : sc.initial_times;
  std::vector<Cone> cones;
  for (int v = 0; v < mesh.vertex_count(); ++v)
    cones.push_back(field->at(v, mesh.point(v), times[v]));
  CollectingSink sink;
  auto pitcher = make_pitcher(mesh, times, cones, sc.options(), sink);
  while (auto tent = pitcher->propose()) {
    const int p = tent->base;
    Cone apex_cone = field->at(p, mesh.point(p), tent->apex);
    if (!pitcher->satisfies(*tent, apex_cone)) {
      support::save_counterexample(
          "Lemma2_ConeSatisfaction.PaperStatementCounterexample", sc,
          "the paper's Lemma 2 fails at the apex of vertex " + std::to_string(p));
      RC_FAIL("apex of the tent at vertex " + std::to_string(p) +
              " (t = " + std::to_string(tent->apex) +
              ") violates the cone at the apex: " + support::describe(sc));
    }
    pitcher->commit(*tent, apex_cone);
  }
}

// The literal Lemma 2 is false: a deterministic RapidCheck search (fixed seed) over the
// paper's own hypotheses must find a counterexample. The shrunk case is printed and written
// to the counterexample directory (expected output, not a failure).
TEST(Lemma2_ConeSatisfaction, PaperStatementCounterexample) {
  rc::detail::TestParams params;
  params.seed = 20020101;
  params.maxSuccess = 2000;
  params.maxSize = 100;
  rc::detail::TestMetadata metadata;
  metadata.id = "Lemma2_ConeSatisfaction/PaperStatementCounterexample";
  metadata.description = "the paper's Lemma 2";
  const rc::detail::TestResult result =
      rc::detail::checkTestable(&paper_lemma2_holds, metadata, params);
  ASSERT_TRUE(result.is<rc::detail::FailureResult>())
      << "no counterexample to the paper's Lemma 2 found within 2000 cases";
  const auto& failure = result.get<rc::detail::FailureResult>();
  std::cout << "counterexample to the paper's Lemma 2 after " << failure.numSuccess
            << " passing cases: " << failure.description << "\n";
}

// A pitch loop that records the first proposal whose faces violate the cone at the apex.
struct Violation {
  int base = -1;
  double apex = 0.0;
};
std::optional<Violation> first_apex_violation(const SpaceMeshData& data, const ConeField& field,
                                              const std::vector<double>& initial, double end) {
  const SpaceMesh mesh = SpaceMesh::build(data, {true});
  std::vector<double> times =
      initial.empty() ? std::vector<double>(mesh.vertex_count(), 0.0) : initial;
  std::vector<Cone> cones;
  for (int v = 0; v < mesh.vertex_count(); ++v)
    cones.push_back(field.at(v, mesh.point(v), times[v]));
  CollectingSink sink;
  PitchOptions options;
  options.end_time = end;
  auto pitcher = make_pitcher(mesh, times, cones, options, sink);
  std::optional<Violation> found;
  while (auto tent = pitcher->propose()) {
    const Cone apex_cone = field.at(tent->base, mesh.point(tent->base), tent->apex);
    if (!pitcher->satisfies(*tent, apex_cone)) {
      if (!found) found = Violation{tent->base, tent->apex};
      EXPECT_TRUE(pitcher->adjust(*tent, apex_cone));
    }
    pitcher->commit(*tent, apex_cone);
  }
  EXPECT_TRUE(pitcher->finished());
  return found;
}

// The ramp s(x) = 1 + x/100 on the segment [0, 1]: s = 1 at vertex 0, 1.01 at vertex 1;
// Delta = 1, c = 1/100, so Delta * c = 1/100 < 1. Vertex 1's tent (apex 1, from vertex 0's
// cone) comes first; then vertex 0's apex built from vertex 1's cone is 1 + 1.01 (to the
// last bit), and the face from (1, 1) to it has slope 1.01 > s(0) = 1, the cone at the apex.
TEST(Lemma2_Regression, RampOneDimensionApexConeViolated) {
  const auto field = named_field("ramp:1,0.01");
  const auto found =
      first_apex_violation(support::mesh_data(1, {0.0, 1.0}, {0, 1}), *field, {}, 4.0);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->base, 0);
  EXPECT_GT(found->apex - 1.0, 1.0);  // slope (apex - 1) / 1 > 1 = s at the apex
}

// The counterexample of the Coq proof (paper_lemma2_false): vertices -1, 0, 1 with slopes
// 1.01, 1, 1.01 (Lipschitz 1/100, Delta = 1). The boundary vertices start higher (t = 1/2, a
// causal front) so that vertex 0 is the only legal base: its apex from the neighbours'
// cones is 1/2 + 1.01 and both new faces have slope 1.01 > 1 = s(p'); the adjusted apex is
// exactly 3/2 (faces on the cone at p').
TEST(Lemma2_Regression, CoqCounterexampleInteriorBase) {
  const SpaceMeshData data = support::mesh_data(1, {-1.0, 0.0, 1.0}, {0, 1, 1, 2});
  const SpaceMesh mesh = SpaceMesh::build(data, {true});
  const auto field = per_vertex_slope_field({1.01, 1.0, 1.01});
  const std::vector<double> times = {0.5, 0.0, 0.5};
  std::vector<Cone> cones;
  for (int v = 0; v < 3; ++v) cones.push_back(field->at(v, mesh.point(v), times[v]));
  CollectingSink sink;
  PitchOptions options;
  options.end_time = 4.0;
  auto pitcher = make_pitcher(mesh, times, cones, options, sink);
  auto tent = pitcher->propose();
  ASSERT_TRUE(tent.has_value());
  EXPECT_EQ(tent->base, 1);
  EXPECT_GT(tent->apex, 1.5);
  EXPECT_NEAR(tent->apex, 1.51, 1e-12);
  const Cone at_apex = field->at(1, mesh.point(1), tent->apex);
  EXPECT_FALSE(pitcher->satisfies(*tent, at_apex));  // the paper's Lemma 2 fails here
  ASSERT_TRUE(pitcher->adjust(*tent, at_apex));
  EXPECT_EQ(tent->apex, 1.5);
  EXPECT_TRUE(pitcher->satisfies(*tent, at_apex));
}

}  // namespace
}  // namespace tents::properties
