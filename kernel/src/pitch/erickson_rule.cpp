#include <stdexcept>

#include "element_reach.hpp"
#include "element_reach_rule.hpp"
#include "progress_rule.hpp"
#include "tents/number/rational.hpp"

namespace tents {

// Erickson, Guoy, Sullivan and Üngör (2005): at each T of p's star, tau'(p) <= max over the
// other vertices of tau + (1 - eps) h_T(p), eps in (0, 1/2].
std::unique_ptr<ProgressRule> make_erickson_rule(const SpaceMesh& mesh, std::span<const Cone> cones,
                                                 double eps) {
  if (!(eps > 0.0 && eps <= 0.5)) {
    throw std::invalid_argument("erickson: eps must lie in (0, 1/2]");
  }
  return make_element_reach_rule(mesh, erickson_reaches(mesh, cones, eps), ReachOver::highest, {});
}

}  // namespace tents
