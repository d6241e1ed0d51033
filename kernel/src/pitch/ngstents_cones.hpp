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
#include "tents/mesh/space_mesh.hpp"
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

template <int Dim>
using Gradients = std::array<std::array<Rational, Dim>, Dim + 1>;

// The barycentric gradients of element e, exactly: with rows r_i = x_i - x_0, grad(phi_i)
// for i >= 1 is column i - 1 of adj(R) / det(R), and grad(phi_0) = -(their sum).
template <int Dim>
Gradients<Dim> barycentric_gradients(const SpaceMesh& mesh, int e) {
  const auto ids = mesh.simplex(e);
  Matrix<Rational, Dim> rows{};
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) {
      rows[i][j] = to_rational(mesh.point(ids[i + 1])[j]) - to_rational(mesh.point(ids[0])[j]);
    }
  }
  const Rational det = determinant<Rational, Dim>(rows);
  const auto adj = adjugate<Rational, Dim>(rows);
  Gradients<Dim> g{};
  for (int j = 0; j < Dim; ++j) g[0][j] = 0;
  for (int i = 1; i <= Dim; ++i) {
    for (int j = 0; j < Dim; ++j) {
      g[i][j] = adj[j][i - 1] / det;
      g[0][j] -= g[i][j];
    }
  }
  return g;
}

template <int Dim>
Rational dot(const std::array<Rational, Dim>& a, const std::array<Rational, Dim>& b) {
  Rational sum = 0;
  for (int j = 0; j < Dim; ++j) sum += a[j] * b[j];
  return sum;
}

inline Rational squared_distance(std::span<const double> a, std::span<const double> b) {
  Rational sum = 0;
  for (std::size_t j = 0; j < a.size(); ++j) {
    const Rational d = to_rational(a[j]) - to_rational(b[j]);
    sum += d * d;
  }
  return sum;
}

}  // namespace tents::ngstents
