#include "element_reach.hpp"
#include "element_reach_rule.hpp"
#include "progress_rule.hpp"

namespace tents {

// docs/progress-rules.md: the element-box rule, and the hybrid that boxes only the elements
// the paper's Lemma 1 does not cover.
std::unique_ptr<ProgressRule> make_box_rule(const SpaceMesh& mesh, std::span<const Cone> cones,
                                            bool hybrid) {
  return make_element_reach_rule(mesh, box_reaches(mesh, cones, hybrid), ReachOver::lowest,
                                 !hybrid);
}

}  // namespace tents
