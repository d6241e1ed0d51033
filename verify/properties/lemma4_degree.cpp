// Lemma 4 (k in 1D and 2D) of Üngör & Sheffer: in 1D k = 2 (k = 1 after the Section 5
// split), in 2D the average vertex degree is at most 6 (Euler's formula).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "property_support.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents::properties {
namespace {

// 2D: with V vertices, E edges, F triangles, b boundary edges and h holes, exactly (as
// integers): sum of degrees = 2E (handshake), 3F = 2E - b (every edge in two triangles but the
// boundary ones), V - E + F = 1 - h (Euler for a disc with h holes), hence 2E <= 6V - 12 and
// the average degree 2E / V < 6. k = the largest star is at most the largest degree.
RC_GTEST_PROP(Lemma4_Degree, AverageDegreeAtMostSix, ()) {
  const support::MeshCase m = *support::gen::mesh_2d();
  Scenario sc;  // for the counterexample files only
  sc.mesh = m;
  RC_CLASSIFY(m.holes > 0, "holes");
  RC_CLASSIFY(m.graded, "graded");
  RC_TAG(m.family);
  run_case(sc, [&] {
    const SpaceMesh mesh = SpaceMesh::build(m.data, {true});
    long vertices = 0, degree_sum = 0, max_degree = 0;
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      if (!mesh.active(v)) continue;
      ++vertices;
      const long degree = static_cast<long>(mesh.neighbours(v).size());
      degree_sum += degree;
      max_degree = std::max(max_degree, degree);
    }
    std::set<std::pair<int, int>> edges;
    std::map<std::pair<int, int>, int> uses;
    for (int s = 0; s < mesh.simplex_count(); ++s) {
      const auto t = mesh.simplex(s);
      for (int i = 0; i < 3; ++i) {
        const auto e = std::minmax(t[i], t[(i + 1) % 3]);
        edges.insert(e);
        ++uses[e];
      }
    }
    const long e = static_cast<long>(edges.size()), f = mesh.simplex_count();
    long boundary = 0;
    for (const auto& [edge, count] : uses) boundary += count == 1 ? 1 : 0;
    TENTS_PROP_CHECK(sc, degree_sum == 2 * e, "handshake: sum of degrees != 2E");
    TENTS_PROP_CHECK(sc, 3 * f == 2 * e - boundary, "3F != 2E - b");
    TENTS_PROP_CHECK(sc, vertices - e + f == 1 - m.holes,
                     "Euler: V - E + F = " + std::to_string(vertices - e + f) + ", holes " +
                         std::to_string(m.holes));
    TENTS_PROP_CHECK(sc, 2 * e <= 6 * vertices - 12, "2E > 6V - 12");
    TENTS_PROP_CHECK(sc, degree_sum <= 6 * vertices, "average degree above 6");
    TENTS_PROP_CHECK(sc, mesh.largest_star() <= max_degree, "largest star above largest degree");
  });
}

// 1D without the split: every interior tent has 2 triangles joined by the vertical pole,
// every boundary tent 1; the certifier's k is exactly 2 (1 for a single segment) and every
// output certifies with --k 2.
RC_GTEST_PROP(Lemma4_Degree, OneDimensionKIsTwo, ()) {
  support::gen::ScenarioFilter filter;
  filter.dimensions = 1;
  const Scenario sc = *support::gen::scenario(filter);
  classify(sc);
  run_case(sc, [&] {
    const auto run = pitch_scenario(sc);
    const long expected = run->mesh.simplex_count() >= 2 ? 2 : 1;
    const verify::Certificate c = certify_pitched(*run, sc, 2);
    TENTS_PROP_CHECK(sc, c.certified, "1D output does not certify with --k 2");
    if (run->result.completed) {
      TENTS_PROP_CHECK(sc, c.k == expected, "certifier k = " + std::to_string(c.k));
      TENTS_PROP_CHECK(sc, run->result.stats.largest_group == expected, "kernel k differs");
    }
  });
}

