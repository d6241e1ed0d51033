#include "apex_for_own_cone.hpp"

#include <cmath>
#include <vector>

#include "largest_true_double.hpp"

namespace tents {

namespace {

// A run of doubles by their ordered keys, lo <= hi.
struct KeyRange {
  OrderedKey lo;
  OrderedKey hi;
};

class OwnConeSearch {
 public:
  OwnConeSearch(Pitcher& pitcher, const SpaceMesh& mesh, const ConeField& field,
                const TentProposal& proposal)
      : pitcher_(pitcher), mesh_(mesh), field_(field), proposal_(proposal) {}

  OwnConeApex run() {
    const double top = proposal_.apex;
    const Cone at_top = own_cone(top);
    if (pitcher_.satisfies(proposal_, at_top)) return accept(top, at_top, true);
    const OrderedKey lo = ordered_key(proposal_.bottom) + 1;
    const OrderedKey hi = ordered_key(top) - 1;
    if (lo > hi) return none(true);
    return branch_and_bound({lo, hi});
  }

 private:
  Cone own_cone(double t) const {
    Cone cone = field_.at(proposal_.base, mesh_.point(proposal_.base), t);
    validate_cone(cone, mesh_.dimension());
    return cone;
  }

  TentProposal with_apex(double t) const {
    TentProposal tent = proposal_;
    tent.apex = t;
    tent.capped = proposal_.capped && t == proposal_.apex;
    if (t != proposal_.apex) tent.adjustments = proposal_.adjustments + 1;
    return tent;
  }

  bool own_causal(double t) const { return pitcher_.satisfies(with_apex(t), own_cone(t)); }

  OwnConeApex accept(double t, const Cone& cone, bool proved) const {
    return {with_apex(t), cone, proved};
  }
  static OwnConeApex none(bool proved) { return {std::nullopt, Cone{}, proved}; }

  // A local top in [lo, hi]: own-causal with the next double up not (the double above hi
  // is known not to be). Starts at Fig. 5's fixed-point step: the highest time causal at
  // the cone found at hi.
  std::optional<double> local_top(KeyRange range) {
    const double low = from_ordered_key(range.lo);
    const double high = from_ordered_key(range.hi);
    const auto hint = pitcher_.highest_causal_apex(proposal_.base, low, high, own_cone(high));
    return largest_true_double([&](double t) { return own_causal(t); }, low, high,
                               hint ? *hint : NAN);
  }

  OwnConeApex weaker(KeyRange below_pruned, const std::optional<double>& candidate) {
    if (candidate) return accept(*candidate, own_cone(*candidate), false);
    if (const auto found = local_top(below_pruned)) {
      return accept(*found, own_cone(*found), false);
    }
    return none(false);
  }

  static void push_halves(std::vector<KeyRange>& stack, KeyRange range) {
    if (range.lo == range.hi) {
      stack.push_back(range);
      return;
    }
    const OrderedKey mid = middle_key(range.lo, range.hi);
    stack.push_back({range.lo, mid});  // popped after the upper half
    stack.push_back({mid + 1, range.hi});
  }

  // The stack holds disjoint ranges, the highest on top; every double above the top range
  // (up to the proposal) is known not to be own-causal.
  OwnConeApex branch_and_bound(KeyRange whole) {
    std::vector<KeyRange> stack{whole};
    std::optional<double> candidate;  // own-causal, below every range on the stack
    bool searched_local = false;
    for (int step = 0; !stack.empty(); ++step) {
      const KeyRange range = stack.back();
      if (candidate && range.hi < ordered_key(*candidate)) break;  // all above it pruned
      if (step >= kMaxBoundSteps) return weaker({whole.lo, range.hi}, candidate);
      stack.pop_back();
      const double a = from_ordered_key(range.lo);
      const double b = from_ordered_key(range.hi);
      std::optional<Cone> bound =
          field_.loosest_cone(proposal_.base, mesh_.point(proposal_.base), a, b);
      if (!bound) return weaker({whole.lo, range.hi}, candidate);
      validate_cone(*bound, mesh_.dimension());
      const std::optional<double> h = pitcher_.highest_causal_apex(proposal_.base, a, b, *bound);
      if (!h || *h < a) continue;  // nothing in [a, b] is causal at the bound
      const Cone at_h = own_cone(*h);
      // (The pitcher knows h causal at the bound: an own cone equal to it costs no check.)
      if (pitcher_.satisfies(with_apex(*h), at_h)) return accept(*h, at_h, true);
      const OrderedKey hk = ordered_key(*h);
      if (hk == range.lo) continue;
      KeyRange rest{range.lo, hk - 1};
      if (!candidate && !searched_local) {
        // A candidate early keeps the proof to the doubles above it.
        searched_local = true;
        candidate = local_top(rest);
        if (candidate) {
          const OrderedKey ck = ordered_key(*candidate);
          if (ck == rest.hi) break;
          rest.lo = ck + 1;
        }
      }
      push_halves(stack, rest);
    }
    if (candidate) return accept(*candidate, own_cone(*candidate), true);
    return none(true);
  }

  Pitcher& pitcher_;
  const SpaceMesh& mesh_;
  const ConeField& field_;
  const TentProposal& proposal_;
};

}  // namespace

OwnConeApex apex_for_own_cone(Pitcher& pitcher, const SpaceMesh& mesh, const ConeField& field,
                              const TentProposal& proposal) {
  return OwnConeSearch(pitcher, mesh, field, proposal).run();
}

}  // namespace tents
