// Lemma 1 (validity) of Üngör & Sheffer: every element of the space-time mesh has positive
// volume, and every tent rises by at least a fixed epsilon (so the algorithm fills the slab).
//
// The height bound checked. Let K = (e, p) be an element of the base's star, F the foot of p
// on the hyperplane of e with barycentric weights a_i on e (all > 0: K is acute), w the
// height of p over e, delta the smallest element height of the mesh, s any cone slope used
// for the face (e, p'). With the front causal on K (|grad phi_e| = G <= s) and a legal base
// (every t_i >= tau(p)), the per-facet apex T_e = phi_e(F) + w sqrt(s^2 - G^2) satisfies
//     T_e - tau(p) >= G d_F + w sqrt(s^2 - G^2) >= min(d_F, w) s >= min(a_i) delta s,
// where d_F = dist(F, boundary of e) = min_i a_i h_i(e) >= min(a_i) delta (a height of the
// facet e is at least a height of K). For n = 1, 2 this is proved in
// proofs/Lemma1_Validity.v (apex_height_min_weight); the n = 3 step is the same argument.
// So, with s_min the smallest vertex slope, every tent has height
//     h(p) >= min(min(a_i) * delta * s_min, T - tau(p)),
// which is STRONGER than the paper's min(a_i) * delta * sin(alpha_0) (sin < tan): both are
// checked. It needs the cone at the apex to be one the front face (e, p) already satisfies:
// true for time-independent isotropic fields (the apex cone is p's own cone), so the bound
// is checked for those only; positivity is checked for every field. Rounding: the bound is
// computed in doubles and the apex is the largest double below the exact bound's time, so
// the check allows a relative 1e-9 and two ulps of the apex.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "property_support.hpp"
#include "tents/support/acute_meshes.hpp"

namespace tents::properties {
namespace {

bool height_bound_applies(const support::FieldCase& field) {
  return !field.time_dependent() && !field.anisotropic();
}

RC_GTEST_PROP(Lemma1_Validity, PositiveVolumeAndHeightBound, ()) {
  const Scenario sc = *support::gen::scenario();
  classify(sc);
  run_case(sc, [&] {
    const auto run = pitch_scenario(sc);
    const CollectingSink& sink = run->sink;
    if (height_bound_applies(sc.field)) {
      TENTS_PROP_CHECK(sc, run->result.completed, "the front got stuck before T");
    }
    RC_CLASSIFY(!run->result.completed, "stuck (anisotropic or time-dependent cone)");
    for (std::size_t s = 0; s < sink.simplices.size(); ++s) {
      TENTS_PROP_CHECK(sc, sink.orientation(s) == 1,
                       "simplex " + std::to_string(s) + " is not positively oriented");
    }
    const verify::Certificate c = certify_pitched(*run, sc);
    TENTS_PROP_CHECK(sc, c.zero_volume == 0, "the certifier finds a zero-volume simplex");
    TENTS_PROP_CHECK(sc, sink.simplices.empty() || c.smallest_volume > 0,
                     "smallest volume not positive");

    if (!height_bound_applies(sc.field)) return;
    const double s_min = support::smallest_vertex_slope(run->mesh, *run->field, sc.initial_times);
    const double bound = lemma1_height_bound(run->mesh, s_min);
    const double paper_bound =
        smallest_foot_weight(run->mesh) * run->mesh.smallest_height() * std::sin(std::atan(s_min));
    TENTS_PROP_CHECK(sc, bound > 0.0, "the height bound is not positive (mesh not acute?)");
    for (const TentView& t : sink.tents) {
      const double height = t.top - t.bottom;
      const double slack = 2.0 * (std::nextafter(t.top, HUGE_VAL) - t.top);
      const double expected = std::min(bound, sc.end_time - t.bottom) * (1.0 - 1e-9) - slack;
      const double expected_paper =
          std::min(paper_bound, sc.end_time - t.bottom) * (1.0 - 1e-9) - slack;
      TENTS_PROP_CHECK(sc, height >= expected,
                       "tent " + std::to_string(t.id) + " at vertex " + std::to_string(t.base) +
                           " rises " + std::to_string(height) +
                           " < min(a) delta s_min = " + std::to_string(bound));
      TENTS_PROP_CHECK(sc, height >= expected_paper,
                       "tent " + std::to_string(t.id) + " violates the paper's literal bound");
    }
    RC_CLASSIFY(run->result.stats.capped > 0, "capped at T");
  });
}

// Found by Definition5_Apex / Lemma1_Validity (shrunk by hand to one triangle): Lemma 1
// does not hold for orientation-dependent cones (the paper's alpha(x, theta)). On the
// equilateral triangle, with the constant anisotropic cone "aniso:1,0.25,0" (slope 1 along x,
// 1/4 across), the kernel's third tent rises by about 4e-17 and then the front stalls: the
// lowest vertex is a legal base but no apex even one double above it is causal. The reason:
// for an ellipse of admissible gradients, the set of gradients g = grad phi_e + lambda n
// (n the normal of e towards p) is an interval of lambda that need not contain a positive
// lambda when the front face is already on the cone; with a disc it always does (the
// foot of p inside e). The kernel behaves correctly (it reports the stall, every tent it
// made is valid); a kernel that must terminate with anisotropic cones needs a progress
// constraint (Erickson et al. 2005, design/tent-pitching.md) that keeps front faces strictly
// inside the cone.
TEST(Lemma1_Regression, AnisotropicConeStallsAcuteTriangle) {
  const SpaceMeshData data =
      support::mesh_data(2, {0.0, 0.0, 1.0, 0.0, 0.5, std::sqrt(3.0) / 2.0}, {0, 1, 2});
  const SpaceMesh mesh = SpaceMesh::build(data, {true});  // acute (exactly)
  const auto field = named_field("aniso:1,0.25,0");
  CollectingSink sink;
  PitchOptions options;
  options.end_time = 4.0;
  const SlabResult result = pitch_slab(mesh, *field, {}, 0.0, options, sink);
  EXPECT_FALSE(result.completed);
  ASSERT_GE(result.stuck_vertex, 0);
  EXPECT_EQ(result.stats.tents, 3);
  EXPECT_LT(result.stats.min_height, 1e-15);  // the epsilon of Lemma 1 is gone

  // The final front, from the sink: the last vertex above each space vertex.
  std::vector<long> top = {0, 1, 2};
  for (const TentView& t : sink.tents) top[t.base] = t.top_vertex;
  std::vector<double> times;
  std::vector<Cone> cones;
  for (long v : top) {
    times.push_back(sink.vertices[v][2]);
    cones.push_back(sink.cones[v]);
  }
  // The stall is genuine: every legal base below T has no causal apex one double up (the
  // causal apex times of a base form an interval starting at its time, so none above).
  int legal = 0;
  for (int p = 0; p < 3; ++p) {
    bool is_legal = times[p] < options.end_time;
    for (int q : mesh.neighbours(p)) is_legal = is_legal && times[q] >= times[p];
    if (!is_legal) continue;
    ++legal;
    EXPECT_FALSE(
        tent_faces_causal(mesh, times, cones, p, std::nextafter(times[p], HUGE_VAL), nullptr))
        << "vertex " << p << " could rise";
  }
  EXPECT_GE(legal, 1);  // the lowest vertex is legal (Definition 6) but cannot rise
  // What was built is a valid, causal partial mesh.
  const verify::Certificate c = certify_sink(sink);
  EXPECT_EQ(c.zero_volume, 0);
  EXPECT_TRUE(c.acyclic);
  EXPECT_EQ(c.groups, 3);
}

}  // namespace
}  // namespace tents::properties
