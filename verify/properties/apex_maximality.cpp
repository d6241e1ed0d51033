// Maximal apexes for time-dependent cones (issue 17, item 3), replayed exactly.
//
// Lemma (the contract of apex_for_own_cone, kernel/include/tents/pitch/pitch_slab.hpp).
// Call t own-causal for the tent at base p when every new face (e, (x_p, t)) is causal at the
// cones of e's vertices and at the field's cone at (x_p, t). Let u be the proposal: the
// largest double in (bottom, T] causal at e's cones alone. For a field that bounds itself
// over time (ConeField::loosest_cone), every committed apex r is own-causal, and no double
// in (r, u] is; r < u implies in particular that the next double up is not own-causal.
//
// The replay proves the last claim independently of the kernel's own argument: for a range
// [a, b] of doubles above r, L = loosest_cone(p, x_p, r, b) is at least as loose as the
// cone at r, so the times causal at L form an interval (apex_guess.hpp) that contains r;
// if a is not causal at L, no double of [a, b] is, and none is own-causal. A range that
// is not cleared so is split, down to single doubles decided at their own cone exactly.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "property_support.hpp"
#include "tents/support/bounded_pulse_field.hpp"

namespace tents::properties {
namespace {

using support::BoundedPulseField;

// Doubles in numeric order as unsigned keys (both zeros at 2^63), for the replay's ranges.
std::uint64_t key(double x) {
  const auto bits = std::bit_cast<std::uint64_t>(std::fabs(x));
  return std::signbit(x) ? (std::uint64_t{1} << 63) - bits : (std::uint64_t{1} << 63) + bits;
}
double from_key(std::uint64_t k) {
  constexpr std::uint64_t zero = std::uint64_t{1} << 63;
  return k >= zero ? std::bit_cast<double>(k - zero) : -std::bit_cast<double>(zero - k);
}

struct Front {
  const SpaceMesh& mesh;
  const ConeField& field;
  std::vector<double> times;
  std::vector<Cone> cones;

