#pragma once
// A time-dependent test field with a known, sound bound over time: slope
// S0 (1 + A sin(W t)) evaluated in doubles (the shape of `pulse`), whose loosest_cone covers
// the computed slope at every double of an interval, rounding included. The kernel's tests
// and the property tests use it to check that apexes are the largest own-causal doubles
// whatever the named fields do; `bounded = false` gives the same cones without a bound.

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <string>

#include "tents/field/cone_field.hpp"

namespace tents::support {

class BoundedPulseField final : public ConeField {
 public:
  // |a| < 1 and s0, w > 0 (not checked: a test picks them).
  BoundedPulseField(double s0, double a, double w, bool bounded = true)
      : s0_(s0), a_(a), w_(w), bounded_(bounded) {}

  double slope(double t) const { return s0_ * (1.0 + a_ * std::sin(w_ * t)); }

  Cone at(int, std::span<const double>, double t) const override {
    return Cone::from_slope(slope(t));
  }

  // With f(t) = S0 (1 + A sin(W t)) exactly, f~ its computed value and u = 2^-53:
  //  |f~(t) - f(t)| <= e(t) = S0 |A| u W |t| + 4 u S0 (1 + |A|) (the rounding of W t moves
  //  the argument by u W |t|; sin within one ulp, 2u; A s, 1 + A s and S0 (...) one rounding
  //  each); max of f on [lo, hi] <= max(f(lo), f(hi)) + (hi - lo)^2 / 8 * max |f''| (linear
  //  interpolation), max |f''| = S0 |A| W^2, and f <= S0 (1 + |A|) everywhere.
  // So max f~ <= min(max(f~(lo), f~(hi)) + curvature, S0 (1 + |A|)) + 2 e; the bound's own
  // arithmetic (a handful of roundings of positive terms) is covered by a relative 2^-50.
  std::optional<Cone> loosest_cone(int, std::span<const double>, double lo,
                                   double hi) const override {
    if (!bounded_) return std::nullopt;
    constexpr double u = 0x1p-53;
    const double amplitude = s0_ * std::fabs(a_);
    const double error =
        amplitude * u * w_ * std::max(std::fabs(lo), std::fabs(hi)) + 4 * u * (s0_ + amplitude);
    const double width = hi - lo;
    const double curvature = width * width / 8 * amplitude * w_ * w_;
    const double highest = std::min(std::max(slope(lo), slope(hi)) + curvature, s0_ + amplitude);
    return Cone::from_slope((highest + 2 * error) * (1 + 0x1p-50));
  }

  std::string description() const override { return "bounded pulse (test field)"; }

 private:
  double s0_, a_, w_;
  bool bounded_;
};

}  // namespace tents::support
