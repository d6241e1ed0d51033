// Lemma 3 (k-satisfaction) of Üngör & Sheffer: a tent at p has exactly |N(p)| simplices
// (|N(p)| - 1 on the boundary, in 2D), so the mesh k-satisfies the cone constraint with k the
// largest vertex star; checked on the kernel's output and, independently, by the certifier.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <map>

#include "property_support.hpp"
#include "tents/support/acute_meshes.hpp"

namespace tents::properties {
namespace {

// Each tent has exactly one simplex per element of the base's star (and its elements are
// that star); in 2D the star has deg(p) elements inside and deg(p) - 1 on the boundary, in
// 1D deg(p); the kernel's k is the largest tent and at most the largest star.
RC_GTEST_PROP(Lemma3_KBound, TentSizeEqualsStar, ()) {
  const Scenario sc = *support::gen::scenario();
  classify(sc);
  run_case(sc, [&] {
    const auto run = pitch_scenario(sc);
    const SpaceMesh& mesh = run->mesh;
    const CollectingSink& sink = run->sink;
    int largest = 0;
    for (std::size_t i = 0; i < sink.tents.size(); ++i) {
      const int p = sink.tents[i].base;
      const auto star = mesh.star(p);
      TENTS_PROP_CHECK(sc, sink.tent_size[i] == static_cast<int>(star.size()),
                       "tent " + std::to_string(i) + " has " + std::to_string(sink.tent_size[i]) +
                           " simplices, the star of its base " + std::to_string(star.size()));
      std::vector<int> a(star.begin(), star.end()), b = sink.tent_elements[i];
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      TENTS_PROP_CHECK(sc, a == b, "tent " + std::to_string(i) + "'s elements are not the star");
      largest = std::max(largest, sink.tent_size[i]);
    }
    for (int p = 0; p < mesh.vertex_count() && mesh.dimension() <= 2; ++p) {
      if (!mesh.active(p)) continue;
      const int degree = static_cast<int>(mesh.neighbours(p).size());
      const int expected = mesh.dimension() == 2 && mesh.on_boundary(p) ? degree - 1 : degree;
      TENTS_PROP_CHECK(sc, static_cast<int>(mesh.star(p).size()) == expected,
                       "vertex " + std::to_string(p) + ": |star| != |N(p)| (- 1 on the boundary)");
    }
    TENTS_PROP_CHECK(sc, run->result.stats.largest_group == largest,
                     "the kernel's k is not its largest tent");
    TENTS_PROP_CHECK(sc, largest <= mesh.largest_star(), "a tent is larger than the largest star");
  });
}

// The certifier, which knows nothing of tents, recovers them: its groups (simplices joined
// across non-causal faces) are exactly the kernel's tents, so k = the largest star (every
// vertex gets a tent since T is above the whole initial front) and the mesh certifies with
// --k = largest star.
RC_GTEST_PROP(Lemma3_KBound, CertifierGroupsAreTheTents, ()) {
  const Scenario sc = *support::gen::scenario();
  classify(sc);
  run_case(sc, [&] {
    const auto run = pitch_scenario(sc);
    const CollectingSink& sink = run->sink;
    if (!sc.field.time_dependent() && !sc.field.anisotropic()) {
      TENTS_PROP_CHECK(sc, run->result.completed, "the front got stuck before T");
    }
    const long k = run->mesh.largest_star();
    const verify::Certificate c = certify_pitched(*run, sc, k);
    TENTS_PROP_CHECK(sc, c.certified,
                     "the kernel's output does not certify with --k " + std::to_string(k));
    TENTS_PROP_CHECK(
        sc, c.groups == static_cast<long>(sink.tents.size()),
        "groups " + std::to_string(c.groups) + " != tents " + std::to_string(sink.tents.size()));
    std::map<long, long> tent_of_group, group_of_tent;
    for (std::size_t s = 0; s < sink.simplices.size(); ++s) {
      const long g = c.group_of[s], t = sink.simplex_tent[s];
      TENTS_PROP_CHECK(sc, tent_of_group.emplace(g, t).first->second == t,
                       "a certifier group spans two tents");
      TENTS_PROP_CHECK(sc, group_of_tent.emplace(t, g).first->second == g,
                       "a tent is split over two certifier groups");
    }
    if (run->result.completed) {
      TENTS_PROP_CHECK(
          sc, c.k == k,
          "certifier k " + std::to_string(c.k) + " != largest star " + std::to_string(k));
    }
  });
}

// Lemma 3 with k = the highest node degree is false in 3D (proofs/Lemma3_KSatisfaction.v:
// degree_k_fails, icosa_k): the centre of the icosahedral star has degree 12, the highest,
// but its tent has 20 tetrahedra, which the certifier must keep in one group (they are
// joined across vertical faces), so k = 20 = the largest star.
TEST(Lemma3_Regression, IcosahedralStarTentExceedsHighestDegree) {
  const SpaceMesh mesh = SpaceMesh::build(support::icosahedral_star(), {true});  // acute
  int highest_degree = 0, centre = -1;
  for (int p = 0; p < mesh.vertex_count(); ++p) {
    const int degree = static_cast<int>(mesh.neighbours(p).size());
    if (degree > highest_degree) highest_degree = degree, centre = p;
  }
  ASSERT_EQ(highest_degree, 12);
  EXPECT_EQ(mesh.star(centre).size(), 20u);
  EXPECT_EQ(mesh.largest_star(), 20);

  const auto field = constant_slope_field(1.0);
  CollectingSink sink;
  PitchOptions options;
  options.end_time = 0.25;
  const SlabResult result = pitch_slab(mesh, *field, {}, 0.0, options, sink);
  ASSERT_TRUE(result.completed);
  int centre_tents = 0;
  for (std::size_t i = 0; i < sink.tents.size(); ++i) {
    if (sink.tents[i].base != centre) continue;
    ++centre_tents;
    EXPECT_EQ(sink.tent_size[i], 20);
  }
  EXPECT_GE(centre_tents, 1);
  const verify::Certificate c = certify_sink(sink);
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.k, 20);
  EXPECT_GT(c.k, highest_degree);  // no grouping with k = the highest degree
  EXPECT_FALSE(certify_sink(sink, 12).certified);
}

}  // namespace
}  // namespace tents::properties
