#pragma once
// The interface between the pitcher and a progress rule (tents/pitch/progress_mode.hpp): a
// rule only ever lowers the apex the pitcher would otherwise take (the largest causal
// double); the pitcher confirms every apex exactly, whatever the rule says.

#include <memory>
#include <optional>
#include <span>

#include "tents/mesh/space_mesh.hpp"
#include "tents/pitch/pitcher.hpp"
#include "tents/predicates/cone.hpp"

namespace tents {

// The front as the pitcher holds it: one time and one cone per space vertex.
struct FrontView {
  const SpaceMesh& mesh;
  std::span<const double> time;
  std::span<const Cone> cone;
  double end_time = 0.0;
};

class ProgressRule {
 public:
  virtual ~ProgressRule() = default;
  // The largest double the legal base p may reach on this front, decided exactly: at most
  // front.end_time, and at least front.time[p].
  virtual double ceiling(int p, const FrontView& front) const = 0;
  // ngstents' readiness: a base that is not ready waits while some other legal base is
  // ready (apex: the pitcher's guess of p's apex, a construction).
  virtual bool ready(int p, double apex, const FrontView& front) const {
    (void)p, (void)apex, (void)front;
    return true;
  }
  // A proved upper bound on the number of tents from this (initial) front to end_time,
  // when the rule has one.
  virtual std::optional<double> tent_bound(const FrontView& initial) const {
    (void)initial;
    return std::nullopt;
  }
};

// nullptr for ProgressMode::paper. rule_cones: one per vertex, each at least as strict as
// every cone the vertex carries in the slab (the rules that fix a box or a height up front
// are computed from them).
std::unique_ptr<ProgressRule> make_progress_rule(const SpaceMesh& mesh,
                                                 std::span<const Cone> rule_cones,
                                                 const PitchOptions& options);

std::unique_ptr<ProgressRule> make_box_rule(const SpaceMesh& mesh, std::span<const Cone> cones,
                                            bool hybrid);
std::unique_ptr<ProgressRule> make_erickson_rule(const SpaceMesh& mesh, std::span<const Cone> cones,
                                                 double eps);
std::unique_ptr<ProgressRule> make_ngstents_edge_rule(const SpaceMesh& mesh,
                                                      std::span<const Cone> cones);
std::unique_ptr<ProgressRule> make_ngstents_vol_rule(const SpaceMesh& mesh,
                                                     std::span<const Cone> cones);

}  // namespace tents
