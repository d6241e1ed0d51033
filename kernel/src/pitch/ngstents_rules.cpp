#include <stdexcept>

#include "progress_rule.hpp"

namespace tents {

std::unique_ptr<ProgressRule> make_ngstents_edge_rule(const SpaceMesh&, std::span<const Cone>) {
  throw std::logic_error("the ngstents-edge rule is not built yet");
}

std::unique_ptr<ProgressRule> make_ngstents_vol_rule(const SpaceMesh&, std::span<const Cone>) {
  throw std::logic_error("the ngstents-vol rule is not built yet");
}

}  // namespace tents
