#pragma once
// What the round driver (parallel_pitch.cpp) needs of the Pitcher beyond its public
// interface: the serial loop's step "pitch the heap's top" split into "pitch this base" on a
// copy of the front with its own scratch, and "record it" on the original.

#include <memory>
#include <optional>
#include <span>

#include "indexed_heap.hpp"
#include "tents/mesh/space_mesh.hpp"
#include "tents/pitch/pitcher.hpp"
#include "tents/predicates/cone.hpp"

namespace tents {

class RoundPitcher : public Pitcher {
 public:
  // v waits in the candidates' heap: a legal base that was neither found stuck nor set aside
  // since its neighbourhood last changed. propose() always takes the lowest candidate.
  virtual bool candidate(int v) const = 0;
  // The candidates' heap (rounds_match_serial(): there is no other) and the front's times,
  // for the round driver's readiness checks without a call per vertex; both live as long
  // as the pitcher and change only in commit and set_aside.
  virtual const IndexedHeap& candidates() const = 0;
  virtual std::span<const double> front_times() const = 0;
  // The candidate propose() looks at first, or -1 when there is none.
  virtual int lowest_candidate() const = 0;
  // What propose() makes of `base` when it is the heap's top, without touching the heap:
  // nullopt when the base is not legal or no apex above it is causal (propose() then drops
  // it from the candidates, as set_aside does).
  virtual std::optional<TentProposal> propose_at(int base) = 0;
  // Records a tent as commit() does, without its check that the tent is causal at
  // `apex_cone`: the caller has confirmed that (satisfies, exact) on a copy whose front is
  // this pitcher's as far as the tent's star reaches. The staleness checks remain.
  virtual void commit_confirmed(const TentProposal& tent, const Cone& apex_cone) = 0;
  // A copy of the front and its constructions with its own scratch, for another thread: it
  // may propose, search and check (never commit); follow() keeps it up to date.
  virtual std::unique_ptr<RoundPitcher> worker_copy() const = 0;
  // On a worker copy: the original committed a tent at `base` up to `apex` with `cone`.
  virtual void follow(int base, double apex, const Cone& cone) = 0;
  // Whether "pitch every candidate below all its neighbours at once" gives the serial tents
  // (parallel_pitch.hpp states the argument): lowest-node with no rule or a rule whose
  // ceiling reads only the base's star and which never makes a base wait.
  virtual bool rounds_match_serial() const = 0;
};

std::unique_ptr<RoundPitcher> make_round_pitcher(const SpaceMesh& mesh,
                                                 std::span<const double> initial_times,
                                                 std::span<const Cone> initial_cones,
                                                 const PitchOptions& options, TentSink& sink,
                                                 std::span<const Cone> rule_cones = {});

}  // namespace tents
