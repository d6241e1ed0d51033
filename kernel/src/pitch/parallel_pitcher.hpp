#pragma once
// What the round driver (parallel_pitch.cpp) needs of the Pitcher beyond its public
// interface: the serial loop's step "pitch the heap's top" split into "pitch this base" on a
// copy of the front with its own scratch, and "record it" on the original.

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "tents/mesh/space_mesh.hpp"
#include "tents/pitch/pitcher.hpp"
#include "tents/predicates/cone.hpp"

namespace tents {

// What recording a tent works out from its star alone (the tents below it, its level, its
// simplices), worked out by the thread that pitched it so that the recording thread only
// numbers it and updates the front. The tent's top vertex is numbered when it is recorded:
// until then its simplices name it kPlannedTop.
struct PlannedRecord {
  static constexpr long kPlannedTop = -2;
  long level = 0;
  int groups = 1;  // 2: a 1D tent split along its neighbours' diagonal
  std::vector<long> dependencies;
  std::vector<long> simplices;
};

// A recorded tent as a worker copy follows it: the front's new time and cone at the base,
// and what plan_record reads there (the top vertex's id, the tent's id and level).
struct FollowedTent {
  int base = -1;
  double apex = 0.0;
  Cone cone;
  long top_vertex = -1;
  long tent = -1;
  long level = 0;
};

class RoundPitcher : public Pitcher {
 public:
  // v waits in the candidates' heap: a legal base that was neither found stuck nor set aside
  // since its neighbourhood last changed. propose() always takes the lowest candidate.
  virtual bool candidate(int v) const = 0;
  // From now on the candidates' order is worked out only when lowest_candidate() or
  // propose() asks for it (the heap's updates coalesced). Returns, per vertex, 1 when it is
  // a candidate in the candidates' heap (rounds_match_serial(): there is no other), for the
  // round driver's readiness checks without a call per vertex; it and front_times() live
  // as long as the pitcher and change only in commit_planned, commit and set_aside.
  virtual std::span<const unsigned char> defer_ordering() = 0;
  virtual std::span<const double> front_times() const = 0;
  // After defer_ordering: from now on commit_planned leaves re-keying the tent's base and
  // its neighbours to the caller, who calls refresh_vertex for each of them before reading
  // candidacy again, possibly on several threads at once (each vertex on one of them, while
  // nothing else changes the pitcher), and then adopt_listed, on this pitcher's thread,
  // with what each call listed.
  virtual void defer_refresh() = 0;
  virtual void refresh_vertex(int v, std::vector<int>& listed) = 0;
  virtual void adopt_listed(std::span<const int> listed) = 0;
  // The candidate propose() looks at first, or -1 when there is none.
  virtual int lowest_candidate() = 0;
  // What propose() makes of `base` when it is the heap's top, without touching the heap:
  // nullopt when the base is not legal or no apex above it is causal (propose() then drops
  // it from the candidates, as set_aside does).
  virtual std::optional<TentProposal> propose_at(int base) = 0;
  // What commit() would record for `tent` beyond its numbering, from the star alone: on a
  // copy whose front is this pitcher's as far as the tent's star reaches.
  virtual void plan_record(const TentProposal& tent, PlannedRecord& plan) const = 0;
  // Records a tent as commit() does, without its check that the tent is causal at
  // `apex_cone` and with `plan` (plan_record's, whose top is numbered here): the caller has
  // confirmed (satisfies, exact) and planned on a copy whose front is this pitcher's as far
  // as the tent's star reaches. The staleness checks remain. Returns what a copy follows.
  virtual FollowedTent commit_planned(const TentProposal& tent, const Cone& apex_cone,
                                      PlannedRecord& plan) = 0;
  // A copy of the front and its constructions with its own scratch, for another thread: it
  // may propose, search, check and plan (never commit); follow() keeps it up to date.
  virtual std::unique_ptr<RoundPitcher> worker_copy() const = 0;
  // On a worker copy: the original committed `tent` (commit_planned's answer).
  virtual void follow(const FollowedTent& tent) = 0;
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
