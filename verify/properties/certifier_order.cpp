// The certifier on the kernel's output (not in the paper: the solve order a DG solver needs,
// proofs/CertifierOrder.v): its order is topological, it accepts every kernel output and it
// notices every single mutation of one.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <set>

#include "property_support.hpp"

namespace tents::properties {
namespace {

// Every causal interior face between two groups goes from the simplex below it (opposite
// vertex below the face) to the one above, and the certificate puts the group below at a
// strictly lower level and earlier in the solve order; the graph is acyclic and its number
// of levels equals the kernel's (both are the longest dependency chain + 1).
RC_GTEST_PROP(Certifier, OrderIsTopological, ()) {
  const Scenario sc = *support::gen::scenario();
  classify(sc);
  run_case(sc, [&] {
    const auto run = pitch_scenario(sc);
    const CollectingSink& sink = run->sink;
    const verify::Certificate c = certify_pitched(*run, sc);
    TENTS_PROP_CHECK(sc, c.acyclic, "the group graph has a cycle");
    long checked = 0;
    for (const FaceUse& use : faces_of(sink)) {
      if (use.simplices.size() != 2) continue;
      const long a = use.simplices[0], b = use.simplices[1];
      if (c.group_of[a] == c.group_of[b] || !sink.causal(use.face)) continue;
      const int side_a = side_in_time(sink, use.face, a), side_b = side_in_time(sink, use.face, b);
      TENTS_PROP_CHECK(sc, side_a == -side_b && side_a != 0,
                       "a causal face whose simplices are not one below, one above");
      const long below = side_a < 0 ? a : b, above = side_a < 0 ? b : a;
      TENTS_PROP_CHECK(sc, c.level_of[below] < c.level_of[above],
                       "level of simplex " + std::to_string(below) + " (below) >= level of " +
                           std::to_string(above) + " (above)");
      TENTS_PROP_CHECK(sc, c.group_of[below] < c.group_of[above],
                       "solve order puts the group above first");
      ++checked;
    }
    if (!sink.tents.empty()) {
      TENTS_PROP_CHECK(sc, c.levels == run->result.stats.levels,
                       "certifier levels " + std::to_string(c.levels) + " != kernel levels " +
                           std::to_string(run->result.stats.levels));
    }
    RC_CLASSIFY(checked == 0, "no faces between groups");
  });
}

enum class Mutation { raise_apex, apex_to_base, duplicate, remove, swap_times };

const char* mutation_name(Mutation m) {
  switch (m) {
    case Mutation::raise_apex:
      return "raise an apex";
    case Mutation::apex_to_base:
      return "apex down to its base time";
    case Mutation::duplicate:
      return "duplicate a simplex";
    case Mutation::remove:
      return "delete a simplex";
    case Mutation::swap_times:
      return "swap two apexes' times";
  }
  return "?";
}

void showValue(Mutation m, std::ostream& out) {
  out << mutation_name(m);
}

// Every kernel output certifies (with --k = its k, and --domain-volume on a flat front); one
// random mutation is then detected, each as it must be:
//  - raising an apex that is below T (by one ulp or by a fraction of its tent's height)
//    makes one of its top faces non-causal (the apex was the largest causal double), and that
//    face is interior, so two tents merge: fewer groups (or a fold: non-conforming);
//  - an apex moved down to its base time flattens its tent: zero volume;
//  - a duplicated simplex: non-conforming faces;
//  - a deleted simplex: the exact total volume drops by its volume (a mismatch with
//    --domain-volume on a flat front);
//  - swapping the times of two apexes with different times that share no simplex raises
//    the lower one: as for a raised apex (or zero volume / a fold).
// In every case the certificate is no longer the original one: not certified, or fewer
// groups, zero volume, non-conforming faces, or another total volume.
RC_GTEST_PROP(Certifier, AcceptsKernelOutputRejectsMutation, ()) {
  // Time-independent fields only: with a time-dependent one, pitch_slab adjusts an apex for
  // the cone at the higher apex it first proposed and then stores the (possibly wider) cone
  // at the lowered apex, so the apex need not be the largest causal double for the cones
  // in the mesh, and a raised apex may legitimately stay causal.
  support::gen::ScenarioFilter filter;
  filter.field.time_dependent = false;
  const Scenario sc = *support::gen::scenario(filter);
  classify(sc);
  const auto mutation =
      *rc::gen::element(Mutation::raise_apex, Mutation::apex_to_base, Mutation::duplicate,
                        Mutation::remove, Mutation::swap_times);
  const auto pick = *rc::gen::arbitrary<std::uint32_t>();
  const auto other = *rc::gen::arbitrary<std::uint32_t>();
  const int permille = *rc::gen::weightedOneOf<int>(
      {{1, rc::gen::just(0)}, {2, rc::gen::inRange(1, 1001)}});  // 0: one ulp
  RC_TAG(mutation_name(mutation));
  run_case(sc, [&] {
    const auto run = pitch_scenario(sc);
    const CollectingSink& sink = run->sink;
    RC_PRE(!sink.simplices.empty());
    if (!run->result.completed) {
      // Only an anisotropic cone may stall the front (Lemma1_Regression); a partial slab is
      // not a complete output to certify against --domain-volume.
      TENTS_PROP_CHECK(sc, sc.field.anisotropic(), "the front got stuck before T");
      RC_DISCARD("stalled anisotropic front");
    }
    std::optional<Rational> domain;
    if (sc.flat()) domain = run->mesh.measure();
    const SpaceTimeMeshData original = support::to_spacetime_data(sink);
    verify::CertifyOptions options;
    options.domain_volume = domain;
    const verify::Certificate c0 = verify::certify(original, options);
    TENTS_PROP_CHECK(sc, c0.certified, "the kernel's output does not certify");
    TENTS_PROP_CHECK(sc, c0.groups == static_cast<long>(sink.tents.size()), "groups != tents");
    options.max_group = c0.k;

    SpaceTimeMeshData mesh = original;
    const int n = mesh.space_dimension;
    auto time_of = [&](long v) -> Rational& { return mesh.coordinates[v * (n + 1) + n]; };
    // Tents whose apex is below T: raising their apex must break a face.
    std::vector<std::size_t> uncapped;
    for (std::size_t i = 0; i < sink.tents.size(); ++i) {
      if (sink.tents[i].top < sc.end_time) uncapped.push_back(i);
    }
    std::string what = mutation_name(mutation);
    switch (mutation) {
      case Mutation::raise_apex: {
        RC_PRE(!uncapped.empty());
        const TentView& t = sink.tents[uncapped[pick % uncapped.size()]];
        if (permille == 0) {
          time_of(t.top_vertex) = to_rational(std::nextafter(t.top, HUGE_VAL));
        } else {
          time_of(t.top_vertex) += to_rational(t.top - t.bottom) * Rational(permille, 1000);
        }
        what += " (tent " + std::to_string(t.id) + ")";
        break;
      }
      case Mutation::apex_to_base: {
        const TentView& t = sink.tents[pick % sink.tents.size()];
        time_of(t.top_vertex) = to_rational(t.bottom);
        what += " (tent " + std::to_string(t.id) + ")";
        break;
      }
      case Mutation::duplicate: {
        const std::size_t s = pick % sink.simplices.size();
        for (long v : sink.simplices[s]) mesh.simplices.push_back(static_cast<int>(v));
        mesh.simplex_lines.push_back(0);
        mesh.tents->push_back(sink.simplex_tent[s]);
        break;
      }
      case Mutation::remove: {
        const std::size_t s = pick % sink.simplices.size();
        const std::size_t width = static_cast<std::size_t>(n + 2);
        mesh.simplices.erase(mesh.simplices.begin() + static_cast<long>(s * width),
                             mesh.simplices.begin() + static_cast<long>((s + 1) * width));
        mesh.simplex_lines.pop_back();
        mesh.tents->erase(mesh.tents->begin() + static_cast<long>(s));
        break;
      }
      case Mutation::swap_times: {
        RC_PRE(!uncapped.empty());
        const TentView& a = sink.tents[uncapped[pick % uncapped.size()]];
        // The partner: an apex above a's that shares no simplex with it. (A neighbouring
        // apex can be a vertex of a's top faces, and lowering it while a rises can leave
        // every face causal: a symmetric pair of tents swapped is again a valid mesh.)
        std::set<long> near;
        for (const auto& simplex : sink.simplices) {
          if (std::find(simplex.begin(), simplex.end(), a.top_vertex) != simplex.end()) {
            near.insert(simplex.begin(), simplex.end());
          }
        }
        std::vector<std::size_t> higher;
        for (std::size_t i = 0; i < sink.tents.size(); ++i) {
          if (sink.tents[i].top > a.top && !near.count(sink.tents[i].top_vertex)) {
            higher.push_back(i);
          }
        }
        RC_PRE(!higher.empty());
        const TentView& b = sink.tents[higher[other % higher.size()]];
        std::swap(time_of(a.top_vertex), time_of(b.top_vertex));
        what += " (tents " + std::to_string(a.id) + " and " + std::to_string(b.id) + ")";
        break;
      }
    }
    const verify::Certificate c = verify::certify(mesh, options);
    const bool changed = !c.certified || c.groups < c0.groups || c.zero_volume > 0 ||
                         c.nonconforming_faces > 0 || c.total_volume != c0.total_volume;
    TENTS_PROP_CHECK(sc, changed, "mutation not detected: " + what);
    switch (mutation) {
      case Mutation::raise_apex:
      case Mutation::swap_times:
        TENTS_PROP_CHECK(sc, c.groups < c0.groups || c.zero_volume > 0 || c.nonconforming_faces > 0,
                         what + ": no tents merged, no zero volume, no fold");
        break;
      case Mutation::apex_to_base:
        TENTS_PROP_CHECK(sc, c.zero_volume > 0 && !c.certified, what + ": no zero volume");
        break;
      case Mutation::duplicate:
        TENTS_PROP_CHECK(sc, c.nonconforming_faces > 0 && !c.certified,
                         what + ": no non-conforming face");
        break;
      case Mutation::remove:
        TENTS_PROP_CHECK(sc, c.total_volume < c0.total_volume, what + ": volume did not drop");
        if (domain)
          TENTS_PROP_CHECK(sc, c.volume_ok == false && !c.certified, what + ": volume accepted");
        break;
    }
  });
}

}  // namespace
}  // namespace tents::properties
