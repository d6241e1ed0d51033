#pragma once
// A progress rule of the form "p rises at most reach(p, T) above the other vertices of each
// T of its star": over them by their lowest (the box rule) or their highest (Erickson et
// al.).

#include <memory>
#include <vector>

#include "element_reach.hpp"
#include "progress_rule.hpp"

namespace tents {

enum class ReachOver { lowest, highest };

// reaches: element_reach.hpp's, one per element vertex. with_bound: the rule proves the
// tent bound of docs/progress-rules.md (the box rule with every element boxed).
std::unique_ptr<ProgressRule> make_element_reach_rule(const SpaceMesh& mesh,
                                                      std::vector<double> reaches, ReachOver over,
                                                      bool with_bound);

}  // namespace tents
