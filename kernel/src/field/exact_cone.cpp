#include "tents/field/exact_cone.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <sstream>

#include "enclosure.hpp"
#include "tents/number/format.hpp"
#include "tents/number/parse.hpp"

namespace tents {

using field_detail::double_above;
using field_detail::double_below;
using field_detail::Enclosure;
using field_detail::power_of_two;

std::string exact_number_text(const Rational& value) {
  double d = 0;
  return exactly_double(value, &d) ? exact_decimal(d) : exact_text(value);
}

namespace {

struct Kind {
  const char* name;
  FieldSpec::Kind kind;
  std::size_t count;
};
constexpr Kind kKinds[] = {{"ramp", FieldSpec::Kind::ramp, 2},
                           {"layered", FieldSpec::Kind::layered, 4},
                           {"sine", FieldSpec::Kind::sine, 3},
                           {"pulse", FieldSpec::Kind::pulse, 3},
                           {"aniso", FieldSpec::Kind::aniso, 3}};

void require_positive(const Rational& value, const std::string& what) {
  if (value <= 0) {
    throw FieldError(what + " must be positive, got " + exact_number_text(value));
  }
}

void require_below_one(const Rational& a, const std::string& what) {
  if (!(abs(a) < 1)) throw FieldError(what + ": |A| must be below 1, got " + exact_number_text(a));
}

// Floor of log2 |x| to within one (x != 0), from the bit lengths.
long rough_log2(const Rational& x) {
  return static_cast<long>(msb(abs(numerator(x)))) - static_cast<long>(msb(denominator(x)));
}

// ---- Metric rounding shared by kernel_cone and aniso's bound.

constexpr long kMetricRange = 1000;  // |log2| of the largest entry kept without scaling

// k with the largest |entry| of m times 4^-k within 2^+-kMetricRange (0 when it is already).
long metric_scale(const std::array<Rational, 6>& m) {
  long e = 0;
  bool any = false;
  for (const Rational& v : m) {
    if (v == 0) continue;
    const long l = rough_log2(v);
    e = any ? std::max(e, l) : l;
    any = true;
  }
  if (!any || std::labs(e) <= kMetricRange) return 0;
  return e / 2;
}

// D with D - m positive semi-definite: off-diagonals to nearest, each diagonal raised by its
// row's off-diagonal errors and then rounded up. Every entry of m is within the double range.
std::array<double, 6> metric_rounded_up(const std::array<Rational, 6>& m) {
  std::array<double, 6> d{};
  std::array<Rational, 3> slack;  // per row: the sum of |rounding error| off the diagonal
  for (int j = 1; j < 3; ++j) {
    for (int i = 0; i < j; ++i) {
      const int at = packed_index(i, j);
      d[at] = nearest_double(m[at]);
      const Rational error = abs(Rational(to_rational(d[at]) - m[at]));
      slack[i] += error;
      slack[j] += error;
    }
  }
  for (int i = 0; i < 3; ++i) {
    const int at = packed_index(i, i);
    d[at] = double_above(m[at] + slack[i]);
  }
  return d;
}

// ---- Named fields.

Rational layered_slope(const std::vector<Rational>& p, const Rational& x) {
  const Rational s =
      std::clamp(Rational((x - p[2]) / p[3] + Rational(1, 2)), Rational(0), Rational(1));
  return p[0] + (p[1] - p[0]) * s * s * (3 - 2 * s);
}

// A positive lower bound, as a double when one fits below it, else exactly.
Rational lower_slope(const Rational& x) {
  const double d = double_below(x);
  return d > 0 ? to_rational(d) : x;
}

// S0 (1 + A sin) >= S0 (1 + A s) for every s in the enclosure of sin (S0 > 0).
Rational sine_like_lower(const std::vector<Rational>& p, const Enclosure& sine) {
  return lower_slope(p[0] * (1 + std::min(Rational(p[1] * sine.lo), Rational(p[1] * sine.hi))));
}

// aniso: g^T M g <= S^2, M = R(theta) diag(1, 1/R^2) R(theta)^T in the x-y plane and 1 on
// z. cos and sin are enclosed, so M's entries are intervals; U (the off-diagonal's midpoint,
// the diagonals' upper ends raised by the off-diagonal's half-width) has U - M diagonally
// dominant with a non-negative diagonal, and D rounds U up the same way: D >= U >= M.
ExactCone aniso_cone(const std::vector<Rational>& p) {
  using namespace field_detail;
  const Enclosure c = cos_enclosure(p[2]), s = sin_enclosure(p[2]);
  const Rational across = 1 / (p[1] * p[1]);
  const Enclosure cc = times(c, c), ss = times(s, s), cs = times(c, s);
  const Enclosure m00 = plus(cc, scaled(across, ss)), m11 = plus(ss, scaled(across, cc));
  const Enclosure m01 = scaled(1 - across, cs);
  const Rational spread = (m01.hi - m01.lo) / 2;
  std::array<Rational, 6> upper = {m00.hi + spread, (m01.lo + m01.hi) / 2, m11.hi + spread,
                                   Rational(0),     Rational(0),           Rational(1)};
  const long k = metric_scale(upper);
  const Rational quarter_k = power_of_two(-2 * k);
  for (Rational& v : upper) v *= quarter_k;
  const std::array<double, 6> d = metric_rounded_up(upper);
  ExactCone cone = ExactCone::from_slope(p[0]);
  cone.speed = power_of_two(k);
  cone.isotropic = false;
  for (int i = 0; i < 6; ++i) cone.metric[static_cast<std::size_t>(i)] = to_rational(d[i]);
  return cone;
}

[[noreturn]] void not_positive(const FieldSpec& spec, const Rational& slope, long vertex,
                               std::span<const Rational> x, const Rational& t) {
  throw FieldError("field " + spec.text + " gives slope " + exact_number_text(slope) +
                   " at vertex " + std::to_string(vertex) +
                   " (x0 = " + approximate_decimal(x[0], 17) +
                   ", t = " + approximate_decimal(t, 17) + "); slopes must be positive");
}

// The isotropic double cone of `ratio` (> 0), rounded down (up: !down). Exact when the
// ratio or both its numerator and denominator are doubles.
Cone ratio_cone(const Rational& ratio, bool down) {
  double r = 0;
  if (exactly_double(ratio, &r)) return Cone::from_slope(r);
  double p = 0, q = 0;
  if (exactly_double(Rational(numerator(ratio)), &p) &&
      exactly_double(Rational(denominator(ratio)), &q)) {
    Cone cone;
    cone.speed = q;
    cone.slope = p;
    return cone;
  }
  r = down ? double_below(ratio) : std::min(double_above(ratio), DBL_MAX);
  if (!(r > 0)) {
    throw FieldError("the cone's slope " + approximate_decimal(ratio, 6) +
                     " is below the smallest positive double (4.9e-324): the kernel's doubles "
                     "cannot hold a cone that strict");
  }
  return Cone::from_slope(r);
}

void require_cone(const ExactCone& exact) {
  if (exact.speed <= 0 || exact.slope <= 0) {
    throw FieldError("a cone needs a positive speed and slope, got speed " +
                     exact_number_text(exact.speed) + " and slope " +
                     exact_number_text(exact.slope));
  }
}

}  // namespace

FieldSpec parse_field_spec(const std::string& text) {
  const auto colon = text.find(':');
  const std::string name = text.substr(0, colon);
  const Kind* kind = nullptr;
  for (const Kind& k : kKinds) {
    if (name == k.name) kind = &k;
  }
  if (kind == nullptr) {
    throw FieldError("unknown field '" + name + "' (known: ramp, layered, sine, pulse, aniso)");
  }
  FieldSpec spec;
  spec.kind = kind->kind;
  spec.text = text;
  std::stringstream stream(colon == std::string::npos ? "" : text.substr(colon + 1));
  std::string item;
  while (std::getline(stream, item, ',')) {
    const auto v = parse_rational(item);
    if (!v) throw FieldError("field " + name + ": '" + item + "' is not a number");
    spec.parameters.push_back(*v);
  }
  const auto& p = spec.parameters;
  if (p.size() != kind->count) {
    throw FieldError("field " + name + " takes " + std::to_string(kind->count) +
                     " parameters, got " + std::to_string(p.size()));
  }
  switch (spec.kind) {
    case FieldSpec::Kind::ramp:
      require_positive(p[0], "ramp: S0");
      break;
    case FieldSpec::Kind::layered:
      require_positive(p[0], "layered: S1");
      require_positive(p[1], "layered: S2");
      require_positive(p[3], "layered: W");
      break;
    case FieldSpec::Kind::sine:
    case FieldSpec::Kind::pulse:
      require_positive(p[0], name + ": S0");
      require_below_one(p[1], name);
      break;
    case FieldSpec::Kind::aniso:
      // S > 0 and R > 0 make M = R(theta) diag(1, 1/R^2) R(theta)^T positive definite.
      require_positive(p[0], "aniso: S");
      require_positive(p[1], "aniso: R");
      break;
  }
  return spec;
}

ExactCone exact_cone(const FieldSpec& spec, std::span<const Rational> x, const Rational& t,
                     long vertex) {
  const auto& p = spec.parameters;
  Rational slope;
  switch (spec.kind) {
    case FieldSpec::Kind::aniso:
      return aniso_cone(p);
    case FieldSpec::Kind::ramp:
      slope = p[0] + p[1] * x[0];
      break;
    case FieldSpec::Kind::layered:
      slope = layered_slope(p, x[0]);
      break;
    case FieldSpec::Kind::sine: {
      Rational phase(0);
      for (const Rational& xi : x) phase += xi;
      slope = sine_like_lower(p, field_detail::sin_two_pi_enclosure(p[2] * phase));
      break;
    }
    case FieldSpec::Kind::pulse:
      slope = sine_like_lower(p, field_detail::sin_enclosure(p[2] * t));
      break;
  }
  if (slope <= 0) not_positive(spec, slope, vertex, x, t);
  return ExactCone::from_slope(slope);
}

ExactCone loosest_exact_cone(const FieldSpec& spec, std::span<const Rational> x,
                             const Rational& t_low, const Rational& t_high, long vertex) {
  if (spec.kind != FieldSpec::Kind::pulse) return exact_cone(spec, x, t_low, vertex);
  const auto& p = spec.parameters;
  // sin over [m - r, m + r] (the phases W t): sin(m + u) <= sin m + |cos m| |u| + u^2 / 2
  // (Taylor, |sin''| <= 1), and >= the mirror image; never beyond [-1, 1].
  Rational a = p[2] * t_low, b = p[2] * t_high;
  if (b < a) std::swap(a, b);
  const Rational m = (a + b) / 2, r = (b - a) / 2;
  Enclosure range{Rational(-1), Rational(1)};
  if (r < 2) {
    const Enclosure s = field_detail::sin_enclosure(m), c = field_detail::cos_enclosure(m);
    const Rational spread = std::max(abs(c.lo), abs(c.hi)) * r + r * r / 2;
    range = {std::max(Rational(s.lo - spread), Rational(-1)),
             std::min(Rational(s.hi + spread), Rational(1))};
  }
  const Rational upper =
      p[0] * (1 + std::max(Rational(p[1] * range.lo), Rational(p[1] * range.hi)));
  return ExactCone::from_slope(upper);
}

Cone kernel_cone(const ExactCone& exact) {
  require_cone(exact);
  Rational ratio = exact.slope / exact.speed;
  if (exact.isotropic) return ratio_cone(ratio, true);
  long k = metric_scale(exact.metric);
  std::array<Rational, 6> m = exact.metric;
  if (k != 0) {
    const Rational quarter_k = power_of_two(-2 * k);
    for (Rational& v : m) v *= quarter_k;
    ratio /= power_of_two(k);
  }
  Cone cone = ratio_cone(ratio, true);
  cone.isotropic = false;
  cone.metric = metric_rounded_up(m);
  return cone;
}

Cone loose_kernel_cone(const ExactCone& exact) {
  require_cone(exact);
  if (!exact.isotropic) throw FieldError("loose_kernel_cone: isotropic cones only");
  return ratio_cone(exact.slope / exact.speed, false);
}

}  // namespace tents
