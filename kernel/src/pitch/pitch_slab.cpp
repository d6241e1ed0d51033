#include "tents/pitch/pitch_slab.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "apex_search.hpp"
#include "tents/number/error.hpp"

namespace tents {

namespace {

// The field's cone at the apex of `tent` (checked: a field may not hand out a bad cone).
Cone apex_cone_of(const SpaceMesh& mesh, const ConeField& field, const TentProposal& tent) {
  Cone cone = field.at(tent.base, mesh.point(tent.base), tent.apex);
  validate_cone(cone, mesh.dimension());
  return cone;
}

// Fig. 5, "adjust the element(s) if necessary", as a fixed-point iteration: lower the apex
// to the highest double causal at the cone found at the current apex, look the cone up
// there, repeat. One step when the cone does not change with time or tightens; a cone that
// widens with time approaches the fixed point from above and may need more.
bool adjust_by_iteration(Pitcher& pitcher, const SpaceMesh& mesh, const ConeField& field,
                         const PitchOptions& options, TentProposal& tent, Cone& cone) {
  cone = apex_cone_of(mesh, field, tent);
  while (!pitcher.satisfies(tent, cone)) {
    if (tent.adjustments >= options.max_adjustments || !pitcher.adjust(tent, cone)) return false;
    cone = apex_cone_of(mesh, field, tent);
  }
  return true;
}

// A time-dependent field can be looser at the lowered apex than where it was first
// evaluated: raise the apex again (never above the proposal) while the cone found at the
// higher point still admits it, so the apex stays the largest double for its own cone.
void raise_again(Pitcher& pitcher, const SpaceMesh& mesh, const ConeField& field,
                 const PitchOptions& options, const TentProposal& proposed, TentProposal& tent,
                 Cone& cone) {
  for (int round = 0; tent.adjustments > 0 && round < options.max_adjustments; ++round) {
    TentProposal higher = proposed;
    if (!pitcher.adjust(higher, cone) || !(higher.apex > tent.apex)) return;
    const Cone higher_cone = apex_cone_of(mesh, field, higher);
    if (!pitcher.satisfies(higher, higher_cone)) return;
    higher.adjustments = tent.adjustments;
    tent = higher;
    cone = higher_cone;
  }
}

// When the iteration does not settle: look for an apex causal at its own cone by scanning
// (bottom, proposal) from the top, linearly and then geometrically towards the bottom, and
// bisect from the first causal probe to the double below one that is not (a local top: a
// field that varies in time need not admit an interval of apexes). Rare and slow on
// purpose; every answer is the exact predicate's.
bool adjust_by_scan(Pitcher& pitcher, const SpaceMesh& mesh, const ConeField& field,
                    const TentProposal& proposed, TentProposal& tent, Cone& cone) {
  const double bottom = proposed.bottom;
  const double span = proposed.apex - bottom;
  auto causal_at = [&](double t, Cone* found) {
    TentProposal candidate = proposed;
    candidate.apex = t;
    const Cone at = apex_cone_of(mesh, field, candidate);
    if (!pitcher.satisfies(candidate, at)) return false;
    if (found != nullptr) *found = at;
    return true;
  };
  constexpr int kLinear = 64;
  constexpr int kGeometric = 240;  // fractions 2^(-k/4) below 1/64, down to 2^-60
  double above = proposed.apex;    // not causal at its own cone
  std::optional<double> causal;
  for (int k = 1; k < kLinear + kGeometric && !causal; ++k) {
    const double fraction = k < kLinear ? 1.0 - static_cast<double>(k) / kLinear
                                        : std::ldexp(1.0, -(k - kLinear) / 4 - 6) *
                                              std::exp2(-((k - kLinear) % 4) / 4.0);
    const double t = bottom + span * fraction;
    if (!(t > bottom) || !(t < above)) continue;
    if (causal_at(t, nullptr)) {
      causal = t;
    } else {
      above = t;
    }
  }
  if (!causal) return false;
  OrderedKey lo = ordered_key(*causal);
  OrderedKey hi = ordered_key(above);
  while (hi - lo > 1) {
    const OrderedKey mid = lo + (hi - lo) / 2;
    if (causal_at(from_ordered_key(mid), nullptr)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  tent = proposed;
  tent.apex = from_ordered_key(lo);
  tent.capped = false;
  tent.adjustments = proposed.adjustments + 1;
  return causal_at(tent.apex, &cone);
}

}  // namespace

SlabResult pitch_slab(const SpaceMesh& mesh, const ConeField& field,
                      std::span<const double> initial_times, double start_time,
                      const PitchOptions& options, TentSink& sink) {
  const int nv = mesh.vertex_count();
  // Before any time is read: the field is evaluated at times[v] for every vertex.
  if (!initial_times.empty() && initial_times.size() != static_cast<std::size_t>(nv)) {
    throw InputError(mesh.file(), 0,
                     "got " + std::to_string(initial_times.size()) + " initial times for " +
                         std::to_string(nv) +
                         " vertices (one per vertex, or none for a flat front)");
  }
  std::vector<double> times(initial_times.begin(), initial_times.end());
  if (times.empty()) times.assign(nv, start_time);
  std::vector<Cone> cones(nv);
  for (int v = 0; v < nv; ++v) {
    cones[v] = field.at(v, mesh.point(v), times[v]);
    validate_cone(cones[v], mesh.dimension());
  }
  auto pitcher = make_pitcher(mesh, times, cones, options, sink);
  SlabResult result;
  while (auto proposed = pitcher->propose()) {
    // The cone at the apex is known only once the apex is: the tent must be causal at it.
    TentProposal tent = *proposed;
    Cone apex_cone;
    if (adjust_by_iteration(*pitcher, mesh, field, options, tent, apex_cone)) {
      raise_again(*pitcher, mesh, field, options, *proposed, tent, apex_cone);
    } else if (!adjust_by_scan(*pitcher, mesh, field, *proposed, tent, apex_cone)) {
      // No apex above this base found causal at its own cone: try the other vertices; a
      // neighbour's tent brings this one back.
      pitcher->set_aside(proposed->base);
      ++result.set_aside;
      continue;
    }
    pitcher->commit(tent, apex_cone);
  }
  result.stats = pitcher->stats();
  result.completed = pitcher->finished();
  if (!result.completed) {
    for (int v = 0; v < nv; ++v) {
      if (mesh.active(v) && pitcher->front_time(v) < options.end_time) {
        result.stuck_vertex = v;
        break;
      }
    }
  }
  return result;
}

}  // namespace tents
