#include "tents/field/cone_field.hpp"

#include <array>
#include <cmath>
#include <sstream>

#include "enclosure.hpp"
#include "tents/number/rational.hpp"

namespace tents {
namespace {

std::string show(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

void require_slope(double slope, const char* what) {
  if (!std::isfinite(slope) || slope <= 0.0) {
    throw FieldError(std::string(what) + " must be finite and positive, got " + show(slope));
  }
}

Rational finite_rational(double value, const char* what) {
  if (!std::isfinite(value))
    throw FieldError(std::string(what) + " must be finite, got " + show(value));
  return to_rational(value);
}

// The safe-side double cone of `exact`; on failure the message starts with `where` (when
// given: a constant field's option or file says where it is).
Cone kernel_cone_of(const ExactCone& exact, const std::string& where = "") {
  try {
    return kernel_cone(exact);
  } catch (const FieldError& e) {
    if (where.empty()) throw;
    throw FieldError(where + ": " + e.what());
  }
}

Rational positive(const Rational& value, const std::string& what) {
  if (value <= 0) {
    throw FieldError(what + " must be positive, got " + exact_number_text(value));
  }
  return value;
}

// One cone everywhere and at all times, rounded once.
class ConstantCone final : public ConeField {
 public:
  ConstantCone(Cone cone, std::string description)
      : cone_(cone), description_(std::move(description)) {}
  Cone at(int, std::span<const double>, double) const override { return cone_; }
  std::optional<Cone> loosest_cone(int, std::span<const double>, double, double) const override {
    return cone_;
  }
  std::optional<Cone> tightest_cone(int, std::span<const double>, double, double) const override {
    return cone_;
  }
  std::optional<double> slope_lipschitz() const override { return 0.0; }
  std::optional<std::pair<double, double>> slope_bounds() const override {
    if (!cone_.isotropic) return std::nullopt;
    const double s = cone_.slope / cone_.speed;  // approximate (a report figure)
    return std::make_pair(s, s);
  }
  std::string description() const override { return description_; }

 private:
  Cone cone_;
  std::string description_;
};

class PerVertexCone final : public ConeField {
 public:
  explicit PerVertexCone(std::vector<Cone> cones) : cones_(std::move(cones)) {}
  Cone at(int vertex, std::span<const double>, double) const override {
    return cones_.at(static_cast<std::size_t>(vertex));
  }
  std::optional<Cone> loosest_cone(int vertex, std::span<const double>, double,
                                   double) const override {
    return cones_.at(static_cast<std::size_t>(vertex));
  }
  std::optional<Cone> tightest_cone(int vertex, std::span<const double>, double,
                                    double) const override {
    return cones_.at(static_cast<std::size_t>(vertex));
  }
  std::string description() const override { return "per-vertex slopes"; }

 private:
  std::vector<Cone> cones_;
};

std::vector<Rational> exact_point(std::span<const double> x) {
  std::vector<Rational> out;
  out.reserve(x.size());
  for (const double xi : x) out.push_back(finite_rational(xi, "a field's point"));
  return out;
}

// A named field that varies: evaluated exactly at every call (the pitcher asks once per
// front vertex it creates, and during the apex search of time-dependent fields).
class NamedField final : public ConeField {
 public:
  NamedField(FieldSpec spec, std::optional<double> lipschitz)
      : spec_(std::move(spec)), lipschitz_(lipschitz) {}
  Cone at(int vertex, std::span<const double> x, double t) const override {
    const std::vector<Rational> point = exact_point(x);
    return rounded(exact_cone(spec_, point, finite_rational(t, "a field's time"), vertex), vertex);
  }
  std::optional<Cone> loosest_cone(int vertex, std::span<const double> x, double t_low,
                                   double t_high) const override {
    if (!spec_.depends_on_time()) return at(vertex, x, t_low);
    if (!(std::isfinite(t_low) && std::isfinite(t_high) && t_low <= t_high)) {
      const auto& p = spec_.parameters;  // pulse, at any time: S0 (1 + |A|)
      return loose_kernel_cone(ExactCone::from_slope(p[0] * (1 + abs(p[1]))));
    }
    const std::vector<Rational> point = exact_point(x);
    return loose_kernel_cone(
        loosest_exact_cone(spec_, point, to_rational(t_low), to_rational(t_high), vertex));
  }
  std::optional<Cone> tightest_cone(int vertex, std::span<const double> x, double t_low,
                                    double) const override {
    if (!spec_.depends_on_time()) return at(vertex, x, t_low);
    // pulse, at any time: S0 (1 - |A|) (|A| < 1), rounded to the stricter double cone.
    const auto& p = spec_.parameters;
    return rounded(ExactCone::from_slope(p[0] * (1 - abs(p[1]))), vertex);
  }
  std::optional<double> slope_lipschitz() const override { return lipschitz_; }
  std::string description() const override { return spec_.text; }

 private:
  Cone rounded(const ExactCone& exact, int vertex) const {
    return kernel_cone_of(exact, "field " + spec_.text + " at vertex " + std::to_string(vertex));
  }
  FieldSpec spec_;
  std::optional<double> lipschitz_;
};

// Lipschitz constants in space of the slope, rounded up (pi < 355/113, sqrt(3) < 1.7321).
std::optional<double> lipschitz_of(const FieldSpec& spec) {
  const auto& p = spec.parameters;
  Rational bound;
  switch (spec.kind) {
    case FieldSpec::Kind::ramp:
      bound = abs(p[1]);
      break;
    case FieldSpec::Kind::layered:
      bound = Rational(3, 2) * abs(Rational(p[1] - p[0])) / p[3];
      break;
    case FieldSpec::Kind::sine:
      bound = p[0] * abs(p[1]) * 2 * Rational(355, 113) * abs(p[2]) * Rational(17321, 10000);
      break;
    case FieldSpec::Kind::pulse:
    case FieldSpec::Kind::aniso:
      bound = 0;
      break;
  }
  return field_detail::double_above(bound);
}

}  // namespace

std::unique_ptr<ConeField> constant_slope_field(const Rational& slope) {
  const Cone cone = kernel_cone_of(ExactCone::from_slope(positive(slope, "slope")));
  return std::make_unique<ConstantCone>(cone, "slope " + exact_number_text(slope));
}

std::unique_ptr<ConeField> constant_slope_field(double slope) {
  return constant_slope_field(finite_rational(slope, "slope"));
}

std::unique_ptr<ConeField> wave_speed_field(const Rational& speed) {
  const Cone cone = kernel_cone_of(ExactCone::from_wave_speed(positive(speed, "wave speed")));
  return std::make_unique<ConstantCone>(cone, "wave speed " + exact_number_text(speed));
}

std::unique_ptr<ConeField> wave_speed_field(double speed) {
  return wave_speed_field(finite_rational(speed, "wave speed"));
}

std::unique_ptr<ConeField> per_vertex_slope_field(std::span<const Rational> slopes) {
  std::vector<Cone> cones;
  cones.reserve(slopes.size());
  for (std::size_t v = 0; v < slopes.size(); ++v) {
    const std::string what = "the slope of vertex " + std::to_string(v);
    cones.push_back(kernel_cone_of(ExactCone::from_slope(positive(slopes[v], what)),
                                   "vertex " + std::to_string(v)));
  }
  return std::make_unique<PerVertexCone>(std::move(cones));
}

std::unique_ptr<ConeField> per_vertex_slope_field(const std::vector<double>& slopes) {
  std::vector<Rational> exact;
  exact.reserve(slopes.size());
  for (const double s : slopes) exact.push_back(finite_rational(s, "every per-vertex slope"));
  return per_vertex_slope_field(std::span<const Rational>(exact));
}

std::unique_ptr<ConeField> named_field(const std::string& text) {
  FieldSpec spec = parse_field_spec(text);
  if (spec.kind == FieldSpec::Kind::aniso) {  // the same cone everywhere: rounded once
    const Cone cone = kernel_cone_of(exact_cone(spec, {}, Rational(0), 0), "field " + text);
    validate_cone(cone, 3);
    return std::make_unique<ConstantCone>(cone, text);
  }
  const std::optional<double> lipschitz = lipschitz_of(spec);
  return std::make_unique<NamedField>(std::move(spec), lipschitz);
}

std::string named_field_help() {
  return "  ramp:S0,K          slope S0 + K*x (Lipschitz |K|)\n"
         "  layered:S1,S2,X0,W slope S1 for x < X0 - W/2, S2 for x > X0 + W/2, smooth between\n"
         "  sine:S0,A,K        slope S0*(1 + A*sin(2*pi*K*(x+y+z))), |A| < 1\n"
         "  pulse:S0,A,W       slope S0*(1 + A*sin(W*t)) (time-dependent), |A| < 1\n"
         "  aniso:S,R,THETA    slope S along direction THETA (radians), S*R across it\n";
}

void validate_cone(const Cone& cone, int dimension) {
  if (dimension < 1 || dimension > 3) {
    throw FieldError("a cone is for space dimension 1, 2 or 3, not " + std::to_string(dimension));
  }
  require_slope(cone.slope, "cone slope");
  require_slope(cone.speed, "cone speed");
  if (cone.isotropic) return;
  for (double m : cone.metric) {
    if (!std::isfinite(m)) throw FieldError("cone metric entries must be finite");
  }
  // Positive definite iff every leading principal minor is positive (Sylvester). The minors
  // are exact rationals of the doubles: in doubles a product of tiny entries underflows to
  // 0 and one of huge entries overflows, and a difference of nearly equal products cancels,
  // so a rounded minor could accept a metric that is not positive definite (a cone that is
  // no cone) or refuse one that is.
  auto m = [&](int i, int j) { return to_rational(cone.metric[packed_index(i, j)]); };
  std::array<Rational, 3> minor;
  minor[0] = m(0, 0);
  minor[1] = m(0, 0) * m(1, 1) - m(0, 1) * m(0, 1);
  minor[2] = m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(1, 2)) -
             m(0, 1) * (m(0, 1) * m(2, 2) - m(1, 2) * m(0, 2)) +
             m(0, 2) * (m(0, 1) * m(1, 2) - m(1, 1) * m(0, 2));
  int first_bad = -1;
  bool negative_definite = true;  // (-1)^k minor_k > 0 for every k (Sylvester again)
  bool zero = true;
  for (int k = 0; k < dimension; ++k) {
    if (first_bad < 0 && minor[k] <= 0) first_bad = k;
    if ((k % 2 == 0 ? -minor[k] : minor[k]) <= 0) negative_definite = false;
    for (int i = 0; i <= k; ++i) zero = zero && cone.metric[packed_index(i, k)] == 0.0;
  }
  if (first_bad < 0) return;
  const std::string kind = zero                        ? "the zero matrix"
                           : negative_definite         ? "negative definite"
                           : minor[dimension - 1] != 0 ? "indefinite"
                                                       : "singular";
  throw FieldError("cone metric is not positive definite (" + kind +
                   "): its leading principal minor " + std::to_string(first_bad + 1) + " of " +
                   std::to_string(dimension) + " is " + approximate_decimal(minor[first_bad], 6) +
                   ", not > 0");
}

}  // namespace tents