  bool causal_at(int p, double t, const Cone* cone) const {
    return tent_faces_causal(mesh, times, cones, p, t, cone);
  }
  bool own_causal(int p, double t) const {
    const Cone own = field.at(p, mesh.point(p), t);
    return causal_at(p, t, &own);
  }
  // The largest double in [bottom, T] causal at e's cones: the bottom is (the front is
  // causal), so a bisection of the keys between it and the first failing key.
  double proposal(int p, double end_time) const {
    if (causal_at(p, end_time, nullptr)) return end_time;
    std::uint64_t lo = key(times[p]), hi = key(end_time);
    while (hi - lo > 1) {
      const std::uint64_t mid = lo + (hi - lo) / 2;
      (causal_at(p, from_key(mid), nullptr) ? lo : hi) = mid;
    }
    return from_key(lo);
  }
};

enum class Proof { proved, refuted, out_of_budget };

// No double in (r, u] own-causal, by ranges anchored at r (see the lemma above). `budget`
// counts exact decisions.
Proof nothing_above(const Front& front, int p, double r, double u, long& budget) {
  const auto x = front.mesh.point(p);
  std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges{{key(r) + 1, key(u)}};
  while (!ranges.empty()) {
    const auto [lo, hi] = ranges.back();
    ranges.pop_back();
    if (--budget < 0) return Proof::out_of_budget;
    const double a = from_key(lo);
    if (lo == hi) {
      if (front.own_causal(p, a)) return Proof::refuted;
      continue;
    }
    const std::optional<Cone> bound = front.field.loosest_cone(p, x, r, from_key(hi));
    if (!bound) return Proof::out_of_budget;
    if (!front.causal_at(p, a, &*bound)) continue;
    const std::uint64_t mid = lo + (hi - lo) / 2;
    ranges.push_back({mid + 1, hi});
    ranges.push_back({lo, mid});
  }
  return Proof::proved;
}

struct PulseCase {
  Scenario scenario;  // the same cones as the named pulse field, for the counterexample files
  double s0 = 1, a = 0, w = 1;
};

rc::Gen<PulseCase> pulse_case() {
  return rc::gen::mapcat(support::gen::mesh(), [](const support::MeshCase& m) {
    return rc::gen::apply(
        [m](int exponent, int mantissa, int a, int frequency, int amplitude, std::uint32_t seed,
            int quarters, Heuristic heuristic) {
          PulseCase c;
          const SpaceMesh built = SpaceMesh::build(m.data, {true});
          c.s0 = std::ldexp(1.0 + mantissa / 8.0, exponent);
          c.a = a / 10.0;
          // Periods from many tent heights down to about one.
          c.w = (1 + frequency) / (built.smallest_height() * c.s0 * 8);
          Scenario& sc = c.scenario;
          sc.mesh = m;
          sc.field.kind = support::FieldKind::pulse;
          sc.field.parameters = {c.s0, c.a, c.w};
          sc.field.lipschitz = c.s0 * std::fabs(c.a) * c.w;
          sc.heuristic = heuristic;
          const BoundedPulseField field(c.s0, c.a, c.w);
          sc.initial_times = support::causal_front(built, field, amplitude, seed);
          sc.end_time = support::slab_end(built, field, sc.initial_times, quarters);
          return c;
        },
        support::gen::symmetric(3), rc::gen::inRange(0, 8), support::gen::symmetric(9),
        rc::gen::inRange(0, 64),
        rc::gen::weightedOneOf<int>({{2, rc::gen::just(0)}, {1, rc::gen::inRange(0, 9)}}),
        support::gen::seed(), rc::gen::inRange(1, 13),
        rc::gen::element(Heuristic::lowest_apex, Heuristic::optimal_face_angle,
                         Heuristic::max_volume, Heuristic::lowest_node));
  });
}

RC_GTEST_PROP(ApexMaximality, OwnConeApexIsTheLargestOwnCausalDouble, ()) {
  const PulseCase pc = *pulse_case();
  const Scenario& sc = pc.scenario;
  classify(sc);
  run_case(sc, [&] {
    const SpaceMesh mesh = SpaceMesh::build(sc.mesh.data, {true});
    const BoundedPulseField field(pc.s0, pc.a, pc.w);
    CollectingSink sink;
    const SlabResult result = pitch_slab(mesh, field, sc.initial_times, 0.0, sc.options(), sink);

    Front front{mesh,
                field,
                sc.flat() ? std::vector<double>(mesh.vertex_count(), 0.0) : sc.initial_times,
                {}};
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      front.cones.push_back(field.at(v, mesh.point(v), front.times[v]));
    }
    long lowered = 0, unproved = 0, refuted = 0;
    long budget = 200000;  // exact decisions for the whole replay
    for (const TentView& t : sink.tents) {
      const int p = t.base;
      const std::string where = "tent " + std::to_string(t.id) + " at vertex " + std::to_string(p);
      TENTS_PROP_CHECK(sc, t.bottom == front.times[p], where + ": bottom is not the front");
      const double u = front.proposal(p, sc.end_time);
      TENTS_PROP_CHECK(sc, t.top > t.bottom && t.top <= u, where + ": apex outside (bottom, u]");
      TENTS_PROP_CHECK(sc, front.own_causal(p, t.top), where + ": apex not own-causal");
      if (t.top < u) {
        ++lowered;
        TENTS_PROP_CHECK(sc, !front.own_causal(p, std::nextafter(t.top, HUGE_VAL)),
                         where + ": the next double up is own-causal");
        bool rises = false;  // a sample of (apex, u] own-causal: evenly, then near the apex
        for (int k = 1; k <= 120 && !rises; ++k) {
          const double s = k <= 60 ? t.top + (u - t.top) * k / 60.0
                                   : t.top + (u - t.top) * std::ldexp(1.0, -(k - 60));
          rises = s > t.top && s <= u && front.own_causal(p, s);
        }
        const Proof proof = rises ? Proof::refuted : nothing_above(front, p, t.top, u, budget);
        refuted += proof == Proof::refuted ? 1 : 0;
        unproved += proof == Proof::out_of_budget ? 1 : 0;
      }
      front.times[p] = t.top;
      front.cones[p] = sink.cones[t.top_vertex];
    }
    if (!result.completed) {
      // Stuck: the kernel's bases are legal, below T, and none has an own-causal double
      // anywhere up to its proposal (the same replay, from the bottom).
      TENTS_PROP_CHECK(sc, !result.stuck_bases.empty(), "stuck without naming a base");
      for (const int p : result.stuck_bases) {
        TENTS_PROP_CHECK(sc, front.times[p] < sc.end_time, "a stuck base is at T");
        for (const int q : mesh.neighbours(p)) {
          TENTS_PROP_CHECK(sc, front.times[q] >= front.times[p], "a stuck base is not legal");
        }
        // (The bottom anchors the ranges: the front is causal at every cone of its faces,
        // p's own at the bottom included, so it is causal at every bound over [bottom, b].)
        const double u = front.proposal(p, sc.end_time);
        const std::string stuck = "stuck base " + std::to_string(p) + " has an own-causal apex";
        if (u > front.times[p]) {
          TENTS_PROP_CHECK(sc, !front.own_causal(p, u), stuck);
          TENTS_PROP_CHECK(sc, nothing_above(front, p, front.times[p], u, budget) != Proof::refuted,
                           stuck);
        }
      }
    }
    // Only an apex the kernel did not prove largest (a bound too loose for the budget, e.g.
    // just above a bottom near 0, where a few ulps of slope span 2^50 doubles of time) may
    // have an own-causal double above it.
    TENTS_PROP_CHECK(sc, refuted <= result.apexes_not_proved_largest,
                     std::to_string(refuted) + " apexes have an own-causal double above them, " +
                         std::to_string(result.apexes_not_proved_largest) +
                         " were not proved largest");
    RC_CLASSIFY(result.apexes_not_proved_largest > 0, "kernel: some apex not proved largest");
    RC_CLASSIFY(refuted > 0, "an unproved apex could rise");
    RC_CLASSIFY(lowered > 0, "apex lowered");
    RC_CLASSIFY(unproved > 0, "replay out of budget");
    RC_CLASSIFY(!result.completed, "stuck");
  });
}

}  // namespace
}  // namespace tents::properties
