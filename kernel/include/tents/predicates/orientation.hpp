#pragma once
// Orientation of a simplex: D+1 points in R^D (D = 1..4). In space-time the time
// coordinate is the LAST coordinate: (x_1, ..., x_n, t).
//
// Sign convention: +1 when det[p_1 - p_0; ...; p_D - p_0] (rows) is positive, i.e. the
// vertices in the given order span a positively oriented simplex; 0 when degenerate.

#include <array>

#include "tents/predicates/linear_algebra.hpp"
#include "tents/predicates/number_traits.hpp"

namespace tents {

template <int Dim, class Input>
using SimplexPoints = std::array<std::array<Input, Dim>, Dim + 1>;

template <class Number, int Dim, class Input>
Number orientation_determinant(const SimplexPoints<Dim, Input>& p) {
  Matrix<Number, Dim> rows{};
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) {
      rows[i][j] = as_number<Number>(p[i + 1][j]) - as_number<Number>(p[0][j]);
    }
  }
  return determinant<Number, Dim>(rows);
}

// The exact sign of the orientation determinant. NaN or infinite coordinates throw
// std::domain_error (a non-finite filter value is never certain, and the exact stage
// refuses to convert them).
template <int Dim, class Input>
int orientation_sign(const SimplexPoints<Dim, Input>& p) {
  return decide_sign<Input>([&](auto tag) {
    using Number = typename decltype(tag)::type;
    return orientation_determinant<Number, Dim>(p);
  });
}

}  // namespace tents
