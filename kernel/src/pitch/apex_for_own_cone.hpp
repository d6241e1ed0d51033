#pragma once
// The apex of a tent whose cone is known only once the apex is (Fig. 5's "adjust the
// element(s) if necessary"): the cone at (x_p, t) comes from the field at t itself.

#include <optional>

#include "tents/field/cone_field.hpp"
#include "tents/mesh/space_mesh.hpp"
#include "tents/pitch/pitcher.hpp"

namespace tents {

struct OwnConeApex {
  // The tent with its apex in (bottom, proposal], causal at its own cone; nullopt when none
  // was found (then, if `proved`, none exists).
  std::optional<TentProposal> tent;
  Cone cone;  // the field's cone at the apex (validated)
  // True: the answer is exact in the strong sense below; false: only the weaker guarantee.
  bool proved = false;
};

// Say t is own-causal when every new face of the tent at the proposal's base, with apex
// (x_p, t), is causal at the neighbours' cones and at field.at(p, x_p, t).
//
// Contract. `proposal` is the pitcher's proposal for a legal base (its apex u is the largest
// double causal at the neighbours' cones, at most T).
//  - proved: the tent's apex is the LARGEST own-causal double in (bottom, u]; without a
//    tent, no double there is own-causal. The proof is a branch-and-bound over intervals of
//    doubles, highest first: for [a, b] with L = field.loosest_cone(p, x_p, a, b) (at least
//    as loose as every own cone there) the times causal at L form an interval
//    (apex_guess.hpp), so if h is the highest time in [a, b] causal at L, nothing in (h, b]
//    is own-causal; h is then decided at its own cone exactly, and [a, h) split in two.
//  - not proved (the field gives no bound, or the bound is so loose that the proof would
//    take more than kMaxBoundSteps intervals): the apex t is own-causal and the next
//    double up is not (or t = u): a local top. The search for it starts at Fig. 5's fixed
//    point step (the highest time causal at the cone found at the top of the range).
// Every own-causal decision is the exact predicate's; the field is evaluated only at
// doubles in (bottom, u]. A cone the field hands out is validated (FieldError otherwise).
//
// Cost: a field whose cone at u admits u costs one exact check (a constant field: none
// beyond the proposal's own, by the pitcher's fast paths); a time-independent field (its
// bound on any interval is its cone) costs one search and no further check.
OwnConeApex apex_for_own_cone(Pitcher& pitcher, const SpaceMesh& mesh, const ConeField& field,
                              const TentProposal& proposal);

// An upper bound on the intervals the proof visits per tent. The proof decides one by one
// the doubles just above the answer that the bound's slack (a few ulps of the slope, for a
// bound that is tight on short intervals) leaves causal at the bound: slack / (the rate at
// which the faces outgrow the cone) doubles, typically tens to a few hundred, plus a few
// intervals per level of the 64-level key bisection. Beyond this the bound is too loose to
// prove anything in time and the weaker guarantee is taken.
inline constexpr int kMaxBoundSteps = 1024;

}  // namespace tents
