#include <stdexcept>

#include "progress_rule.hpp"

namespace tents {

std::unique_ptr<ProgressRule> make_box_rule(const SpaceMesh&, std::span<const Cone>, bool) {
  throw std::logic_error("the box rule is not built yet");
}

}  // namespace tents