// 1D with PitchOptions::split_1d. What holds exactly: the kernel replaces the pole of an
// interior tent (q1, p, q2) by the diagonal q1 q2 if and only if that gives two triangles of
// opposite orientation (p strictly below the chord q1 q2, the apex strictly above) and the
// chord is causal at q1's and q2's cones; a split tent's two triangles are separate certifier
// groups (k = 1 for them), an unsplit one stays a group of 2. So the certified k is 1 exactly
// when every interior tent could be split. On a flat front a base level with both neighbours
// lies ON the chord, so such a tent is not split and k = 2 there: k = 1 is not a theorem.
RC_GTEST_PROP(Lemma4_Degree, OneDimensionSplitGivesKOne, ()) {
  support::gen::ScenarioFilter filter;
  filter.dimensions = 1;
  Scenario sc = *support::gen::scenario(filter);
  sc.split_1d = true;
  classify(sc);
  run_case(sc, [&] {
    const auto run = pitch_scenario(sc);
    const CollectingSink& sink = run->sink;
    bool all_interior_split = true;
    long split = 0;
    std::size_t first = 0;  // the tent's first simplex
    for (std::size_t i = 0; i < sink.tents.size(); ++i) {
      const TentView& t = sink.tents[i];
      const int size = sink.tent_size[i];
      if (run->mesh.star(t.base).size() == 2) {
        // The two neighbours' front vertices: the tent's vertices other than p and p'.
        std::set<long> others;
        for (int j = 0; j < size; ++j) {
          for (long v : sink.simplices[first + j]) {
            if (v != t.bottom_vertex && v != t.top_vertex) others.insert(v);
          }
        }
        TENTS_PROP_CHECK(sc, others.size() == 2, "an interior tent without two neighbours");
        const long q1 = *others.begin(), q2 = *others.rbegin();
        auto side = [&](long apex) {
          SimplexPoints<2, double> tri{};
          for (int j = 0; j < 2; ++j) {
            tri[0][j] = sink.vertices[q1][j];
            tri[1][j] = sink.vertices[q2][j];
            tri[2][j] = sink.vertices[apex][j];
          }
          return orientation_sign<2>(tri);
        };
        const int below = side(t.bottom_vertex), above = side(t.top_vertex);
        const bool splittable = below != 0 && above != 0 && below != above && sink.causal({q1, q2});
        TENTS_PROP_CHECK(
            sc, (t.groups == 2) == splittable,
            "tent " + std::to_string(i) +
                (splittable ? " could be split but was not" : " was split but cannot be"));
        all_interior_split = all_interior_split && splittable;
        split += t.groups == 2 ? 1 : 0;
      } else {
        TENTS_PROP_CHECK(sc, t.groups == 1, "a boundary tent was split");
      }
      first += static_cast<std::size_t>(size);
    }
    const verify::Certificate c = certify_pitched(*run, sc, 2);
    TENTS_PROP_CHECK(sc, c.certified, "split output does not certify with --k 2");
    TENTS_PROP_CHECK(sc, c.groups == static_cast<long>(sink.tents.size()) + split,
                     "certifier groups != tents + split tents");
    if (run->result.completed && !sink.tents.empty()) {
      TENTS_PROP_CHECK(sc, run->result.stats.largest_group == c.k,
                       "the kernel reports k = " + std::to_string(run->result.stats.largest_group) +
                           ", the certifier " + std::to_string(c.k));
      TENTS_PROP_CHECK(sc, (c.k == 1) == all_interior_split,
                       "k = " + std::to_string(c.k) +
                           " but every interior tent split: " + std::to_string(all_interior_split));
    }
    RC_CLASSIFY(c.k == 1, "k = 1");
    RC_CLASSIFY(c.k == 2, "k = 2");
  });
}

}  // namespace
}  // namespace tents::properties
