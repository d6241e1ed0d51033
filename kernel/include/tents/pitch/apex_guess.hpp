#pragma once
// Constructions for the apex (never trusted: every result is confirmed or corrected by the
// exact predicate in the pitcher).

#include <array>
#include <cmath>
#include <limits>
#include <span>

#include "tents/number/filtered.hpp"
#include "tents/predicates/cone.hpp"

namespace tents {

// On the face (e, p') with p' = (x_p, t) the front gradient is g(t) = a + t b (a from the
// times on e, b = grad lambda_p). speed^2 g^T M g <= slope^2 is a convex quadratic condition
// in t, so the causal times form an interval [low, high] (tent-pitching.md:
// T_e = phi_e(F) + w_p sqrt(s^2 - |grad phi_e|^2) is `high`). Both NaN when it is empty.
struct ApexWindow {
  double low = NAN;
  double high = NAN;
};

// x 2^k for long doubles x, the same number as std::ldexp(x, k) gives. Where long double
// has the x87 range and |k| <= 2044, 2^k is the product of two normal double powers (exact)
// and every x 2^k the pitcher forms is exact or rounded once, as ldexp's is: a
// multiplication instead of the library's scalbnl, on every face of every guess.
class WidePowerOfTwo {
 public:
  explicit WidePowerOfTwo(int k) : k_(k) {
    if constexpr (std::numeric_limits<long double>::max_exponent >= 16384) {
      if (k >= -2044 && k <= 2044) {
        const int half = k / 2;
        factor_ = static_cast<long double>(power_of_two(half)) *
                  static_cast<long double>(power_of_two(k - half));
        fast_ = true;
      }
    }
  }
  long double times(long double x) const { return fast_ ? x * factor_ : std::ldexp(x, k_); }

 private:
  int k_;
  long double factor_ = 1.0L;
  bool fast_ = false;
};

// What guess_apex_window needs of a cone apart from its metric, worked out once per cone (the
// pitcher keeps one per vertex): unusable for a cone that is not finite and non-zero; else
// slope / speed = radius 2^shift with the radius near 1.
struct GuessCone {
  bool usable = false;
  int shift = 0;
  long double radius_squared = 0.0L;
};

inline GuessCone guess_cone(const Cone& cone) {
  if (!(std::isfinite(cone.slope) && std::isfinite(cone.speed)) || cone.slope == 0.0 ||
      cone.speed == 0.0) {
    return {};
  }
  const PowerOfTwoSplit slope = split_power_of_two(std::fabs(cone.slope));
  const PowerOfTwoSplit speed = split_power_of_two(std::fabs(cone.speed));
  const long double radius =
      static_cast<long double>(slope.mantissa) / static_cast<long double>(speed.mantissa);
  return {true, slope.exponent - speed.exponent, radius * radius};
}

// As below, with guess_cone(cone) given (the same window).
template <int Dim>
ApexWindow guess_apex_window(double base, std::span<const double, Dim> a,
                             std::span<const double, Dim> b, int exponent, const Cone& cone,
                             const GuessCone& frame) {
  using Wide = long double;
  if (!frame.usable) return {};
  const int k = exponent + frame.shift;
  std::array<Wide, Dim> u{};  // a in the scaled frame
  std::array<Wide, Dim> v{};  // b
  const WidePowerOfTwo down(-k);
  for (int i = 0; i < Dim; ++i) {
    u[i] = down.times(Wide(a[i]));
    v[i] = Wide(b[i]);
  }
  auto form = [&](const std::array<Wide, Dim>& x, const std::array<Wide, Dim>& y) {
    Wide sum = 0.0L;
    for (int i = 0; i < Dim; ++i) {
      for (int j = 0; j < Dim; ++j) {
        const Wide m =
            cone.isotropic ? (i == j ? 1.0L : 0.0L) : Wide(cone.metric[packed_index(i, j)]);
        sum += x[i] * m * y[j];
      }
    }
    return sum;
  };
  const Wide quadratic = form(v, v);
  const Wide linear = form(u, v);
  const Wide constant = form(u, u) - frame.radius_squared;
  const Wide discriminant = linear * linear - quadratic * constant;
  if (!(discriminant >= 0.0L) || !(quadratic > 0.0L)) return {};
  // The roots without cancellation: q = -(linear + sign(linear) root) has no cancellation,
  // and the roots are q / quadratic and constant / q.
  const Wide root = std::sqrt(discriminant);
  const Wide q = linear > 0.0L ? -(linear + root) : root - linear;
  Wide low = 0.0L;
  Wide high = 0.0L;
  if (q != 0.0L) {
    const Wide r1 = q / quadratic;
    const Wide r2 = constant / q;
    low = r1 < r2 ? r1 : r2;
    high = r1 < r2 ? r2 : r1;
  }
  const WidePowerOfTwo up(k);
  auto absolute = [&](Wide rise) { return static_cast<double>(Wide(base) + up.times(rise)); };
  return {absolute(low), absolute(high)};
}

// The window of one face and one cone, at any scale. The caller works relative to the base:
// with tau = t - base and e's barycentric gradients stored as 2^exponent grad lambda (near
// 1 whatever the element's size), g(t) = 2^-exponent (a + tau b) where
// a = sum over e's other vertices of (t_v - base) 2^exponent grad lambda_v and
// b = 2^exponent grad lambda_p. The quadratic is solved in the frame where the cone's radius
// slope / speed is near 1: tau = 2^k tau' with k = exponent + (exponent of slope) -
// (exponent of speed), so that no square overflows or underflows even when the coordinates
// are near 1e300 or 1e-300, and the window scales exactly with the mesh and the times (the
// heuristics keep their order at any scale). Plain arithmetic in long double (x87 extended
// on x86-64): a guess a few ulps closer saves exact evaluations in the search that follows.
template <int Dim>
ApexWindow guess_apex_window(double base, std::span<const double, Dim> a,
                             std::span<const double, Dim> b, int exponent, const Cone& cone) {
  return guess_apex_window<Dim>(base, a, b, exponent, cone, guess_cone(cone));
}

}  // namespace tents
