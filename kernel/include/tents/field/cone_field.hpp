#pragma once
// Cone fields: the constraint at a space-time point. The kernel evaluates a field once for
// every front vertex it creates (at the vertex's own position and time) and never again;
// the value is then part of the mesh (written with it), so that a certifier re-checks
// exactly the constraints the kernel decided on.

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tents/field/exact_cone.hpp"
#include "tents/number/rational.hpp"
#include "tents/predicates/cone.hpp"

namespace tents {

class ConeField {
 public:
  virtual ~ConeField() = default;
  // The cone at space vertex `vertex` (position x) and time t. Throws tents::FieldError when
  // the field gives a slope that is not finite and positive there.
  virtual Cone at(int vertex, std::span<const double> x, double t) const = 0;
  // A cone at least as loose as at(vertex, x, t) for every t in [t_low, t_high] (every front
  // gradient admitted by some at(vertex, x, t) is admitted by it), or nullopt when the field
  // cannot bound itself over time. Time-independent fields return at(vertex, x, t_low). The
  // pitcher uses it to prove that no time in an interval is causal at its own cone. Every
  // field built here bounds itself; pulse's bound is rigorous for any interval (infinite
  // ends included) and tighter the shorter the interval (O(h^2) above the slope's maximum).
  virtual std::optional<Cone> loosest_cone(int vertex, std::span<const double> x, double t_low,
                                           double t_high) const {
    (void)vertex, (void)x, (void)t_low, (void)t_high;
    return std::nullopt;
  }
  // A cone at least as strict as at(vertex, x, t) for every t in [t_low, t_high] (every
  // front gradient it admits is admitted by each of them), or nullopt when the field cannot
  // bound itself so. Time-independent fields return at(vertex, x, t_low). The progress
  // rules that fix a box or a height per element before pitching (box, hybrid, erickson,
  // ngstents) are computed from it.
  virtual std::optional<Cone> tightest_cone(int vertex, std::span<const double> x, double t_low,
                                            double t_high) const {
    (void)vertex, (void)x, (void)t_low, (void)t_high;
    return std::nullopt;
  }
  // A Lipschitz constant of the slope tan(alpha) in space, when the field knows one.
  virtual std::optional<double> slope_lipschitz() const { return std::nullopt; }
  // Bounds of the slope (tan(alpha_0), tan(alpha_1)) when known.
  virtual std::optional<std::pair<double, double>> slope_bounds() const { return std::nullopt; }
  virtual std::string description() const = 0;
};

// The fields below read their numbers exactly (a double is the rational it is) and hand the
// kernel kernel_cone() of the exact cone (tents/field/exact_cone.hpp): the exact cone when
// doubles can hold it, else the nearest stricter double cone. Constant fields compute that
// cone once. Throw FieldError for a value that is not positive (or not finite, for doubles)
// or whose cone no double cone can hold (a slope below the smallest positive double).

// Slope s everywhere (faces may rise at most s per unit length): --slope 0.1 is {speed 10,
// slope 1}.
std::unique_ptr<ConeField> constant_slope_field(const Rational& slope);
std::unique_ptr<ConeField> constant_slope_field(double slope);
// Wave speed c everywhere: slope 1/c (--wave-speed 0.3 is {speed 3, slope 10}).
std::unique_ptr<ConeField> wave_speed_field(const Rational& speed);
std::unique_ptr<ConeField> wave_speed_field(double speed);
// One slope per space vertex (the apex above vertex v uses slope[v]); the message of a bad
// one names its vertex.
std::unique_ptr<ConeField> per_vertex_slope_field(std::span<const Rational> slopes);
std::unique_ptr<ConeField> per_vertex_slope_field(const std::vector<double>& slopes);

// Parses a named field: "ramp:S0,K" (slope S0 + K*x), "layered:S1,S2,X0,W" (S1 left of
// X0, S2 right, smooth step of width W), "sine:S0,A,K" (S0*(1 + A sin(2 pi K x))),
// "pulse:S0,A,W" (time-dependent S0*(1 + A sin(W t))), "aniso:S,R,THETA" (slope S along
// direction THETA (radians, in the x-y plane), slope S*R across it). The parameters are
// the rationals they denote and the cone at (x, t) is kernel_cone(exact_cone(...)) (see
// exact_cone.hpp: exact for ramp and layered, a rigorous stricter cone for sine, pulse and
// aniso). Throws FieldError as parse_field_spec does. "ramp" is positive only where
// S0 + K*x > 0: its `at` throws FieldError elsewhere.
std::unique_ptr<ConeField> named_field(const std::string& spec);
// The names and parameter lists accepted by named_field, one per line, for --help.
std::string named_field_help();

// Throws FieldError unless the cone is usable in `dimension` (1-3): speed and slope finite
// and > 0; for an anisotropic cone every metric entry finite and the metric's leading
// dimension x dimension block positive definite, decided exactly by Sylvester's criterion
// (every leading principal minor > 0, in rationals). The message says which minor fails and
// whether the block is zero, negative definite, indefinite or singular.
void validate_cone(const Cone& cone, int dimension);

}  // namespace tents
