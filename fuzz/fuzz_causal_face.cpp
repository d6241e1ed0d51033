// Differential target for face_is_causal (dims 1..3) with isotropic and anisotropic cones.
// Reference: the face's time gradient g = Dm^-1 b by Gauss-Jordan over rationals, and
// speed^2 g^T M g <= slope^2 at every cone (the definition, not the kernel's
// division-free margin). Checked: the public double predicate, its Rational instantiation,
// and the filter stage alone (determinant and margins: no wrong certain sign, bounds hold).
// Cones that validate_cone rejects are skipped: the kernel only pitches with valid cones.
#include <span>
#include <stdexcept>

#include "check.hpp"
#include "configurations.hpp"
#include "exact_reference.hpp"
#include "tents/field/cone_field.hpp"
#include "tents/predicates/causal_face.hpp"

namespace {

using namespace tents;
using tents::fuzz::require;

// A cone from the bytes: mostly valid, sometimes deliberately not (then skipped).
template <int Dim>
Cone fuzz_cone(fuzz::FuzzInput& in) {
  Cone cone;
  const int kind = in.byte() % 4;
  if (kind == 0) {  // anything
    cone.speed = in.any_double();
    cone.slope = in.any_double();
  } else {
    cone.speed = kind == 1 ? 1.0 : in.unit_range(0.01, 10);
    cone.slope = in.unit_range(0.01, 10);
  }
  cone.isotropic = in.flag();
  if (!cone.isotropic) {
    // M = L L^T with L lower triangular: positive definite unless L is singular.
    double l[3][3] = {};
    for (int i = 0; i < Dim; ++i) {
      for (int j = 0; j <= i; ++j) l[i][j] = kind == 0 ? in.any_double() : in.unit_range(-2, 2);
    }
    for (int j = 0; j < Dim; ++j) {
      for (int i = 0; i <= j; ++i) {
        double m = 0;
        for (int k = 0; k < Dim; ++k) m += l[i][k] * l[j][k];
        cone.metric[packed_index(i, j)] = m;
      }
    }
  }
  return cone;
}

template <int Dim>
void run(fuzz::FuzzInput& in) {
  const int cone_count = in.range(1, Dim + 1);
  std::vector<Cone> cones;
  for (int c = 0; c < cone_count; ++c) cones.push_back(fuzz_cone<Dim>(in));
  for (const Cone& c : cones) {
    try {
      validate_cone(c, Dim);
    } catch (const FieldError&) {
      return;
    }
  }
  const std::vector<double> flat = fuzz::fuzz_points(in, Dim + 1, Dim + 1);
  FaceCoordinates<Dim, double> face{};
  for (int i = 0; i <= Dim; ++i) {
    for (int j = 0; j < Dim; ++j) face.space[i][j] = flat[i * (Dim + 1) + j];
    face.time[i] = flat[i * (Dim + 1) + Dim];
  }
  // Times on the first cone's boundary along a fixed unit direction, up to rounding: the
  // hard cases for the filter.
  if (in.flag()) {
    static constexpr double kUnit[][3] = {
        {1, 0, 0}, {0.6, 0.8, 0}, {0, 0.6, 0.8}, {0.48, 0.6, 0.64}};
    const auto& u = kUnit[in.byte() % 4];
    const double rate = cones[0].slope / cones[0].speed;
    for (int i = 1; i <= Dim; ++i) {
      double rise = 0;
      for (int j = 0; j < Dim; ++j) rise += u[j] * (face.space[i][j] - face.space[0][j]);
      face.time[i] = face.time[0] + rate * rise;
    }
  }
  // The values the predicate sees (the boundary case above replaces the fuzzed times).
  std::vector<double> inputs;
  for (int i = 0; i <= Dim; ++i) {
    inputs.insert(inputs.end(), face.space[i].begin(), face.space[i].end());
    inputs.push_back(face.time[i]);
  }
  if (!fuzz::all_finite(inputs)) {
    for (const double v : inputs) require(std::isfinite(v) || Dyadic(v).overflow(), "Dyadic(inf)");
    fuzz::require_rejected(
        [&] { (void)face_is_causal<Dim, double, double>(face, std::span<const Cone>(cones)); },
        "face_is_causal decides a non-finite input");
    return;
  }

  // Reference.
  fuzz::RationalMatrix dm(Dim, std::vector<Rational>(Dim));
  std::vector<Rational> rise(Dim);
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) {
      dm[i][j] = to_rational(face.space[i + 1][j]) - to_rational(face.space[0][j]);
    }
    rise[i] = to_rational(face.time[i + 1]) - to_rational(face.time[0]);
  }
  const Rational det = fuzz::reference_determinant(dm);
  fuzz::RationalMatrix inverse;
  const bool regular = fuzz::reference_inverse(dm, &inverse);
  require(regular == (det != 0), "reference: inverse and determinant disagree");
  std::vector<Rational> g(Dim, Rational(0));
  for (int i = 0; i < Dim && regular; ++i) {
    for (int j = 0; j < Dim; ++j) g[i] += inverse[i][j] * rise[j];
  }
  bool expected = regular;
  const FaceGradient<Filtered, Dim> quick = face_gradient<Filtered, Dim>(face);
  fuzz::check_filter_bound(quick.det, det);
  std::vector<BasicCone<Rational>> exact_cones;
  for (const Cone& c : cones) {
    BasicCone<Rational> e;
    e.speed = to_rational(c.speed);
    e.slope = to_rational(c.slope);
    e.isotropic = c.isotropic;
    for (int i = 0; i < 6; ++i) e.metric[i] = to_rational(c.metric[i]);
    exact_cones.push_back(e);
    Rational quadratic(0);
    for (int i = 0; i < Dim; ++i) {
      for (int j = 0; j < Dim; ++j) {
        const Rational m = c.isotropic ? Rational(i == j ? 1 : 0) : e.metric[packed_index(i, j)];
        quadratic += g[i] * m * g[j];
      }
    }
    const Rational bound = e.slope * e.slope;
    const Rational used = e.speed * e.speed * quadratic;
    if (regular && used > bound) expected = false;
    // The kernel's margin is det^2 (bound - used): same sign, checked against the filter.
    if (regular) fuzz::check_filter_bound(cone_margin(quick, c), det * det * (bound - used));
  }
  const bool answer = face_is_causal<Dim, double, double>(face, std::span<const Cone>(cones));
  require(answer == expected, "face_is_causal (doubles) disagrees with the reference");

  FaceCoordinates<Dim, Rational> exact_face;
  for (int i = 0; i <= Dim; ++i) {
    for (int j = 0; j < Dim; ++j) exact_face.space[i][j] = to_rational(face.space[i][j]);
    exact_face.time[i] = to_rational(face.time[i]);
  }
  const bool exact_answer = face_is_causal<Dim, Rational, Rational>(
      exact_face, std::span<const BasicCone<Rational>>(exact_cones));
  require(exact_answer == expected, "face_is_causal (rationals) disagrees with the reference");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::FuzzInput in(data, size);
  switch (in.byte() % 3) {
    case 0:
      run<1>(in);
      break;
    case 1:
      run<2>(in);
      break;
    default:
      run<3>(in);
  }
  return 0;
}
