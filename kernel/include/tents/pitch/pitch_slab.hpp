#pragma once
// The whole-slab loop: pitch until every front vertex reaches T, evaluating a known field at
// each new apex (the advancing-front loop of Fig. 5 with the field as the "solver").
//
// Every committed tent is causal at the cone the field gives at its apex (exact). The apex
// comes from apex_for_own_cone (kernel/src/pitch/apex_for_own_cone.hpp), starting from the
// proposal u (the largest double causal at the neighbours' cones, capped at T); call t
// own-causal when every new face is causal at the neighbours' cones and at the field's cone
// at (x_p, t):
//  - When the field bounds itself over time (ConeField::loosest_cone, as every
//    time-independent field does), the apex is the LARGEST own-causal double in
//    (bottom, u], and a base is set aside only when no double there is own-causal. For a
//    field that does not change in time this is the largest double causal at its cone.
//  - When it does not (loosest_cone gives nullopt), or its bound is too loose for the
//    branch-and-bound to finish within kMaxBoundSteps intervals, the apex is only a local
//    top: own-causal, with the next double up not own-causal (or the apex is u); such
//    tents are counted in apexes_not_proved_largest.
// A base with no apex found is set aside until a neighbour's tent changes it; the slab
// stops (completed = false) only when no base is left, and then names the stuck bases.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tents/field/cone_field.hpp"
#include "tents/pitch/parallel_pitch.hpp"
#include "tents/pitch/pitcher.hpp"

namespace tents {

struct SlabResult {
  bool completed = false;  // false: the front got stuck before T
  PitchStats stats;
  int stuck_vertex = -1;  // when not completed: the first stuck base (a vertex below T)
  // When not completed: the legal bases (local minima of the front below T) that no apex
  // above could be found for, the first few (at most kStuckBasesListed) in vertex order,
  // and how many there are in all.
  std::vector<int> stuck_bases;
  static constexpr int kStuckBasesListed = 8;
  long stuck_base_count = 0;
  // Tents whose apex is a local top only (see above): 0 whenever the field bounds itself.
  long apexes_not_proved_largest = 0;
  // Times a base was passed over because no apex above it was found causal at its own cone
  // (time-dependent or anisotropic fields); a neighbour's tent brings it back.
  long set_aside = 0;
  // The progress rule's proved bound on the number of tents, when it has one (box).
  std::optional<double> tent_bound;
  // When not completed: for each listed stuck base, its time, the largest apex its rule
  // allows and the largest apex causality allows (the base's time when none above).
  struct StuckBase {
    int vertex = -1;
    double time = 0.0;
    double rule_allows = 0.0;
    double causality_allows = 0.0;
  };
  std::vector<StuckBase> stuck_details;
  // How the slab was scheduled: the serial loop, or rounds on several threads.
  RoundStats rounds;
};

// initial_times: one per vertex, or empty for a flat front at start_time. Throws InputError
// (any other count of times included) / FieldError on bad input. The modes other than paper
// need ConeField::tightest_cone over [t0(v), T] at every vertex (FieldError if the field
// has none).
SlabResult pitch_slab(const SpaceMesh& mesh, const ConeField& field,
                      std::span<const double> initial_times, double start_time,
                      const PitchOptions& options, TentSink& sink);
// The same with parallel.threads != 1: the round schedule of parallel_pitch.hpp (the serial
// run's tents in another order) when the heuristic and the rule allow it, the serial loop
// otherwise (result.rounds says which). The sink is called from the calling thread only.
SlabResult pitch_slab(const SpaceMesh& mesh, const ConeField& field,
                      std::span<const double> initial_times, double start_time,
                      const PitchOptions& options, TentSink& sink, const ParallelOptions& parallel);

// "base 3", "bases 3, 7 and 12" or "bases 3, 7, ... (40 in all)": the stuck bases for a
// message ("vertex V" when none was recorded).
std::string describe_stuck_bases(const SlabResult& result);

// One line per listed stuck base: "vertex V at t = ..., the rule allows up to ..., causality
// up to ...".
std::string describe_stuck_details(const SlabResult& result);

}  // namespace tents
