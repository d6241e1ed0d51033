#include "field_options.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "tents/number/parse.hpp"

namespace tents::cli {

const char* const kCertifyFieldNote =
    "  certify evaluates the field at every vertex (x, t), with the parameters as the\n"
    "  rationals they denote: ramp and layered exactly; sine and pulse as a rigorous LOWER\n"
    "  bound of the slope and aniso's metric as a rigorous upper bound (stricter cones than\n"
    "  the field's own: a mesh pitched onto the cone to the last bit may miss them by a hair)\n";

namespace {

Rational positive_number(const std::string& text, const std::string& option) {
  const auto value = parse_rational(text);
  if (!value || *value <= 0) {
    throw InputError(option, 0, "'" + text + "' is not a positive number (decimal or p/q)");
  }
  return *value;
}

// The pitcher works on doubles: a value that is not a double (1/3, 0.1) becomes the nearest.
double positive_double(const std::string& text, const std::string& option) {
  const double value = nearest_double(positive_number(text, option));
  if (!(value > 0) || !std::isfinite(value)) {
    throw InputError(option, 0, "'" + text + "' is outside the range of positive doubles");
  }
  return value;
}

std::vector<double> doubles(const std::vector<Rational>& values) {
  std::vector<double> out;
  out.reserve(values.size());
  for (const auto& v : values) out.push_back(nearest_double(v));
  return out;
}

// ---- Rigorous enclosures of pi, sin and cos at rational arguments, in fixed point: every
// truncation is bounded, so a field that cannot be evaluated exactly gets a bound on the
// safe side. A few microseconds per vertex.

struct Enclosure {
  Rational lo;
  Rational hi;
};

Integer floor_of(const Rational& x) {
  const Integer n = numerator(x), d = denominator(x);  // d > 0
  return n >= 0 ? Integer(n / d) : Integer(-((-n + d - 1) / d));
}

Rational power_of_two(long e) {
  const Integer p = Integer(1) << static_cast<unsigned>(std::labs(e));
  return e >= 0 ? Rational(p) : Rational(Integer(1), p);
}

// Bits of the integer part of |x| (0 when |x| < 1).
long integer_bits(const Rational& x) {
  const Integer i = abs(floor_of(abs(Rational(x))));
  return i == 0 ? 0 : static_cast<long>(msb(i)) + 1;
}

// atan(1/m) 2^p as a sum S of truncated terms with |S - atan(1/m) 2^p| < *error. The powers
// p_k = floor(2^p / m^(2k+1)) are short by < 2 (each floor loses < 1, and earlier losses
// shrink by m^2), the terms floor(p_k / (2k+1)) by < 3, and the series is alternating with
// decreasing terms, so what is left after the last non-zero power is below 2.
Integer atan_inverse(long m, long p, Integer* error) {
  const Integer m2 = Integer(m) * m;
  Integer power = (Integer(1) << static_cast<unsigned>(p)) / m, sum = 0;
  long terms = 0;
  for (long k = 0; power != 0; ++k, ++terms) {
    const Integer term = power / (2 * k + 1);
    sum += k % 2 == 0 ? term : Integer(-term);
    power /= m2;
  }
  *error = Integer(3 * terms + 2);
  return sum;
}

// pi within 2^-bits (about), by Machin's pi = 16 atan(1/5) - 4 atan(1/239); kept for the
// largest precision asked so far.
const Enclosure& pi_enclosure(long bits) {
  thread_local long cached_bits = 0;
  thread_local Enclosure cached;
  if (bits <= cached_bits) return cached;
  const long p = bits + 16;
  Integer e5, e239;
  const Integer a5 = atan_inverse(5, p, &e5), a239 = atan_inverse(239, p, &e239);
  const Integer sum = 16 * a5 - 4 * a239, error = 16 * e5 + 4 * e239;
  const Rational unit = power_of_two(-p);
  cached = {Rational(sum - error) * unit, Rational(sum + error) * unit};
  cached_bits = bits;
  return cached;
}

constexpr long kSeriesBits = 128;

// sin (odd = true) or cos over [x.lo, x.hi], |x| <= 4 and x.hi - x.lo tiny: the series at
// X / 2^Q (Q = kSeriesBits, X = x's midpoint truncated: off by < 1 unit), each term from the
// last by one truncated division (off by < 1 unit more, and earlier errors shrink by
// x^2 / ((2k+2)(2k+3)) or x^2 / ((2k+1)(2k+2)), which keeps every term within 3 units); stop
// at the first term 0 after the third, when the terms decrease and alternate: the tail is
// below 3 units. sin and cos are 1-Lipschitz: the half-width and the midpoint's truncation
// add to the error.
Enclosure series(const Enclosure& x, bool odd) {
  const Rational mid = (x.lo + x.hi) / 2, half = (x.hi - x.lo) / 2;
  const Rational scale = power_of_two(kSeriesBits);
  const Integer big = numerator(Rational(mid * scale)) / denominator(Rational(mid * scale));
  const Integer x2 = big * big;
  const Integer shift = Integer(1) << static_cast<unsigned>(2 * kSeriesBits);
  Integer term = odd ? big : Integer(Integer(1) << static_cast<unsigned>(kSeriesBits));
  Integer sum = term;
  long k = 0;
  for (; k < 3 || term != 0; ++k) {
    const long d = odd ? (2 * k + 2) * (2 * k + 3) : (2 * k + 1) * (2 * k + 2);
    term = -(term * x2 / (shift * d));
    sum += term;
  }
  const Rational error = Rational(4 * (k + 2)) / scale + half;
  const Rational value = Rational(sum) / scale;
  return {std::max(Rational(value - error), Rational(-1)),
          std::min(Rational(value + error), Rational(1))};
}

// x - 2 pi k for an integer k, as an interval (pi is an interval), |result| <= pi + tiny.
Enclosure reduce(const Rational& x) {
  const Enclosure& pi = pi_enclosure(120 + integer_bits(x));
  const Integer k = floor_of(x / (2 * pi.lo) + Rational(1, 2));
  const Rational a = x - 2 * Rational(k) * pi.lo, b = x - 2 * Rational(k) * pi.hi;
  return a <= b ? Enclosure{a, b} : Enclosure{b, a};
}

// At 0 the values are exact (a pulse at t = 0, an axis-aligned aniso cone).
Enclosure sin_enclosure(const Rational& x) {
  if (x == 0) return {Rational(0), Rational(0)};
  return series(reduce(x), true);
}
Enclosure cos_enclosure(const Rational& x) {
  if (x == 0) return {Rational(1), Rational(1)};
  return series(reduce(x), false);
}
// sin(2 pi r): r is reduced modulo 1 exactly, so no precision is lost to a large r, and the
// quarter turns are exact.
Enclosure sin_two_pi_enclosure(const Rational& r) {
  const Rational f = r - Rational(floor_of(r + Rational(1, 2)));  // in [-1/2, 1/2)
  if (f == 0 || f == Rational(-1, 2)) return {Rational(0), Rational(0)};
  if (f == Rational(1, 4)) return {Rational(1), Rational(1)};
  if (f == Rational(-1, 4)) return {Rational(-1), Rational(-1)};
  const Enclosure& pi = pi_enclosure(140);
  const Rational a = 2 * f * pi.lo, b = 2 * f * pi.hi;
  return series(a <= b ? Enclosure{a, b} : Enclosure{b, a}, true);
}

// The largest double <= x, or the smallest double >= x (x within the double range).
double double_below(const Rational& x) {
  const double d = nearest_double(x);
  return to_rational(d) > x ? std::nextafter(d, -HUGE_VAL) : d;
}
double double_above(const Rational& x) {
  const double d = nearest_double(x);
  return to_rational(d) < x ? std::nextafter(d, HUGE_VAL) : d;
}

// A positive lower bound, as a double when one fits below it (so that a mesh of doubles
// keeps the filtered fast path), else exactly.
Rational lower_slope(const Rational& x) {
  const double d = double_below(x);
  return d > 0 && std::isfinite(d) ? to_rational(d) : x;
}

Enclosure times(const Enclosure& a, const Enclosure& b) {
  const Rational p[] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}
Enclosure plus(const Enclosure& a, const Enclosure& b) {
  return {a.lo + b.lo, a.hi + b.hi};
}
Enclosure scaled(const Rational& c, const Enclosure& a) {
  return c >= 0 ? Enclosure{c * a.lo, c * a.hi} : Enclosure{c * a.hi, c * a.lo};
}

std::vector<Rational> exact_parameters(const std::string& spec) {
  const auto colon = spec.find(':');
  std::vector<Rational> values;
  std::stringstream stream(colon == std::string::npos ? "" : spec.substr(colon + 1));
  std::string item;
  while (std::getline(stream, item, ',')) {
    const auto v = parse_rational(item);
    if (!v) throw InputError("--field", 0, "'" + item + "' is not a number");
    values.push_back(*v);
  }
  return values;
}

// The aniso cone: slope S, metric M = R(theta) diag(1, 1/R^2) R(theta)^T in the x-y plane
// and 1 on z. cos and sin are enclosed, so M's entries are intervals; with D the doubles
// nearest the off-diagonal midpoint and the diagonals rounded up by the off-diagonal's whole
// uncertainty, D - M is diagonally dominant with a non-negative diagonal: positive
// semi-definite, so g^T D g >= g^T M g and the cone is at least as strict as the field's.
BasicCone<Rational> aniso_cone(const std::vector<Rational>& p) {
  const Enclosure c = cos_enclosure(p[2]), s = sin_enclosure(p[2]);
  const Rational across = 1 / (p[1] * p[1]);
  const Enclosure cc = times(c, c), ss = times(s, s), cs = times(c, s);
  const Enclosure m00 = plus(cc, scaled(across, ss)), m11 = plus(ss, scaled(across, cc));
  const Enclosure m01 = scaled(1 - across, cs);
  const Rational mid01 = (m01.lo + m01.hi) / 2;
  const double d01 = nearest_double(mid01);
  const Rational spread = (m01.hi - m01.lo) / 2 + Rational(abs(Rational(mid01 - to_rational(d01))));
  BasicCone<Rational> cone = BasicCone<Rational>::from_slope(p[0]);
  cone.isotropic = false;
  cone.metric = {to_rational(double_above(m00.hi + spread)),
                 to_rational(d01),
                 to_rational(double_above(m11.hi + spread)),
                 Rational(0),
                 Rational(0),
                 Rational(1)};
  return cone;
}

// layered's smooth step, exactly: S1 + (S2 - S1) s^2 (3 - 2s), s = clamp((x - X0)/W + 1/2).
Rational layered_slope(const std::vector<Rational>& p, const Rational& x) {
  const Rational s =
      std::clamp(Rational((x - p[2]) / p[3] + Rational(1, 2)), Rational(0), Rational(1));
  return p[0] + (p[1] - p[0]) * s * s * (3 - 2 * s);
}

}  // namespace

std::vector<BasicCone<Rational>> named_field_cones(const std::string& spec,
                                                   const SpaceTimeMeshData& mesh) {
  // pitch's own parser first: the same names, counts and range checks, the same messages.
  try {
    (void)named_field(spec);
  } catch (const FieldError& e) {
    throw InputError("field", 0, e.what());
  }
  const std::string name = spec.substr(0, spec.find(':'));
  const std::vector<Rational> p = exact_parameters(spec);
  const int n = mesh.space_dimension;
  if (name == "aniso") return {aniso_cone(p)};
  std::vector<BasicCone<Rational>> cones;
  cones.reserve(mesh.vertex_count());
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Rational* point = mesh.coordinates.data() + v * (n + 1);
    Rational slope;
    if (name == "ramp") {
      slope = p[0] + p[1] * point[0];
    } else if (name == "layered") {
      slope = layered_slope(p, point[0]);
    } else {
      // S0 (1 + A sin(...)) >= S0 (1 + A sin) for every sin in the enclosure (S0 > 0).
      Rational phase(0);
      for (int j = 0; j < n; ++j) phase += point[j];
      const Enclosure sine =
          name == "sine" ? sin_two_pi_enclosure(p[2] * phase) : sin_enclosure(p[2] * point[n]);
      const Rational low =
          p[0] * (1 + std::min(Rational(p[1] * sine.lo), Rational(p[1] * sine.hi)));
      slope = low > 0 ? lower_slope(low) : low;
    }
    if (slope <= 0) {
      throw InputError(mesh.file, v < mesh.vertex_lines.size() ? mesh.vertex_lines[v] : 0,
                       "field " + spec + " gives slope " + exact_text(slope) + " at vertex " +
                           std::to_string(v) + " (x0 = " + exact_text(point[0]) +
                           ", t = " + exact_text(point[n]) + "); slopes must be positive");
    }
    cones.push_back(BasicCone<Rational>::from_slope(slope));
  }
  return cones;
}

