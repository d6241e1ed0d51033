// Differential target for the certifier's own cone test (verify/certify/src/cone_test.hpp:
// the normal by cofactors) against the kernel's face_is_causal (causal_face.hpp: adj(Dm) b),
// on faces in dims 1..3 with 1..n+1 valid cones (isotropic or M = L L^T), double and
// rational inputs. Also checked against a rational reference (g = Dm^-1 b by Gauss-Jordan):
// the side above, the slope ratio's bounds and its correct rounding, and --lipschitz,
// whose reference squares sqrt(H) + L sqrt(D) <= m in another order than the certifier.
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>

#include "check.hpp"
#include "cone_test.hpp"
#include "configurations.hpp"
#include "exact_reference.hpp"
#include "tents/field/cone_field.hpp"
#include "tents/predicates/causal_face.hpp"
#include "tents/predicates/orientation.hpp"

namespace {

using namespace tents;
using tents::fuzz::require;
using tents::verify::detail::ConeFace;
using tents::verify::detail::ConeTest;
using tents::verify::detail::Lipschitz;

constexpr double kMax = std::numeric_limits<double>::max();

template <int Dim>
Cone fuzz_cone(fuzz::FuzzInput& in) {
  Cone cone;
  const int kind = in.byte() % 4;
  if (kind == 0) {
    cone.speed = in.any_double();
    cone.slope = in.any_double();
  } else {
    cone.speed = kind == 1 ? 1.0 : in.unit_range(0.01, 10);
    cone.slope = in.unit_range(0.01, 10);
  }
  cone.isotropic = in.flag();
  if (!cone.isotropic) {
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

// A Lipschitz constant: none, 0, small dyadics, decimals that are not doubles, any double.
std::optional<Rational> fuzz_lipschitz(fuzz::FuzzInput& in) {
  switch (in.byte() % 6) {
    case 0:
    case 1:
      return std::nullopt;
    case 2:
      return Rational(0);
    case 3:
      return Rational(in.range(0, 64), 16);
    case 4:
      return Rational(in.range(0, 1000), 999);  // rarely a double
    default: {
      const double d = std::fabs(in.any_double());
      if (!std::isfinite(d)) return std::nullopt;
      return to_rational(d);
    }
  }
}

// sign(sqrt(h) + l sqrt(d) - m) for h, d, l, m >= 0, by u^2 - m^2 = P + sqrt(Q) with
// P = h + l^2 d - m^2 and Q = 4 l^2 h d (the certifier squares C - A - B instead).
int sum_of_roots_sign(const Rational& h, const Rational& l, const Rational& d, const Rational& m) {
  const Rational p = h + l * l * d - m * m;
  const Rational q4 = 4 * l * l * h * d;
  if (p >= 0) return p > 0 || q4 > 0 ? 1 : 0;
  return fuzz::sign_of(Rational(q4 - p * p));
}

template <int Dim>
struct Reference {
  bool regular = false;         // det(Dm) != 0
  std::vector<Rational> h;      // g^T M_v g per vertex
  std::vector<Rational> sigma;  // slope_v / speed_v
  Rational diameter2;           // the largest squared space distance
  Rational plain_ratio2;        // max_v h_v / sigma_v^2
  bool plain_causal = false;
};

template <int Dim>
Reference<Dim> reference(const FaceCoordinates<Dim, Rational>& face,
                         const std::vector<BasicCone<Rational>>& cones) {
  Reference<Dim> r;
  fuzz::RationalMatrix dm(Dim, std::vector<Rational>(Dim));
  std::vector<Rational> rise(Dim);
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) dm[i][j] = face.space[i + 1][j] - face.space[0][j];
    rise[i] = face.time[i + 1] - face.time[0];
  }
  fuzz::RationalMatrix inverse;
  r.regular = fuzz::reference_inverse(dm, &inverse);
  std::vector<Rational> g(Dim, Rational(0));
  for (int i = 0; i < Dim && r.regular; ++i) {
    for (int j = 0; j < Dim; ++j) g[i] += inverse[i][j] * rise[j];
  }
  r.plain_causal = r.regular;
  r.plain_ratio2 = 0;
  for (int v = 0; v <= Dim; ++v) {
    const BasicCone<Rational>& c = cones.size() == 1 ? cones[0] : cones[v];
    Rational quadratic(0);
    for (int i = 0; i < Dim; ++i) {
      for (int j = 0; j < Dim; ++j) {
        const Rational m = c.isotropic ? Rational(i == j ? 1 : 0)
                                       : c.metric[packed_index(std::min(i, j), std::max(i, j))];
        quadratic += g[i] * m * g[j];
      }
    }
    r.h.push_back(quadratic);
    r.sigma.push_back(c.slope / c.speed);
    const Rational ratio2 = quadratic / (r.sigma.back() * r.sigma.back());
    r.plain_ratio2 = std::max(r.plain_ratio2, ratio2);
    if (ratio2 > 1) r.plain_causal = false;
  }
  r.diameter2 = 0;
  for (int a = 0; a <= Dim; ++a) {
    for (int b = a + 1; b <= Dim; ++b) {
      Rational d2(0);
      for (int j = 0; j < Dim; ++j) {
        const Rational d = face.space[a][j] - face.space[b][j];
        d2 += d * d;
      }
      r.diameter2 = std::max(r.diameter2, d2);
    }
  }
  return r;
}

// sign(ratio - x) of the reference, x >= 0 exact; the ratio is capped at the largest double.
template <int Dim>
int reference_compare(const Reference<Dim>& r, const std::optional<Rational>& lipschitz,
                      const Rational& x) {
  if (!lipschitz) return fuzz::sign_of(Rational(r.plain_ratio2 - x * x));
  const Rational m = *std::min_element(r.sigma.begin(), r.sigma.end());
  const Rational& l = *lipschitz;
  if (l * l * r.diameter2 >= m * m) return fuzz::sign_of(Rational(to_rational(kMax) - x));
  // max_v sqrt(h_v) / (m - l sqrt(D)) vs x: sqrt(h_v) + x l sqrt(D) vs x m.
  int result = -1;
  for (const Rational& h : r.h) {
    result = std::max(result, sum_of_roots_sign(h, x * l, r.diameter2, x * m));
  }
  return result;
}

template <int Dim>
bool reference_causal(const Reference<Dim>& r, const std::optional<Rational>& lipschitz) {
  if (!r.regular) return false;
  if (!lipschitz) return r.plain_causal;
  return reference_compare(r, lipschitz, Rational(1)) <= 0;
}

// The midpoint of two adjacent doubles, exactly.
Rational midpoint(double a, double b) {
  return (to_rational(a) + to_rational(b)) / 2;
}

template <int Dim, class Input>
void check_certifier(const ConeFace<Dim, Input>& face, const Lipschitz* l, const Reference<Dim>& r,
                     const std::optional<Rational>& lipschitz, const char* which) {
  const ConeTest t = verify::detail::test_face<Dim>(face, l);
  require(t.causal == reference_causal(r, lipschitz), which);
  require(t.vertical == !r.regular, "cone_test: vertical disagrees with det(Dm) = 0");
  if (t.vertical) return;
  const double ratio = verify::detail::rounded_ratio<Dim>(face, l, t.ratio);
  require(t.ratio.lo <= ratio && ratio <= t.ratio.hi, "cone_test: ratio outside its bounds");
  require(ratio >= 0 && ratio <= kMax, "cone_test: ratio out of range");
  // Correctly rounded (capped at the largest double): the ratio is on the right side of
  // both midpoints.
  if (ratio < kMax) {
    require(reference_compare(r, lipschitz, midpoint(ratio, std::nextafter(ratio, kMax))) <= 0,
            "rounded_ratio: too small");
  }
  if (ratio > 0) {
    require(reference_compare(r, lipschitz, midpoint(std::nextafter(ratio, 0.0), ratio)) >= 0,
            "rounded_ratio: too large");
  }
  require(verify::detail::compare_ratio<Dim>(face, l, ratio) ==
              reference_compare(r, lipschitz, to_rational(ratio)),
          "compare_ratio disagrees with the reference");
  require(!t.causal || ratio <= 1.0, "a causal face with a ratio above 1");
}

template <int Dim>
void run(fuzz::FuzzInput& in) {
  const int cone_count = in.range(1, Dim + 1);
  std::vector<Cone> cones;
  for (int c = 0; c < cone_count; ++c) cones.push_back(fuzz_cone<Dim>(in));
  for (const Cone& c : cones) {
    try {
      validate_cone(c, Dim);  // the certifier rejects the others (prepare.cpp)
    } catch (const FieldError&) {
      return;
    }
  }
  const std::optional<Rational> lipschitz = fuzz_lipschitz(in);
  const std::vector<double> flat = fuzz::fuzz_points(in, Dim + 1, Dim + 1);
  FaceCoordinates<Dim, double> face{};
  for (int i = 0; i <= Dim; ++i) {
    for (int j = 0; j < Dim; ++j) face.space[i][j] = flat[i * (Dim + 1) + j];
    face.time[i] = flat[i * (Dim + 1) + Dim];
  }
  if (in.flag()) {  // on the first cone's boundary along a fixed direction, up to rounding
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
  ConeFace<Dim, double> quick;
  for (int i = 0; i <= Dim; ++i) {
    for (int j = 0; j < Dim; ++j) quick.points[i][j] = face.space[i][j];
    quick.points[i][Dim] = face.time[i];
    quick.cones[i] = cones[std::min<int>(i, cone_count - 1)];
  }
  std::vector<Cone> face_cones(quick.cones.begin(), quick.cones.end());
  const std::optional<Lipschitz> l =
      lipschitz ? std::optional<Lipschitz>(Lipschitz(*lipschitz)) : std::nullopt;
  const Lipschitz* lp = l ? &*l : nullptr;

  std::vector<double> inputs;
  for (const auto& p : quick.points) inputs.insert(inputs.end(), p.begin(), p.end());
  if (!fuzz::all_finite(inputs)) {
    fuzz::require_rejected([&] { (void)verify::detail::test_face<Dim>(quick, lp); },
                           "cone_test decides a non-finite input");
    return;
  }

  // The kernel's formulation, on the same face and cones.
  const bool kernel = face_is_causal<Dim, double, double>(face, std::span<const Cone>(face_cones));
  const ConeTest mine = verify::detail::test_face<Dim>(quick, nullptr);
  require(mine.causal == kernel, "cone_test and face_is_causal disagree (doubles)");

  FaceCoordinates<Dim, Rational> exact_face;
  ConeFace<Dim, Rational> slow;
  std::vector<BasicCone<Rational>> exact_cones;
  for (int i = 0; i <= Dim; ++i) {
    for (int j = 0; j < Dim; ++j) exact_face.space[i][j] = to_rational(face.space[i][j]);
    exact_face.time[i] = to_rational(face.time[i]);
    for (int j = 0; j <= Dim; ++j) slow.points[i][j] = to_rational(quick.points[i][j]);
    const Cone& c = quick.cones[i];
    BasicCone<Rational>& e = slow.cones[i];
    e.speed = to_rational(c.speed);
    e.slope = to_rational(c.slope);
    e.isotropic = c.isotropic;
    for (int k = 0; k < 6; ++k) e.metric[k] = to_rational(c.metric[k]);
    exact_cones.push_back(e);
  }
  const bool kernel_exact = face_is_causal<Dim, Rational, Rational>(
      exact_face, std::span<const BasicCone<Rational>>(exact_cones));
  require(kernel_exact == kernel, "face_is_causal: doubles and rationals disagree");
  require(verify::detail::test_face<Dim>(slow, nullptr).causal == kernel,
          "cone_test and face_is_causal disagree (rationals)");

  // The side above: side(f_0 + e_t) of causality.cpp, exactly.
  if (mine.causal) {
    SimplexPoints<Dim + 1, Rational> p;
    for (int i = 0; i <= Dim; ++i) {
      for (int j = 0; j <= Dim; ++j) p[i][j] = slow.points[i][j];
    }
    p[Dim + 1] = p[0];
    p[Dim + 1][Dim] += 1;
    require(mine.up == orientation_sign<Dim + 1>(p), "cone_test: wrong side above");
  }

  const Reference<Dim> r = reference<Dim>(exact_face, exact_cones);
  check_certifier<Dim>(quick, nullptr, r, std::nullopt, "cone_test (doubles) vs the reference");
  check_certifier<Dim>(slow, nullptr, r, std::nullopt, "cone_test (rationals) vs the reference");
  if (lipschitz) {
    check_certifier<Dim>(quick, lp, r, lipschitz, "--lipschitz (doubles) vs the reference");
    check_certifier<Dim>(slow, lp, r, lipschitz, "--lipschitz (rationals) vs the reference");
    const bool strict = verify::detail::test_face<Dim>(quick, lp).causal;
    require(!strict || kernel, "causal under --lipschitz but not at the vertices' own cones");
    bool isotropic = true;
    for (const Cone& c : face_cones) isotropic = isotropic && c.isotropic;
    if (isotropic && *lipschitz == 0) {
      require(strict == kernel, "--lipschitz 0 with isotropic cones is not the plain test");
    }
  }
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
