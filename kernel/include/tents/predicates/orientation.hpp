#pragma once
// Orientation of a simplex: D+1 points in R^D (D = 1..4). In space-time the time
// coordinate is the LAST coordinate: (x_1, ..., x_n, t).
//
// Sign convention: +1 when det[p_1 - p_0; ...; p_D - p_0] (rows) is positive, i.e. the
// vertices in the given order span a positively oriented simplex; 0 when degenerate.

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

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

// The rows p_{i+1} - p_0 as filtered numbers scaled by exact powers of two: each column by
// its own (per_column) or all by one, the power that brings the largest magnitude to [1, 2)
// (scale_exponent); a column or matrix that is exactly zero stays zero. A determinant is
// multilinear in the columns and a form of degree d in the rows is homogeneous, so only
// positive powers of two multiply them: their signs are kept, and the filter evaluates them
// at any scale without overflow or underflow. The differences are rounded once (bounded by
// Filtered's subtraction), the scalings are exact or bounded (scaled()). nullopt when an
// input or a difference is not finite: the exact stages decide or reject those.
template <int Dim>
std::optional<Matrix<Filtered, Dim>> scaled_difference_rows(const SimplexPoints<Dim, double>& p,
                                                            bool per_column) {
  Matrix<Filtered, Dim> rows{};
  std::array<double, Dim> largest{};
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) {
      rows[i][j] = Filtered(p[i + 1][j]) - Filtered(p[0][j]);
      if (!std::isfinite(rows[i][j].value)) return std::nullopt;
      const int column = per_column ? j : 0;
      largest[column] = std::max(largest[column], std::fabs(rows[i][j].value));
    }
  }
  for (int j = 0; j < Dim; ++j) {
    const double m = largest[per_column ? j : 0];
    if (m == 0.0) continue;
    const double factor = power_of_two(-scale_exponent(m));
    for (int i = 0; i < Dim; ++i) rows[i][j] = scaled(rows[i][j], factor);
  }
  return rows;
}

// The exact sign of the orientation determinant. NaN or infinite coordinates throw
// std::domain_error (a non-finite filter value is never certain, and the exact stage
// refuses to convert them).
template <int Dim, class Input>
int orientation_sign(const SimplexPoints<Dim, Input>& p) {
  const auto formula = [&](auto tag) {
    using Number = typename decltype(tag)::type;
    return orientation_determinant<Number, Dim>(p);
  };
  if constexpr (std::is_same_v<Input, double>) {
    const auto rows = scaled_difference_rows<Dim>(p, true);
    return decide_sign<Input>(
        rows ? certain_sign(determinant<Filtered, Dim>(*rows)) : std::optional<int>{}, formula);
  } else {
    return decide_sign<Input>(formula);
  }
}

}  // namespace tents
