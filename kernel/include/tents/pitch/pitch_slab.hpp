#pragma once
// The whole-slab loop: pitch until every front vertex reaches T, evaluating a known field at
// each new apex (the advancing-front loop of Fig. 5 with the field as the "solver").
//
// Every committed tent is causal at the cone the field gives at its apex (exact). With a
// field that does not change in time the apex is the largest such double. With one that
// does, the apex comes from Fig. 5's adjustment (lower onto the cone found at the apex,
// repeat, then raise again while the cone at the higher point admits it) or, when that does
// not settle within max_adjustments, from an exact scan below the proposal: a double causal
// at its own cone whose next double up is not. A base with no apex found is set aside until
// a neighbour's tent changes it; the slab stops (completed = false) only when no base is
// left.

#include <span>
#include <vector>

#include "tents/field/cone_field.hpp"
#include "tents/pitch/pitcher.hpp"

namespace tents {

struct SlabResult {
  bool completed = false;  // false: the front got stuck before T
  PitchStats stats;
  int stuck_vertex = -1;  // a vertex below T when not completed
  // When not completed: the legal bases (local minima of the front below T) that no apex
  // above could be found for, the first few (at most kStuckBasesListed).
  std::vector<int> stuck_bases;
  static constexpr int kStuckBasesListed = 8;
  // Times a base was passed over because no apex above it was found causal at its own cone
  // (time-dependent or anisotropic fields); a neighbour's tent brings it back.
  long set_aside = 0;
};

// initial_times: one per vertex, or empty for a flat front at start_time. Throws InputError
// (any other count of times included) / FieldError on bad input.
SlabResult pitch_slab(const SpaceMesh& mesh, const ConeField& field,
                      std::span<const double> initial_times, double start_time,
                      const PitchOptions& options, TentSink& sink);

}  // namespace tents
