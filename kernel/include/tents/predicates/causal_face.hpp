#pragma once
// Causality of a space-time face: Dim+1 vertices (y_i in R^Dim, time t_i).
//
// With Dm the Dim x Dim matrix of rows (y_i - y_0) and b_i = t_i - t_0, the face's time
// function has gradient g = adj(Dm) b / det(Dm). For a cone {speed, slope, M} define
//
//     margin = slope^2 * det(Dm)^2 - speed^2 * w^T M w,   w = adj(Dm) b.
//
// Sign convention: the face is causal at that cone iff det(Dm) != 0 and margin >= 0
// (margin == 0: exactly on the cone). A face is causal when it is causal at the cone of
// EVERY one of its vertices. No division, no square root: every decision is exact.

#include <cmath>
#include <array>
#include <span>

#include "tents/predicates/cone.hpp"
#include "tents/predicates/linear_algebra.hpp"
#include "tents/predicates/number_traits.hpp"

namespace tents {

template <int Dim, class Input>
struct FaceCoordinates {
  std::array<std::array<Input, Dim>, Dim + 1> space;  // projected vertices y_i
  std::array<Input, Dim + 1> time;                    // t_i
};

template <class Number, int Dim>
struct FaceGradient {
  Number det;                 // det(Dm): zero iff the projection is degenerate
  std::array<Number, Dim> w;  // adj(Dm) b = det(Dm) * g
};

template <class Number, int Dim, class Input>
FaceGradient<Number, Dim> face_gradient(const FaceCoordinates<Dim, Input>& face) {
  Matrix<Number, Dim> rows{};
  std::array<Number, Dim> rise{};
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) {
      rows[i][j] = as_number<Number>(face.space[i + 1][j]) - as_number<Number>(face.space[0][j]);
    }
    rise[i] = as_number<Number>(face.time[i + 1]) - as_number<Number>(face.time[0]);
  }
  FaceGradient<Number, Dim> out{determinant<Number, Dim>(rows), {}};
  const Matrix<Number, Dim> adj = adjugate<Number, Dim>(rows);
  for (int i = 0; i < Dim; ++i) {
    Number sum = adj[i][0] * rise[0];
    for (int j = 1; j < Dim; ++j) sum += adj[i][j] * rise[j];
    out.w[i] = sum;
  }
  return out;
}

template <class Number, int Dim, class Scalar>
Number cone_margin(const FaceGradient<Number, Dim>& gradient, const BasicCone<Scalar>& cone) {
  Number quadratic = gradient.w[0] * gradient.w[0];
  if (cone.isotropic) {
    for (int i = 1; i < Dim; ++i) quadratic += gradient.w[i] * gradient.w[i];
  } else {
    quadratic = quadratic * as_number<Number>(cone.metric[0]);
    for (int j = 1; j < Dim; ++j) {
      quadratic +=
          gradient.w[j] * gradient.w[j] * as_number<Number>(cone.metric[packed_index(j, j)]);
      for (int i = 0; i < j; ++i) {
        const Number cross =
            gradient.w[i] * gradient.w[j] * as_number<Number>(cone.metric[packed_index(i, j)]);
        quadratic += cross + cross;
      }
    }
  }
  const Number speed = as_number<Number>(cone.speed);
  const Number slope = as_number<Number>(cone.slope);
  return slope * slope * gradient.det * gradient.det - speed * speed * quadratic;
}

// True iff the face is causal at every cone in `cones` (and its projection is not
// degenerate). Filter first; a face whose filter is unsure is redone exactly once.
// NaN or infinite coordinates throw std::domain_error; they are never decided.
template <int Dim, class Input, class Scalar>
bool face_is_causal(const FaceCoordinates<Dim, Input>& face,
                    std::span<const BasicCone<Scalar>> cones) {
  if constexpr (std::is_same_v<Input, double> && std::is_same_v<Scalar, double>) {
    const FaceGradient<Filtered, Dim> quick = face_gradient<Filtered, Dim>(face);
    // A non-finite gradient (a NaN or infinite time, or overflow) goes to the exact stages,
    // which decide overflow correctly and reject NaN and infinity (std::domain_error)
    // instead of letting a degenerate projection decide the face without its times.
    bool gradient_finite = true;
    for (const Filtered& wi : quick.w) gradient_finite = gradient_finite && std::isfinite(wi.value);
    const std::optional<int> det_sign =
        gradient_finite ? certain_sign(quick.det) : std::optional<int>{};
    if (det_sign) {
      if (*det_sign == 0) {
        ++filter_stats().decided_by_filter;
        return false;
      }
      bool uncertain = false;
      for (const auto& cone : cones) {
        const std::optional<int> s = certain_sign(cone_margin(quick, cone));
        if (!s) {
          uncertain = true;
        } else if (*s < 0) {
          ++filter_stats().decided_by_filter;
          return false;
        }
      }
      if (!uncertain) {
        ++filter_stats().decided_by_filter;
        return true;
      }
    }
    ++filter_stats().needed_exact;
    const FaceGradient<Dyadic, Dim> dyadic = face_gradient<Dyadic, Dim>(face);
    bool overflow = dyadic.det.overflow();
    for (const Dyadic& wi : dyadic.w) overflow = overflow || wi.overflow();
    if (!overflow) {
      if (dyadic.det.sign() == 0) return false;
      bool causal = true;
      for (const auto& cone : cones) {
        const Dyadic margin = cone_margin(dyadic, cone);
        if (margin.overflow()) {
          overflow = true;
          break;
        }
        if (margin.sign() < 0) causal = false;
      }
      if (!overflow) return causal;
    }
    ++filter_stats().needed_rational;
  }
  const FaceGradient<Rational, Dim> exact = face_gradient<Rational, Dim>(face);
  if (exact.det.is_zero()) return false;
  for (const auto& cone : cones) {
    if (exact_sign(cone_margin(exact, cone)) < 0) return false;
  }
  return true;
}

}  // namespace tents
