#pragma once
// The distinct cones of one face, gathered in a fixed-size array (no allocation in the
// pitcher's innermost loop): equal cones give equal margins, so each is decided once.

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "tents/predicates/cone.hpp"

namespace tents {

inline bool same_cone(const Cone& a, const Cone& b) {
  if (a.speed != b.speed || a.slope != b.slope || a.isotropic != b.isotropic) return false;
  for (std::size_t i = 0; i < a.metric.size() && !a.isotropic; ++i) {
    if (a.metric[i] != b.metric[i]) return false;
  }
  return true;
}

// Appends `cone` to cones[0, count) unless an equal one is there. A cone that does not fit
// would be a constraint nobody checks, and the face would be declared causal without it (a
// wrong answer): it throws std::length_error instead, leaving the set as it was.
template <std::size_t Capacity>
void add_distinct(std::array<Cone, Capacity>& cones, int& count, const Cone& cone) {
  for (int i = 0; i < count; ++i) {
    if (same_cone(cones[i], cone)) return;
  }
  if (count >= static_cast<int>(Capacity)) {
    throw std::length_error("add_distinct: more than " + std::to_string(Capacity) +
                            " distinct cones on one face");
  }
  cones[count++] = cone;
}

}  // namespace tents
