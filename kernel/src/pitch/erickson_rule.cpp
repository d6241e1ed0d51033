#include <stdexcept>

#include "progress_rule.hpp"

namespace tents {

std::unique_ptr<ProgressRule> make_erickson_rule(const SpaceMesh&, std::span<const Cone>, double) {
  throw std::logic_error("the erickson rule is not built yet");
}

}  // namespace tents
