#pragma once
// Acuteness of a space simplex (Dim + 1 points in R^Dim, Dim = 1..3): every dihedral angle
// strictly below 90 degrees.
//
// With E the matrix of rows (x_k - x_0), the barycentric gradients are grad(lambda_k) =
// column k of adj(E) / det(E) for k >= 1 and grad(lambda_0) = -sum of the others. The
// dihedral angle between the facets opposite i and j is acute iff
// grad(lambda_i) . grad(lambda_j) < 0; the common factor 1/det(E)^2 is positive, so the
// sign is that of the dot product of adjugate columns: decided exactly. A segment is acute.

#include <array>

#include "tents/predicates/linear_algebra.hpp"
#include "tents/predicates/number_traits.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents {

// The gradients times det(E), from the rows of E.
template <class Number, int Dim>
std::array<std::array<Number, Dim>, Dim + 1> barycentric_gradients_from_rows(
    const Matrix<Number, Dim>& rows) {
  const Matrix<Number, Dim> adj = adjugate<Number, Dim>(rows);
  std::array<std::array<Number, Dim>, Dim + 1> gradients{};
  for (int j = 0; j < Dim; ++j) {
    Number sum = adj[j][0];
    for (int k = 0; k < Dim; ++k) {
      gradients[k + 1][j] = adj[j][k];
      if (k > 0) sum += adj[j][k];
    }
    gradients[0][j] = -sum;
  }
  return gradients;
}

template <class Number, int Dim, class Input>
std::array<std::array<Number, Dim>, Dim + 1> scaled_barycentric_gradients(
    const SimplexPoints<Dim, Input>& p) {
  Matrix<Number, Dim> rows{};
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) {
      rows[i][j] = as_number<Number>(p[i + 1][j]) - as_number<Number>(p[0][j]);
    }
  }
  return barycentric_gradients_from_rows<Number, Dim>(rows);
}

template <class Number, int Dim>
Number gradient_dot(const std::array<std::array<Number, Dim>, Dim + 1>& g, int i, int j) {
  Number dot = g[i][0] * g[j][0];
  for (int k = 1; k < Dim; ++k) dot += g[i][k] * g[j][k];
  return dot;
}

// Sign of grad(lambda_i) . grad(lambda_j) (times det^2): negative iff the dihedral angle
// between the facets opposite vertices i and j is acute, zero iff it is right.
template <int Dim, class Input>
int dihedral_cosine_sign(const SimplexPoints<Dim, Input>& p, int i, int j) {
  // cos(angle) = -grad_i . grad_j / (|grad_i| |grad_j|): return the sign of the cosine.
  const auto formula = [&](auto tag) {
    using Number = typename decltype(tag)::type;
    return gradient_dot<Number, Dim>(scaled_barycentric_gradients<Number, Dim>(p), i, j);
  };
  if constexpr (std::is_same_v<Input, double>) {
    // The dot product is a form of degree 2 (Dim - 1) in the rows: filtered on rows scaled
    // by one power of two (orientation.hpp), it keeps its sign at any scale.
    const auto rows = scaled_difference_rows<Dim>(p, false);
    const std::optional<int> quick =
        rows ? certain_sign(gradient_dot<Filtered, Dim>(
                   barycentric_gradients_from_rows<Filtered, Dim>(*rows), i, j))
             : std::optional<int>{};
    return -decide_sign<Input>(quick, formula);
  } else {
    return -decide_sign<Input>(formula);
  }
}

// True iff the simplex is non-degenerate and every dihedral angle is strictly acute.
// NaN or infinite coordinates throw std::domain_error (from orientation_sign).
template <int Dim, class Input>
bool is_acute(const SimplexPoints<Dim, Input>& p) {
  if (orientation_sign<Dim>(p) == 0) return false;
  for (int i = 0; i <= Dim; ++i) {
    for (int j = i + 1; j <= Dim; ++j) {
      if (Dim > 1 && dihedral_cosine_sign<Dim>(p, i, j) <= 0) return false;
    }
  }
  return true;
}

}  // namespace tents
