#include <vector>

#include "element_reach.hpp"
#include "element_reach_rule.hpp"
#include "progress_rule.hpp"

namespace tents {

// docs/progress-rules.md: the element-box rule, and the hybrid that boxes only the elements
// the paper's Lemma 1 does not cover.
std::unique_ptr<ProgressRule> make_box_rule(const SpaceMesh& mesh, std::span<const Cone> cones,
                                            bool hybrid) {
  std::vector<double> reaches = box_reaches(mesh, cones, hybrid);
  std::vector<double> rises = reaches;
  if (hybrid) {
    const std::vector<double> acute = acute_rises(mesh, cones);
    for (std::size_t i = 0; i < rises.size(); ++i) {
      if (rises[i] == kNoReach) rises[i] = acute[i];
    }
  }
  return make_element_reach_rule(mesh, std::move(reaches), ReachOver::lowest, std::move(rises));
}

}  // namespace tents
