// Definition 5 (the tent and its apex) and Definition 6 (legal bases) of Üngör & Sheffer,
// checked step by step on the kernel's advancing-front API (propose / satisfies / adjust /
// commit) against an independent model of the front kept by the test itself.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>

#include "property_support.hpp"

namespace tents::properties {
namespace {

// The front as the test sees it: the time and the cone of every space vertex, updated from
// what the test commits (never read back from the pitcher).
struct FrontModel {
  std::vector<double> times;
  std::vector<Cone> cones;
};

bool legal_in(const SpaceMesh& mesh, const FrontModel& front, int p) {
  for (int q : mesh.neighbours(p)) {
    if (front.times[q] < front.times[p]) return false;
  }
  return true;
}

// What a step looks like to a check: the front before the tent, and the tent as proposed.
struct Step {
  const SpaceMesh& mesh;
  const FrontModel& front;
  const TentProposal& tent;
  Pitcher& pitcher;
};

// The advancing-front loop of pitch_slab (Fig. 5), with `on_proposal` called on every
// proposal before the solver's cone is consulted, and `on_adjusted` after every adjustment
// with the cone it was adjusted for. Returns false if the front got stuck (the apex cone
// admits no apex above the base), which only a time-dependent field may cause.
template <class OnProposal, class OnAdjusted, class BeforePropose>
bool drive(const Scenario& sc, OnProposal&& on_proposal, OnAdjusted&& on_adjusted,
           BeforePropose&& before_propose) {
  const SpaceMesh mesh = SpaceMesh::build(sc.mesh.data, {true});
  const auto field = sc.field.make();
  FrontModel front;
  front.times = sc.flat() ? std::vector<double>(mesh.vertex_count(), 0.0) : sc.initial_times;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    front.cones.push_back(field->at(v, mesh.point(v), front.times[v]));
  }
  CollectingSink sink;
  const PitchOptions options = sc.options();
  auto pitcher = make_pitcher(mesh, front.times, front.cones, options, sink);
  for (;;) {
    before_propose(mesh, front, *pitcher);
    auto tent = pitcher->propose();
    if (!tent) break;
    on_proposal(Step{mesh, front, *tent, *pitcher});
    const int p = tent->base;
    Cone apex_cone = field->at(p, mesh.point(p), tent->apex);
    while (!pitcher->satisfies(*tent, apex_cone)) {
      if (tent->adjustments >= options.max_adjustments || !pitcher->adjust(*tent, apex_cone)) {
        return false;
      }
      on_adjusted(Step{mesh, front, *tent, *pitcher}, apex_cone);
      apex_cone = field->at(p, mesh.point(p), tent->apex);
    }
    pitcher->commit(*tent, apex_cone);
    front.times[p] = tent->apex;
    front.cones[p] = apex_cone;
  }
  if (!pitcher->finished()) {
    // Giving up is allowed only when no legal base below T can rise by even one double at
    // its neighbours' cones (exact): the pitcher must not miss a tent. With an isotropic,
    // time-independent field it must never happen (Lemma 1 gives every lowest vertex a tent).
    TENTS_PROP_CHECK(sc, sc.field.anisotropic() || sc.field.time_dependent(),
                     "propose() gave up before every vertex reached T");
    for (int p = 0; p < mesh.vertex_count(); ++p) {
      if (!mesh.active(p) || front.times[p] >= sc.end_time || !legal_in(mesh, front, p)) continue;
      const double up = std::min(std::nextafter(front.times[p], HUGE_VAL), sc.end_time);
      TENTS_PROP_CHECK(sc, !tent_faces_causal(mesh, front.times, front.cones, p, up, nullptr),
                       "propose() gave up, but vertex " + std::to_string(p) + " can rise");
    }
    RC_TAG("stuck (anisotropic or time-dependent cone)");
    return false;
  }
  return true;
}

// A cone no face of these meshes comes near: with it as the "apex cone", satisfies() decides
// causality at e's cones alone, the constraint Definition 5 builds the apex from.
const Cone kPermissive = Cone::from_slope(0x1p+200);

// The apex is the largest double at which every new face is causal at the cones it is
// built from: holds at the apex, fails one double higher (the exact predicates decide;
// both the pitcher's satisfies() and the test's own face checks are asked).
void check_largest(const Scenario& sc, const Step& s, const Cone* apex_cone, const char* stage) {
  const int p = s.tent.base;
  const std::string where = std::string(stage) + " tent at vertex " + std::to_string(p);
  TENTS_PROP_CHECK(
      sc, tent_faces_causal(s.mesh, s.front.times, s.front.cones, p, s.tent.apex, apex_cone),
      where + ": a new face is not causal at the apex");
  TENTS_PROP_CHECK(sc, s.pitcher.satisfies(s.tent, apex_cone ? *apex_cone : kPermissive),
                   where + ": satisfies() rejects the apex it built");
  if (s.tent.capped) {
    TENTS_PROP_CHECK(sc, s.tent.apex == sc.end_time, where + ": capped below T");
    return;
  }
  TENTS_PROP_CHECK(sc, s.tent.apex < sc.end_time, where + ": apex at T but not marked capped");
  TentProposal higher = s.tent;
  higher.apex = std::nextafter(s.tent.apex, HUGE_VAL);
  TENTS_PROP_CHECK(
      sc, !tent_faces_causal(s.mesh, s.front.times, s.front.cones, p, higher.apex, apex_cone),
      where + ": the next double up is still causal (apex not the largest)");
  TENTS_PROP_CHECK(sc, !s.pitcher.satisfies(higher, apex_cone ? *apex_cone : kPermissive),
                   where + ": satisfies() accepts the next double up");
}

// Definition 5: for every proposal the apex p' is the lowest intersection of the cone planes
// of E(p) with pole(p), realised in doubles as the largest double at which every face
// (e, p') is causal at e's cones; after adjust() for the cone the field gives at p' (the
// corrected Lemma 2), the largest double causal at e's cones AND that cone. Capped apexes
// sit exactly at T. The apex is strictly above the base.
RC_GTEST_PROP(Definition5_Apex, ApexIsLargestCausalDouble, ()) {
  const Scenario sc = *support::gen::scenario();
  classify(sc);
  run_case(sc, [&] {
    long capped = 0, adjusted = 0;
    drive(
        sc,
        [&](const Step& s) {
          TENTS_PROP_CHECK(sc, s.tent.bottom == s.front.times[s.tent.base],
                           "the proposal's bottom is not the base's front time");
          TENTS_PROP_CHECK(sc, s.tent.apex > s.tent.bottom, "apex not above the base");
          check_largest(sc, s, nullptr, "proposed");
          capped += s.tent.capped ? 1 : 0;
        },
        [&](const Step& s, const Cone& cone) {
          TENTS_PROP_CHECK(sc, s.tent.apex > s.tent.bottom, "adjusted apex not above the base");
          check_largest(sc, s, &cone, "adjusted");
          ++adjusted;
        },
        [](const SpaceMesh&, const FrontModel&, const Pitcher&) {});
    RC_CLASSIFY(capped > 0, "capped at T");
    RC_CLASSIFY(adjusted > 0, "apex adjusted");
  });
}

// Definition 6: every base the pitcher proposes is legal in the test's own front model (no
// neighbour strictly lower, and not yet at T).
RC_GTEST_PROP(Definition6_LegalBase, EveryBaseIsLegal, ()) {
  const Scenario sc = *support::gen::scenario();
  classify(sc);
  run_case(sc, [&] {
    drive(
        sc,
        [&](const Step& s) {
          const int p = s.tent.base;
          TENTS_PROP_CHECK(sc, legal_in(s.mesh, s.front, p),
                           "illegal base " + std::to_string(p) + ": a neighbour is lower");
          TENTS_PROP_CHECK(sc, s.front.times[p] < sc.end_time, "base already at T");
        },
        [](const Step&, const Cone&) {},
        [](const SpaceMesh&, const FrontModel&, const Pitcher&) {});
  });
}

// Section 3.3: "such a node always exists, since the lowest node on the front is always
// legal". Checked as: before every step the lowest front vertex below T is legal in the
// model; the pitcher never gives up while a vertex is below T (drive() checks finished()
// at the end; with time-independent isotropic fields Lemma 1 gives the lowest vertex a
// tent of positive height, and an anisotropic cone may stall the front only where no legal
// base can rise, see Lemma1_Regression.AnisotropicConeStallsAcuteTriangle); and with the
// lowest-node heuristic the proposed base is a lowest vertex.
RC_GTEST_PROP(Definition6_LegalBase, LowestVertexIsAlwaysLegal, ()) {
  support::gen::ScenarioFilter filter;
  filter.field.time_dependent = false;
  const Scenario sc = *support::gen::scenario(filter);
  classify(sc);
  run_case(sc, [&] {
    double lowest_time = 0.0;
    const bool completed = drive(
        sc,
        [&](const Step& s) {
          // (An anisotropic cone can stall the lowest vertex; the pitcher then moves on.)
          if (sc.heuristic == Heuristic::lowest_node && !sc.field.anisotropic()) {
            TENTS_PROP_CHECK(sc, s.front.times[s.tent.base] == lowest_time,
                             "lowest-node heuristic proposed a vertex above the lowest");
          }
        },
        [](const Step&, const Cone&) {},
        [&](const SpaceMesh& mesh, const FrontModel& front, const Pitcher&) {
          int lowest = -1;
          for (int v = 0; v < mesh.vertex_count(); ++v) {
            if (!mesh.active(v) || front.times[v] >= sc.end_time) continue;
            if (lowest < 0 || front.times[v] < front.times[lowest]) lowest = v;
          }
          if (lowest < 0) return;
          lowest_time = front.times[lowest];
          TENTS_PROP_CHECK(sc, legal_in(mesh, front, lowest), "the lowest vertex is illegal");
        });
    TENTS_PROP_CHECK(sc, completed || sc.field.anisotropic(),
                     "stuck with a time-independent isotropic field");
  });
}

}  // namespace
}  // namespace tents::properties
