#include "tents/pitch/pitch_slab.hpp"

#include <optional>
#include <vector>

#include "tents/number/error.hpp"

namespace tents {

SlabResult pitch_slab(const SpaceMesh& mesh, const ConeField& field,
                      std::span<const double> initial_times, double start_time,
                      const PitchOptions& options, TentSink& sink) {
  const int nv = mesh.vertex_count();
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
    std::optional<TentProposal> tent = proposed;
    // Fig. 5, "adjust the element(s) if necessary": the cone at the apex is known only once
    // the apex is; lower the apex until the tent is causal at the cone found there.
    Cone apex_cone = field.at(tent->base, mesh.point(tent->base), tent->apex);
    validate_cone(apex_cone, mesh.dimension());
    while (!pitcher->satisfies(*tent, apex_cone)) {
      if (tent->adjustments >= options.max_adjustments || !pitcher->adjust(*tent, apex_cone)) {
        result.stats = pitcher->stats();
        result.stuck_vertex = tent->base;
        return result;
      }
      apex_cone = field.at(tent->base, mesh.point(tent->base), tent->apex);
      validate_cone(apex_cone, mesh.dimension());
    }
    // A time-dependent field can be looser at the lowered apex than where it was first
    // evaluated: raise the apex again (never above the proposal) while the cone found at the
    // higher point still admits it, so the apex stays the largest double for its own cone.
    for (int round = 0; tent->adjustments > 0 && round < options.max_adjustments; ++round) {
      TentProposal higher = *proposed;
      if (!pitcher->adjust(higher, apex_cone) || !(higher.apex > tent->apex)) break;
      const Cone higher_cone = field.at(tent->base, mesh.point(tent->base), higher.apex);
      validate_cone(higher_cone, mesh.dimension());
      if (!pitcher->satisfies(higher, higher_cone)) break;
      higher.adjustments = tent->adjustments;
      *tent = higher;
      apex_cone = higher_cone;
    }
    pitcher->commit(*tent, apex_cone);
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
