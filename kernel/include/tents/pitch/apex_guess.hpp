#pragma once
// Constructions for the apex (never trusted: every result is confirmed or corrected by the
// exact predicate in the pitcher).

#include <cmath>
#include <span>

#include "tents/predicates/cone.hpp"

namespace tents {

// On the face (e, p') with p' = (x_p, t) the front gradient is g(t) = a + t b (a from the
// times on e, b = grad lambda_p). speed^2 g^T M g <= slope^2 is a convex quadratic condition
// in t, so the causal times form an interval [low, high] (tent-pitching.md:
// T_e = phi_e(F) + w_p sqrt(s^2 - |grad phi_e|^2) is `high`). Both NaN when it is empty.
// Plain arithmetic in long double (x87 extended on x86-64): a guess a few ulps closer saves
// exact evaluations in the search that follows.
struct ApexWindow {
  double low = NAN;
  double high = NAN;
};

template <int Dim>
ApexWindow guess_apex_window(std::span<const double, Dim> a, std::span<const double, Dim> b,
                             const Cone& cone) {
  using Wide = long double;
  auto form = [&](std::span<const double, Dim> u, std::span<const double, Dim> v) {
    Wide sum = 0.0L;
    for (int i = 0; i < Dim; ++i) {
      for (int j = 0; j < Dim; ++j) {
        const Wide m =
            cone.isotropic ? (i == j ? 1.0L : 0.0L) : Wide(cone.metric[packed_index(i, j)]);
        sum += Wide(u[i]) * m * Wide(v[j]);
      }
    }
    return sum;
  };
  const Wide radius = Wide(cone.slope) / Wide(cone.speed);
  const Wide quadratic = form(b, b);
  const Wide linear = form(a, b);
  const Wide constant = form(a, a) - radius * radius;
  const Wide discriminant = linear * linear - quadratic * constant;
  if (!(discriminant >= 0.0L) || !(quadratic > 0.0L)) return {};
  const Wide root = std::sqrt(discriminant);
  return {static_cast<double>((-linear - root) / quadratic),
          static_cast<double>((-linear + root) / quadratic)};
}

// The largest causal t (the window's high end), or NaN.
template <int Dim>
double guess_apex_time(std::span<const double, Dim> a, std::span<const double, Dim> b,
                       const Cone& cone) {
  return guess_apex_window<Dim>(a, b, cone).high;
}

}  // namespace tents
