// Theorem 1 (verification) of Üngör & Sheffer: the tent-pitching algorithm terminates with a
// mesh of the whole slab that k-satisfies the cone constraint.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "property_support.hpp"

namespace tents::properties {
namespace {

// For time-independent fields: pitch_slab completes; every tent raises its base by at least
// epsilon = min(a_i) delta s_min or up to T (Lemma 1, see lemma1_validity.cpp), so the number
// of tents is at most |V| * ceil((T - t_min) / epsilon) (proofs/Theorem1_Termination.v,
// run_length_bound); the final front is
// flat at T (the last tent of every vertex ends exactly at T); and the certifier's exact
// total volume is the slab's, sum over K of |K| (T - mean initial time on K) (mesh measure
// times T on a flat front, then also checked through --domain-volume), with k <= the largest
// star.
RC_GTEST_PROP(Theorem1_Termination, FinishesWithinBound, ()) {
  support::gen::ScenarioFilter filter;
  filter.field.time_dependent = false;
  // Anisotropic cones are left out: they can stall the front on an acute mesh
  // (Lemma1_Regression.AnisotropicConeStallsAcuteTriangle), so Theorem 1 does not hold
  // for them.
  filter.field.anisotropic = false;
  const Scenario sc = *support::gen::scenario(filter);
  classify(sc);
  run_case(sc, [&] {
    const auto run = pitch_scenario(sc);
    const SpaceMesh& mesh = run->mesh;
    const CollectingSink& sink = run->sink;
    TENTS_PROP_CHECK(sc, run->result.completed,
                     "stuck at vertex " + std::to_string(run->result.stuck_vertex));
    long active = 0;
    double lowest = sc.flat() ? 0.0 : HUGE_VAL;
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      if (!mesh.active(v)) continue;
      ++active;
      if (!sc.flat()) lowest = std::min(lowest, sc.initial_times[v]);
    }
    const long tents = static_cast<long>(sink.tents.size());
    TENTS_PROP_CHECK(sc, run->result.stats.tents == tents, "stats.tents != tents emitted");
    {
      const double s_min = support::smallest_vertex_slope(mesh, *run->field, sc.initial_times);
      const double epsilon = lemma1_height_bound(mesh, s_min) * (1.0 - 1e-9);
      const double per_vertex = std::ceil((sc.end_time - lowest) / epsilon);
      TENTS_PROP_CHECK(sc, static_cast<double>(tents) <= static_cast<double>(active) * per_vertex,
                       std::to_string(tents) + " tents > |V| ceil((T - t0) / eps) = " +
                           std::to_string(active) + " * " + std::to_string(per_vertex));
    }
    std::vector<double> last(mesh.vertex_count(), -HUGE_VAL);
    for (const TentView& t : sink.tents) last[t.base] = t.top;
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      if (!mesh.active(v)) continue;
      TENTS_PROP_CHECK(sc, last[v] == sc.end_time,
                       "vertex " + std::to_string(v) + " ends below T (front not flat)");
    }
    const Rational expected = expected_slab_volume(mesh, sc.initial_times, sc.end_time);
    const verify::Certificate c = certify_pitched(*run, sc, mesh.largest_star());
    TENTS_PROP_CHECK(sc, c.coverage_ok.value_or(false),
                     "the output does not cover the domain's slab exactly once (--domain)");
    TENTS_PROP_CHECK(sc, c.total_volume == expected,
                     "total volume " + approximate_decimal(c.total_volume) + " != slab " +
                         approximate_decimal(expected));
    TENTS_PROP_CHECK(sc, c.certified, "the output does not certify (k, volume, order)");
    RC_CLASSIFY(static_cast<double>(tents) / static_cast<double>(active) > 4.0,
                "more than 4 tents per vertex");
  });
}

}  // namespace
}  // namespace tents::properties
