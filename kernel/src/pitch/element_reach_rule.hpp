#pragma once
// A progress rule of the form "p rises at most reach(p, T) above the other vertices of each
// T of its star": over them by their lowest (the box rule) or their highest (Erickson et
// al.).

#include <memory>
#include <optional>
#include <vector>

#include "element_reach.hpp"
#include "progress_rule.hpp"

namespace tents {

enum class ReachOver { lowest, highest };

// reaches: element_reach.hpp's, one per element vertex. rises: when the rule proves
// progress, per element vertex a proved lower bound of how far a legal base rises on that
// element (docs/progress-rules.md, "The tent bound"); empty otherwise.
std::unique_ptr<ProgressRule> make_element_reach_rule(const SpaceMesh& mesh,
                                                      std::vector<double> reaches, ReachOver over,
                                                      std::vector<double> rises);

}  // namespace tents
