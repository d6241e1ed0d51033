#pragma once
// Fields in exact numbers, and the one rounding from an exact cone to the kernel's.
//
// A field parameter is the rational its text denotes (0.1 is 1/10, never the double nearest
// it). The cone of a named field at a point is computed from those rationals: exactly where
// the field is rational (ramp, layered, an axis-aligned aniso), and otherwise as a rigorous
// STRICTER cone (sine and pulse: a lower bound of the slope; aniso: an upper bound of the
// metric). The pitcher hands the kernel kernel_cone() of that cone, the certifier uses the
// cone itself; since the kernel's cone is never looser, a mesh causal for the kernel is
// causal for the certifier, whichever of the two the user checks against.

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "tents/number/rational.hpp"
#include "tents/predicates/cone.hpp"

namespace tents {

class FieldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using ExactCone = BasicCone<Rational>;

// A named field, "NAME:P1,P2,..." (see named_field in cone_field.hpp), parsed and validated.
struct FieldSpec {
  enum class Kind { ramp, layered, sine, pulse, aniso };
  Kind kind = Kind::ramp;
  std::vector<Rational> parameters;  // exactly as written
  std::string text;                  // the spec as given

  bool depends_on_time() const { return kind == Kind::pulse; }
  bool depends_on_space() const { return kind != Kind::pulse && kind != Kind::aniso; }
};

// Throws FieldError for an unknown name, a wrong parameter count, a parameter that is not a
// number (decimal or p/q), or parameters with which the field is nowhere a cone: S0, S1, S2,
// W (layered), S or R <= 0, |A| >= 1. Decided exactly: layered:1,1e-17,0.3,0.1 and
// aniso:1,1e-9,0.7 are fields.
FieldSpec parse_field_spec(const std::string& text);

// The cone of the field at space point x (its dimension: x.size(), 1 to 3) and time t:
// ramp and layered exact; sine and pulse with a rigorous lower bound of the slope (a double
// when one fits below it, so that a mesh of doubles keeps the certifier's filtered path);
// aniso with a rigorous upper bound of the metric, as doubles (entries beyond the double
// range are scaled by 4^-k, with the speed 2^k: the same cone). Throws FieldError, naming
// `vertex`, where the slope is not positive (ramp only).
ExactCone exact_cone(const FieldSpec& spec, std::span<const Rational> x, const Rational& t,
                     long vertex);

// Pulse: an upper bound of its slope over every t in [t_low, t_high] (rigorous, tight to
// O(h^2) on an interval of length h); S0 (1 + |A|) when the interval is not finite. Other
// fields do not depend on time: their exact_cone at t_low.
ExactCone loosest_exact_cone(const FieldSpec& spec, std::span<const Rational> x,
                             const Rational& t_low, const Rational& t_high, long vertex);

// The kernel's double cone for an exact cone (speed > 0, slope > 0). Contract:
//  - never looser: every gradient the result admits, the exact cone admits;
//  - equal to it whenever doubles can say it: slope / speed = p/q in lowest terms becomes
//    {speed 1, slope p/q} when p/q is a double, else {speed q, slope p} when p and q are
//    doubles (--slope 0.1 is {10, 1}, --wave-speed 0.3 is {3, 10}); otherwise
//    {speed 1, slope s} with s the largest double <= p/q (DBL_MAX above it);
//  - anisotropic: off-diagonal entries of M rounded to nearest, diagonal entries rounded up
//    by at least their row's off-diagonal rounding errors, so that M' - M is diagonally
//    dominant with a non-negative diagonal (positive semi-definite: g^T M' g >= g^T M g).
//    Entries are exact when they are doubles; a metric beyond 2^+-1000 is first scaled by
//    4^-k and the slope by 2^-k (the same cone).
// Throws FieldError when the slope rounds to 0 (below the smallest positive double) or the
// cone is not positive (speed or slope <= 0).
Cone kernel_cone(const ExactCone& exact);

// For a bound the other way (ConeField::loosest_cone), isotropic cones only: a double cone
// at least as loose as the exact one, except that a slope above DBL_MAX gives DBL_MAX
// (which is still at least as loose as every kernel_cone, capped there too). Exact when
// kernel_cone would be. Throws FieldError for an anisotropic cone or one not positive.
Cone loose_kernel_cone(const ExactCone& exact);

// The shortest exact text of a rational: the double's shortest decimal when it is a double,
// else p/q (for descriptions and messages).
std::string exact_number_text(const Rational& value);

}  // namespace tents