void FieldOptions::add_to(CLI::App& command, bool with_named_fields,
                          const std::string& named_note) {
  auto* group = command.add_option_group("field", "The cone field (one of these)");
  group->add_option("--wave-speed", wave_speed, "Wave speed C: slope 1/C everywhere (exact)");
  group->add_option("--slope", slope, "Slope S = tan(alpha) everywhere");
  group->add_option("--slope-file", slope_file,
                    "One slope per line (decimal or p/q), in the mesh's vertex order");
  if (with_named_fields) {
    group->add_option("--field", named, "A named field:\n" + named_field_help() + named_note);
  }
  group->require_option(0, 1);
}

std::unique_ptr<ConeField> pitch_field(const FieldOptions& options, std::size_t vertex_count,
                                       const std::optional<std::vector<Rational>>& file_slopes,
                                       const std::string& mesh_file) {
  try {
    if (!options.wave_speed.empty()) {
      return wave_speed_field(positive_double(options.wave_speed, "--wave-speed"));
    }
    if (!options.slope.empty())
      return constant_slope_field(positive_double(options.slope, "--slope"));
    if (!options.slope_file.empty()) {
      return per_vertex_slope_field(doubles(read_slope_file(options.slope_file, vertex_count)));
    }
    if (!options.named.empty()) return named_field(options.named);
    if (file_slopes) return per_vertex_slope_field(doubles(*file_slopes));
  } catch (const FieldError& e) {
    throw InputError("field", 0, e.what());
  }
  throw InputError(mesh_file, 0,
                   "no cone field: give --wave-speed, --slope, --slope-file or --field, or a "
                   "mesh with a slopes section");
}

std::vector<BasicCone<Rational>> certify_cones(const FieldOptions& options,
                                               const SpaceTimeMeshData& mesh) {
  const std::size_t vertex_count = mesh.vertex_count();
  using ExactCone = BasicCone<Rational>;
  if (!options.wave_speed.empty()) {
    ExactCone cone;
    cone.speed = positive_number(options.wave_speed, "--wave-speed");
    return {cone};
  }
  if (!options.slope.empty())
    return {ExactCone::from_slope(positive_number(options.slope, "--slope"))};
  if (!options.slope_file.empty()) {
    std::vector<ExactCone> cones;
    for (const auto& s : read_slope_file(options.slope_file, vertex_count))
      cones.push_back(ExactCone::from_slope(s));
    return cones;
  }
  if (!options.named.empty()) return named_field_cones(options.named, mesh);
  return {};
}

}  // namespace tents::cli
