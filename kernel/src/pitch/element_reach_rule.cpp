#include "element_reach_rule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tents {

namespace {

class ElementReachRule final : public ProgressRule {
 public:
  ElementReachRule(const SpaceMesh& mesh, std::vector<double> reaches, ReachOver over,
                   std::vector<double> rises)
      : mesh_(mesh), reach_(std::move(reaches)), over_(over), rise_(std::move(rises)) {}

  double ceiling(int p, const FrontView& front) const override {
    double ceiling = front.end_time;
    const int corners = mesh_.dimension() + 1;
    for (const int element : mesh_.star(p)) {
      const auto ids = mesh_.simplex(element);
      double others = over_ == ReachOver::lowest ? HUGE_VAL : -HUGE_VAL;
      double reach = kNoReach;
      for (int i = 0; i < corners; ++i) {
        if (ids[i] == p) {
          reach = reach_[static_cast<std::size_t>(element) * corners + i];
        } else {
          others = over_ == ReachOver::lowest ? std::min(others, front.time[ids[i]])
                                              : std::max(others, front.time[ids[i]]);
        }
      }
      if (reach == kNoReach) continue;
      ceiling = std::min(ceiling, add_rounded_down(others, reach));
    }
    return std::max(ceiling, front.time[p]);
  }

  // docs/progress-rules.md, "The tent bound": a legal base v below T rises to at least
  // min(T, rd(tau(v) + delta_v)), delta_v the smallest rise of v over its star, hence by at least
  // delta_v - u (u one ulp at the largest time the front can reach), so v carries at most
  // ceil((T - tau_0(v)) / (delta_v - u)) tents. Only when the initial front keeps the box
  // invariant (every tau(x) <= tau(y) + kappa_{x,T}) and every delta_v exceeds u.
  std::optional<double> tent_bound(const FrontView& initial) const override {
    if (rise_.empty()) return std::nullopt;
    const int corners = mesh_.dimension() + 1;
    for (int s = 0; s < mesh_.simplex_count(); ++s) {
      const auto ids = mesh_.simplex(s);
      for (int i = 0; i < corners; ++i) {
        for (int j = 0; j < corners; ++j) {
          const double kappa = reach_[static_cast<std::size_t>(s) * corners + i];
          if (i != j && kappa != kNoReach &&
              initial.time[ids[i]] > add_rounded_down(initial.time[ids[j]], kappa)) {
            return std::nullopt;
          }
        }
      }
    }
    double lowest = initial.end_time;
    for (int v = 0; v < mesh_.vertex_count(); ++v) {
      if (mesh_.active(v)) lowest = std::min(lowest, initial.time[v]);
    }
    double total = 0.0;
    for (int v = 0; v < mesh_.vertex_count(); ++v) {
      if (!mesh_.active(v) || initial.time[v] >= initial.end_time) continue;
      double delta = HUGE_VAL;
      for (const int element : mesh_.star(v)) {
        const auto ids = mesh_.simplex(element);
        for (int i = 0; i < corners; ++i) {
          if (ids[i] == v) {
            delta = std::min(delta, rise_[static_cast<std::size_t>(element) * corners + i]);
          }
        }
      }
      const double top = std::max(std::fabs(lowest), std::fabs(initial.end_time) + delta);
      const double ulp = std::nextafter(top, HUGE_VAL) - top;
      const double rise = std::nextafter(delta - ulp, 0.0);  // rounded down, and then some
      if (!(rise > 0.0) || !std::isfinite(ulp)) return std::nullopt;
      const double span = std::nextafter(initial.end_time - initial.time[v], HUGE_VAL);
      total += std::ceil(std::nextafter(span / rise, HUGE_VAL));
    }
    return total;
  }

 private:
  const SpaceMesh& mesh_;
  std::vector<double> reach_;
  ReachOver over_;
  std::vector<double> rise_;
};

}  // namespace

std::unique_ptr<ProgressRule> make_element_reach_rule(const SpaceMesh& mesh,
                                                      std::vector<double> reaches, ReachOver over,
                                                      std::vector<double> rises) {
  return std::make_unique<ElementReachRule>(mesh, std::move(reaches), over, std::move(rises));
}

}  // namespace tents
