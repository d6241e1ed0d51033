#pragma once
// The cones an ngstents rule works with at an element or an edge: ngstents takes the
// largest wave speed there (cmax per element, or per edge over its elements); with one cone
// per vertex that is the set of the distinct cones of the vertices involved, each of which
// bounds the rise on its own (the rule takes the least of the bounds). Among isotropic
// cones only the strictest (the largest speed / slope) can be the least, so only it is kept.

#include <array>
#include <span>
#include <vector>

#include "distinct_cones.hpp"
#include "tents/number/rational.hpp"
#include "tents/predicates/cone.hpp"
#include "tents/predicates/linear_algebra.hpp"

namespace tents::ngstents {

// speed_a / slope_a > speed_b / slope_b, exactly (both positive).
inline bool faster(const Cone& a, const Cone& b) {
  return to_rational(a.speed) * to_rational(b.slope) > to_rational(b.speed) * to_rational(a.slope);
}

// Appends `cone` to `cones` unless it adds no constraint to those there.
inline void add_constraint(std::vector<Cone>& cones, const Cone& cone) {
  for (Cone& c : cones) {
    if (same_cone(c, cone)) return;
    if (c.isotropic && cone.isotropic) {
      if (faster(cone, c)) c = cone;
      return;
    }
  }
  cones.push_back(cone);
}

// The leading Dim x Dim block of the cone's metric, exactly (identity when isotropic).
template <int Dim>
Matrix<Rational, Dim> metric_block(const Cone& cone) {
  Matrix<Rational, Dim> m{};
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) {
      m[i][j] =
          cone.isotropic ? Rational(i == j ? 1 : 0) : to_rational(cone.metric[packed_index(i, j)]);
    }
  }
  return m;
}

}  // namespace tents::ngstents
