#include "tents/pitch/pitch_slab.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "apex_for_own_cone.hpp"
#include "distinct_cones.hpp"
#include "parallel_rounds.hpp"
#include "tents/number/error.hpp"

namespace tents {

SlabResult pitch_slab(const SpaceMesh& mesh, const ConeField& field,
                      std::span<const double> initial_times, double start_time,
                      const PitchOptions& options, TentSink& sink) {
  return pitch_slab(mesh, field, initial_times, start_time, options, sink, ParallelOptions{});
}

SlabResult pitch_slab(const SpaceMesh& mesh, const ConeField& field,
                      std::span<const double> initial_times, double start_time,
                      const PitchOptions& options, TentSink& sink,
                      const ParallelOptions& parallel) {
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
  // (make_pitcher checks these too, but the field must not be asked about such a time.)
  if (!std::isfinite(options.end_time)) {
    throw InputError(mesh.file(), 0, "the slab end time must be finite");
  }
  for (int v = 0; v < nv; ++v) {
    if (!(std::isfinite(times[v]) && times[v] <= options.end_time)) {
      throw InputError(mesh.file(), initial_times.empty() ? 0 : mesh.vertex_line(v),
                       "initial time of vertex " + std::to_string(v) +
                           " is not finite or lies above the slab end");
    }
  }
  std::vector<Cone> cones(nv);
  for (int v = 0; v < nv; ++v) {
    cones[v] = field.at(v, mesh.point(v), times[v]);
    validate_cone(cones[v], mesh.dimension());
  }
  // The rules that fix a box or a height per element up front need, at every vertex, a cone
  // at least as strict as any it will carry in the slab.
  std::vector<Cone> rule_cones;
  if (options.mode != ProgressMode::paper) {
    rule_cones.resize(nv);
    for (int v = 0; v < nv; ++v) {
      const std::optional<Cone> strict =
          field.tightest_cone(v, mesh.point(v), times[v], options.end_time);
      if (!strict) {
        throw FieldError(std::string("the ") + progress_mode_name(options.mode) +
                         " mode needs a field that bounds its cones from below over the slab; " +
                         field.description() + " does not");
      }
      validate_cone(*strict, mesh.dimension());
      rule_cones[v] = *strict;
      // The hybrid's progress on acute elements (Lemma 1) needs cones that stay put.
      const std::optional<Cone> loose =
          field.loosest_cone(v, mesh.point(v), times[v], options.end_time);
      if (options.mode == ProgressMode::hybrid && !(loose && same_cone(*loose, *strict))) {
        throw FieldError("the hybrid mode needs a field that does not change in time; " +
                         field.description() + " does (use --mode box)");
      }
    }
  }
  auto pitcher = make_round_pitcher(mesh, times, cones, options, sink, rule_cones);
  SlabResult result;
  if (parallel.threads != 1 && !pitcher->rounds_match_serial()) {
    result.rounds.serial_reason =
        options.heuristic != Heuristic::lowest_node
            ? std::string("the ") + heuristic_name(options.heuristic) +
                  " heuristic's keys are not local (only lowest-node pitches in rounds)"
            : std::string("the ") + progress_mode_name(options.mode) +
                  " mode lets a base wait on a global condition (only paper, box, hybrid and "
                  "erickson pitch in rounds)";
  }
  if (parallel.threads != 1 && pitcher->rounds_match_serial()) {
    pitch_in_rounds(*pitcher, mesh, field, resolve_thread_count(parallel.threads),
                    parallel.min_parallel_round, result);
  }
  while (auto proposed = pitcher->propose()) {
    // The cone at the apex is known only once the apex is: the tent must be causal at it.
    const OwnConeApex found = apex_for_own_cone(*pitcher, mesh, field, *proposed);
    if (!found.tent) {
      // No apex above this base causal at its own cone: try the other vertices; a
      // neighbour's tent brings this one back.
      pitcher->set_aside(proposed->base);
      ++result.set_aside;
      continue;
    }
    if (!found.proved) ++result.apexes_not_proved_largest;
    pitcher->commit(*found.tent, found.cone);
  }
  result.stats = pitcher->stats();
  result.tent_bound = pitcher->tent_bound();
  result.completed = pitcher->finished();
  if (!result.completed) {
    for (int v = 0; v < nv; ++v) {
      if (!mesh.active(v) || pitcher->front_time(v) >= options.end_time) continue;
      if (result.stuck_vertex < 0) result.stuck_vertex = v;
      bool legal = true;
      for (const int q : mesh.neighbours(v))
        legal = legal && pitcher->front_time(q) >= pitcher->front_time(v);
      if (legal) {
        ++result.stuck_base_count;
        if (result.stuck_bases.size() < static_cast<std::size_t>(SlabResult::kStuckBasesListed)) {
          result.stuck_bases.push_back(v);
          SlabResult::StuckBase detail;
          detail.vertex = v;
          detail.time = pitcher->front_time(v);
          detail.rule_allows = pitcher->rule_ceiling(v);
          const Cone own = field.at(v, mesh.point(v), detail.time);
          const auto causal = pitcher->highest_causal_apex(v, detail.time, options.end_time, own);
          detail.causality_allows = causal ? *causal : detail.time;
          result.stuck_details.push_back(detail);
        }
      }
    }
    if (!result.stuck_bases.empty()) result.stuck_vertex = result.stuck_bases.front();
  }
  return result;
}

std::string describe_stuck_bases(const SlabResult& result) {
  const auto& bases = result.stuck_bases;
  if (bases.empty()) return "vertex " + std::to_string(result.stuck_vertex);
  std::string out = bases.size() == 1 ? "base " : "bases ";
  const bool all = result.stuck_base_count <= static_cast<long>(bases.size());
  for (std::size_t i = 0; i < bases.size(); ++i) {
    if (i > 0) out += all && i + 1 == bases.size() ? " and " : ", ";
    out += std::to_string(bases[i]);
  }
  if (!all) out += ", ... (" + std::to_string(result.stuck_base_count) + " in all)";
  return out;
}

std::string describe_stuck_details(const SlabResult& result) {
  const auto text = [](double t) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", t);
    return std::string(buffer);
  };
  std::string out;
  for (const auto& d : result.stuck_details) {
    out += "  vertex " + std::to_string(d.vertex) + " at t = " + text(d.time) +
           ": the rule allows up to t = " + text(d.rule_allows) +
           ", causality up to t = " + text(d.causality_allows) + "\n";
  }
  return out;
}

}  // namespace tents
