#include "tents/field/cone_field.hpp"

#include <array>
#include <cmath>
#include <sstream>

#include "tents/number/parse.hpp"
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

class ConstantCone final : public ConeField {
 public:
  ConstantCone(Cone cone, std::string description, double slope)
      : cone_(cone), description_(std::move(description)), slope_(slope) {}
  Cone at(int, std::span<const double>, double) const override { return cone_; }
  std::optional<double> slope_lipschitz() const override { return 0.0; }
  std::optional<std::pair<double, double>> slope_bounds() const override {
    return std::make_pair(slope_, slope_);
  }
  std::string description() const override { return description_; }

 private:
  Cone cone_;
  std::string description_;
  double slope_;
};

class PerVertexSlope final : public ConeField {
 public:
  explicit PerVertexSlope(std::vector<double> slopes) : slopes_(std::move(slopes)) {}
  Cone at(int vertex, std::span<const double>, double) const override {
    return Cone::from_slope(slopes_.at(static_cast<std::size_t>(vertex)));
  }
  std::string description() const override { return "per-vertex slopes"; }

 private:
  std::vector<double> slopes_;
};

// A scalar slope as a function of position and time.
class ScalarSlopeField final : public ConeField {
 public:
  using Function = double (*)(const double* parameters, std::span<const double> x, double t);
  ScalarSlopeField(Function f, std::vector<double> parameters, double lipschitz, std::string name)
      : f_(f), parameters_(std::move(parameters)), lipschitz_(lipschitz), name_(std::move(name)) {}
  Cone at(int vertex, std::span<const double> x, double t) const override {
    const double slope = f_(parameters_.data(), x, t);
    if (!std::isfinite(slope) || slope <= 0.0) {
      std::ostringstream message;
      message.precision(17);
      message << "field " << name_ << " gives slope " << slope << " at vertex " << vertex
              << " (x0 = " << x[0] << ", t = " << t << "); slopes must be finite and positive";
      throw FieldError(message.str());
    }
    return Cone::from_slope(slope);
  }
  std::optional<double> slope_lipschitz() const override { return lipschitz_; }
  std::string description() const override { return name_; }

 private:
  Function f_;
  std::vector<double> parameters_;
  double lipschitz_;
  std::string name_;
};

class AnisotropicField final : public ConeField {
 public:
  AnisotropicField(Cone cone, std::string name) : cone_(cone), name_(std::move(name)) {}
  Cone at(int, std::span<const double>, double) const override { return cone_; }
  std::optional<double> slope_lipschitz() const override { return 0.0; }
  std::string description() const override { return name_; }

 private:
  Cone cone_;
  std::string name_;
};

std::vector<double> parse_parameters(const std::string& list, std::size_t count,
                                     const std::string& name) {
  std::vector<double> values;
  std::stringstream stream(list);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const auto v = parse_double(item);
    if (!v) throw FieldError("field " + name + ": '" + item + "' is not a number");
    values.push_back(*v);
  }
  if (values.size() != count) {
    throw FieldError("field " + name + " takes " + std::to_string(count) + " parameters, got " +
                     std::to_string(values.size()));
  }
  return values;
}

double ramp(const double* p, std::span<const double> x, double) {
  return p[0] + p[1] * x[0];
}
double layered(const double* p, std::span<const double> x, double) {
  const double s = std::clamp((x[0] - p[2]) / p[3] + 0.5, 0.0, 1.0);
  return p[0] + (p[1] - p[0]) * s * s * (3.0 - 2.0 * s);
}
double sine(const double* p, std::span<const double> x, double) {
  double phase = 0.0;
  for (double xi : x) phase += xi;
  return p[0] * (1.0 + p[1] * std::sin(2.0 * M_PI * p[2] * phase));
}
double pulse(const double* p, std::span<const double>, double t) {
  return p[0] * (1.0 + p[1] * std::sin(p[2] * t));
}

}  // namespace

std::unique_ptr<ConeField> constant_slope_field(double slope) {
  require_slope(slope, "slope");
  return std::make_unique<ConstantCone>(Cone::from_slope(slope), "slope " + show(slope), slope);
}

std::unique_ptr<ConeField> wave_speed_field(double speed) {
  require_slope(speed, "wave speed");
  return std::make_unique<ConstantCone>(Cone::from_wave_speed(speed), "wave speed " + show(speed),
                                        1.0 / speed);
}

std::unique_ptr<ConeField> per_vertex_slope_field(std::vector<double> slopes) {
  for (double s : slopes) require_slope(s, "every per-vertex slope");
  return std::make_unique<PerVertexSlope>(std::move(slopes));
}

std::unique_ptr<ConeField> named_field(const std::string& spec) {
  const auto colon = spec.find(':');
  const std::string name = spec.substr(0, colon);
  const std::string list = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (name == "ramp") {
    auto p = parse_parameters(list, 2, name);
    require_slope(p[0], "ramp: S0");
    return std::make_unique<ScalarSlopeField>(ramp, p, std::fabs(p[1]), spec);
  }
  if (name == "layered") {
    auto p = parse_parameters(list, 4, name);
    require_slope(p[0], "layered: S1");
    require_slope(p[1], "layered: S2");
    require_slope(p[3], "layered: W");
    return std::make_unique<ScalarSlopeField>(layered, p, 1.5 * std::fabs(p[1] - p[0]) / p[3],
                                              spec);
  }
  if (name == "sine") {
    auto p = parse_parameters(list, 3, name);
    require_slope(p[0], "sine: S0");
    if (!(std::fabs(p[1]) < 1.0)) throw FieldError("sine: |A| must be below 1");
    return std::make_unique<ScalarSlopeField>(
        sine, p, p[0] * std::fabs(p[1]) * 2.0 * M_PI * std::fabs(p[2]) * std::sqrt(3.0), spec);
  }
  if (name == "pulse") {
    auto p = parse_parameters(list, 3, name);
    require_slope(p[0], "pulse: S0");
    if (!(std::fabs(p[1]) < 1.0)) throw FieldError("pulse: |A| must be below 1");
    return std::make_unique<ScalarSlopeField>(pulse, p, 0.0, spec);
  }
  if (name == "aniso") {
    auto p = parse_parameters(list, 3, name);
    require_slope(p[0], "aniso: S");
    require_slope(p[1], "aniso: R");
    // g^T M g <= S^2 with M = R(theta) diag(1, 1/R^2) R(theta)^T in the x-y plane and 1 on z.
    const double c = std::cos(p[2]), s = std::sin(p[2]);
    const double across = 1.0 / (p[1] * p[1]);
    Cone cone = Cone::from_slope(p[0]);
    cone.isotropic = false;
    cone.metric = {
        c * c + across * s * s, c * s * (1.0 - across), s * s + across * c * c, 0.0, 0.0, 1.0};
    validate_cone(cone, 3);
    return std::make_unique<AnisotropicField>(cone, spec);
  }
  throw FieldError("unknown field '" + name + "' (known: ramp, layered, sine, pulse, aniso)");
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
