// Exactness of the predicates every lemma's check rests on: the filtered-then-exact
// predicates (filter, dyadic stage, rational fallback) must give the sign of the exact
// value. Each is compared with two rational evaluations: the same formula template run with
// Rational (orientation_determinant<Rational>, face_gradient<Rational> + cone_margin,
// scaled_barycentric_gradients<Rational>) and an independent one (Gaussian elimination over
// the rationals: the determinant, the face gradient g solving D g = b, the barycentric
// gradients as columns of E^-1). Inputs: random doubles of every magnitude (moderate, full
// mantissas, huge 2^400+, tiny 2^-500-, subnormal), near-degenerate configurations (a point
// moved by a few ulps off the affine hull of the others, or exactly on it), faces built on a
// cone and moved by a few ulps, near-right triangles and tetrahedra moved by a few ulps.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <array>
#include <cmath>
#include <optional>
#include <sstream>

#include "tents/number/format.hpp"
#include "tents/predicates/acute.hpp"
#include "tents/predicates/causal_face.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents::properties {
namespace {

template <int N>
using RationalMatrix = std::array<std::array<Rational, N>, N>;

template <int N>
Rational gauss_determinant(RationalMatrix<N> m) {
  Rational det = 1;
  for (int c = 0; c < N; ++c) {
    int pivot = -1;
    for (int r = c; r < N && pivot < 0; ++r) {
      if (m[r][c] != 0) pivot = r;
    }
    if (pivot < 0) return 0;
    if (pivot != c) {
      std::swap(m[pivot], m[c]);
      det = -det;
    }
    det *= m[c][c];
    for (int r = c + 1; r < N; ++r) {
      const Rational factor = m[r][c] / m[c][c];
      for (int k = c; k < N; ++k) m[r][k] -= factor * m[c][k];
    }
  }
  return det;
}

// x with m x = b (m non-singular).
template <int N>
std::array<Rational, N> gauss_solve(RationalMatrix<N> m, std::array<Rational, N> b) {
  for (int c = 0; c < N; ++c) {
    int pivot = c;
    while (m[pivot][c] == 0) ++pivot;
    std::swap(m[pivot], m[c]);
    std::swap(b[pivot], b[c]);
    for (int r = 0; r < N; ++r) {
      if (r == c || m[r][c] == 0) continue;
      const Rational factor = m[r][c] / m[c][c];
      for (int k = c; k < N; ++k) m[r][k] -= factor * m[c][k];
      b[r] -= factor * b[c];
    }
  }
  std::array<Rational, N> x{};
  for (int i = 0; i < N; ++i) x[i] = b[i] / m[i][i];
  return x;
}

enum class Regime { moderate, full, huge, tiny, subnormal };

// A double of the given magnitude regime; shrinks toward small moderate values.
rc::Gen<double> value_in(Regime regime) {
  auto mantissa = [](int lo_exp, int hi_exp) {
    return rc::gen::apply(
        [](std::uint64_t bits, int e, bool negative) {
          const double m = 1.0 + static_cast<double>(bits >> 12) * 0x1p-52;  // full 53 bits
          return (negative ? -1.0 : 1.0) * std::ldexp(m, e);
        },
        rc::gen::arbitrary<std::uint64_t>(), rc::gen::inRange(lo_exp, hi_exp),
        rc::gen::arbitrary<bool>());
  };
  switch (regime) {
    case Regime::moderate:
      return rc::gen::apply([](int k, int e) { return std::ldexp(double(k), e); },
                            rc::gen::inRange(-(1 << 20), 1 << 20), rc::gen::inRange(-20, 1));
    case Regime::full:
      return mantissa(-4, 5);
    case Regime::huge:
      return mantissa(400, 500);
    case Regime::tiny:
      return mantissa(-560, -480);
    case Regime::subnormal:
      return rc::gen::apply([](int k) { return std::ldexp(double(k), -1074); },
                            rc::gen::inRange(-(1 << 30), 1 << 30));
  }
  return rc::gen::just(0.0);
}

Regime pick_regime() {
  return *rc::gen::weightedElement<Regime>({{5, Regime::moderate},
                                            {4, Regime::full},
                                            {1, Regime::huge},
                                            {1, Regime::tiny},
                                            {1, Regime::subnormal}});
}

// x moved by `steps` ulps (toward +inf for steps > 0).
double nudge(double x, int steps) {
  for (int i = 0; i < std::abs(steps); ++i) x = std::nextafter(x, steps > 0 ? HUGE_VAL : -HUGE_VAL);
  return x;
}

std::string show_points(const auto& points) {
  std::ostringstream out;
  for (const auto& p : points) {
    out << "(";
    for (std::size_t j = 0; j < p.size(); ++j) out << (j ? ", " : "") << exact_decimal(p[j]);
    out << ") ";
  }
  return out.str();
}

// Dim + 1 points in R^Dim: random, or the last one near / on the affine hull of the others.
template <int Dim>
SimplexPoints<Dim, double> points(Regime regime) {
  SimplexPoints<Dim, double> p{};
  const auto gen = value_in(regime);
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) p[i][j] = *gen;
  }
  const int shape = *rc::gen::inRange(0, 3);
  if (shape == 0) {
    for (int j = 0; j < Dim; ++j) p[Dim][j] = *gen;
  } else {
    // p_Dim = p_0 + sum lambda_i (p_i - p_0), lambda_i = k/8: on the hull up to rounding
    // (exactly on it for small integer inputs); then a few ulps off it (shape 2).
    for (int j = 0; j < Dim; ++j) p[Dim][j] = p[0][j];
    for (int i = 1; i < Dim; ++i) {
      const double lambda = *rc::gen::inRange(-16, 17) / 8.0;
      for (int j = 0; j < Dim; ++j) p[Dim][j] += lambda * (p[i][j] - p[0][j]);
    }
    if (shape == 2) {
      const int j = *rc::gen::inRange(0, Dim);
      p[Dim][j] = nudge(p[Dim][j], *rc::gen::inRange(-3, 4));
    }
  }
  return p;
}

template <int Dim>
RationalMatrix<Dim> difference_rows(const SimplexPoints<Dim, double>& p) {
  RationalMatrix<Dim> m{};
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) m[i][j] = to_rational(p[i + 1][j]) - to_rational(p[0][j]);
  }
  return m;
}

template <int Dim>
void check_orientation(Regime regime) {
  const SimplexPoints<Dim, double> p = points<Dim>(regime);
  const int exact = gauss_determinant<Dim>(difference_rows<Dim>(p)).sign();
  const int formula = exact_sign(orientation_determinant<Rational, Dim>(p));
  RC_LOG() << "orientation " << Dim << "D: " << show_points(p) << "\n";
  RC_ASSERT(formula == exact);
  RC_ASSERT(orientation_sign<Dim>(p) == exact);
  const std::optional<int> quick = certain_sign(orientation_determinant<Filtered, Dim>(p));
  if (quick) RC_ASSERT(*quick == exact);
  const Dyadic dyadic = orientation_determinant<Dyadic, Dim>(p);
  if (!dyadic.overflow()) RC_ASSERT(dyadic.sign() == exact);
  RC_CLASSIFY(exact == 0, "degenerate");
  RC_CLASSIFY(!quick, "filter unsure");
}

Cone random_cone(int dim, Regime regime) {
  auto positive = [&] {
    double v = std::fabs(*value_in(*rc::gen::element(Regime::moderate, Regime::full, regime)));
    return v == 0.0 ? 1.0 : v;
  };
  Cone c;
  c.speed = *rc::gen::arbitrary<bool>() ? 1.0 : positive();
  c.slope = positive();
  if (dim >= 2 && *rc::gen::inRange(0, 3) == 0) {
    // M = L L^T + I with small integer L: symmetric positive definite, exact in doubles.
    std::array<std::array<double, 3>, 3> l{};
    for (auto& row : l) {
      for (double& x : row) x = *rc::gen::inRange(-4, 5);
    }
    c.isotropic = false;
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i <= j; ++i) {
        double m = i == j ? 1.0 : 0.0;
        for (int k = 0; k < 3; ++k) m += l[i][k] * l[j][k];
        c.metric[packed_index(i, j)] = m;
      }
    }
  }
  return c;
}

template <int Dim>
void check_causal_face(Regime regime) {
  FaceCoordinates<Dim, double> face{};
  face.space = points<Dim>(regime);
  const int count = *rc::gen::inRange(1, 4);
  std::vector<Cone> cones;
  for (int i = 0; i < count; ++i) cones.push_back(random_cone(Dim, regime));
  const auto time = value_in(regime);
  face.time[0] = *time;
  if (*rc::gen::inRange(0, 3) == 0) {
    for (int i = 1; i <= Dim; ++i) face.time[i] = *time;
  } else {
    // A gradient exactly on the first cone's boundary (up to rounding), then a few ulps.
    std::array<double, Dim> u{};
    for (double& x : u) x = *rc::gen::inRange(-8, 9);
    if (u[0] == 0.0) u[0] = 1.0;
    const Cone& c = cones[0];
    double quadratic = 0.0;
    for (int i = 0; i < Dim; ++i) {
      for (int j = 0; j < Dim; ++j) {
        const double m = c.isotropic ? (i == j ? 1.0 : 0.0) : c.metric[packed_index(i, j)];
        quadratic += u[i] * m * u[j];
      }
    }
    const double scale = c.slope / (c.speed * std::sqrt(quadratic));
    for (int i = 1; i <= Dim; ++i) {
      double t = face.time[0];
      for (int j = 0; j < Dim; ++j) t += scale * u[j] * (face.space[i][j] - face.space[0][j]);
      face.time[i] = t;
    }
    const int i = *rc::gen::inRange(0, Dim + 1);
    face.time[i] = nudge(face.time[i], *rc::gen::inRange(-3, 4));
    // Huge inputs can overflow the construction: such a time is replaced (inputs are finite).
    for (double& t : face.time) {
      if (!std::isfinite(t)) t = face.time[0];
    }
  }

  // Independent: g solves D g = b; causal iff det != 0 and speed^2 g^T M g <= slope^2.
  const RationalMatrix<Dim> d = difference_rows<Dim>(face.space);
  bool expected = gauss_determinant<Dim>(d) != 0;
  if (expected) {
    std::array<Rational, Dim> b{};
    for (int i = 0; i < Dim; ++i) b[i] = to_rational(face.time[i + 1]) - to_rational(face.time[0]);
    const auto g = gauss_solve<Dim>(d, b);
    for (const Cone& c : cones) {
      Rational quadratic = 0;
      for (int i = 0; i < Dim; ++i) {
        for (int j = 0; j < Dim; ++j) {
          const Rational m =
              c.isotropic ? Rational(i == j ? 1 : 0) : to_rational(c.metric[packed_index(i, j)]);
          quadratic += g[i] * m * g[j];
        }
      }
      const Rational speed = to_rational(c.speed), slope = to_rational(c.slope);
      expected = expected && speed * speed * quadratic <= slope * slope;
    }
  }
  const FaceGradient<Rational, Dim> exact = face_gradient<Rational, Dim>(face);
  bool formula = exact.det != 0;
  for (const Cone& c : cones) formula = formula && cone_margin(exact, c) >= 0;
  RC_LOG() << "causal face " << Dim << "D: space " << show_points(face.space) << " times "
           << show_points(std::array<std::array<double, Dim + 1>, 1>{face.time}) << "\n";
  RC_ASSERT(formula == expected);
  RC_ASSERT((face_is_causal<Dim, double, double>(face, cones)) == expected);
  RC_CLASSIFY(!expected, "non-causal face");
}

template <int Dim>
SimplexPoints<Dim, double> near_right(Regime regime) {
  // A corner: p_0 and p_0 + a_k e_k: every angle at p_0 (and in 3D the dihedral angles along
  // the edges at p_0) is exactly right; then one coordinate moved by a few ulps.
  SimplexPoints<Dim, double> p{};
  const auto gen = value_in(regime);
  for (int j = 0; j < Dim; ++j) p[0][j] = *gen;
  for (int k = 1; k <= Dim; ++k) {
    p[k] = p[0];
    const double step = std::ldexp(1.0 + *rc::gen::inRange(0, 8) / 8.0, *rc::gen::inRange(-2, 3));
    p[k][k - 1] += p[0][k - 1] == 0.0 ? step : step * std::fabs(p[0][k - 1]);
  }
  const int i = *rc::gen::inRange(0, Dim + 1), j = *rc::gen::inRange(0, Dim);
  p[i][j] = nudge(p[i][j], *rc::gen::inRange(-3, 4));
  return p;
}

template <int Dim>
void check_acute(Regime regime) {
  const SimplexPoints<Dim, double> p =
      *rc::gen::inRange(0, 2) ? near_right<Dim>(regime) : points<Dim>(regime);
  const RationalMatrix<Dim> e = difference_rows<Dim>(p);
  bool expected = gauss_determinant<Dim>(e) != 0;
  if (expected && Dim > 1) {
    // grad(lambda_k) = column k of E^-1 (k >= 1), grad(lambda_0) = -(their sum).
    std::array<std::array<Rational, Dim>, Dim + 1> grad{};
    for (int k = 1; k <= Dim; ++k) {
      std::array<Rational, Dim> unit{};
      unit[k - 1] = 1;
      grad[k] = gauss_solve<Dim>(e, unit);
      for (int j = 0; j < Dim; ++j) grad[0][j] -= grad[k][j];
    }
    for (int i = 0; i <= Dim; ++i) {
      for (int j = i + 1; j <= Dim; ++j) {
        Rational dot = 0;
        for (int k = 0; k < Dim; ++k) dot += grad[i][k] * grad[j][k];
        expected = expected && dot < 0;
      }
    }
  }
  RC_LOG() << "acute " << Dim << "D: " << show_points(p) << "\n";
  RC_ASSERT(is_acute<Dim>(p) == expected);
  RC_CLASSIFY(!expected, "not acute");
}

// One case checks every predicate in every dimension, all with inputs of one magnitude
// regime (mixing regimes inside one simplex is covered by `full` mantissas of 53 bits).
RC_GTEST_PROP(Exactness, FilteredAgreesWithExact, ()) {
  const Regime regime = pick_regime();
  RC_TAG(regime == Regime::moderate ? "moderate"
         : regime == Regime::full   ? "full mantissas"
         : regime == Regime::huge   ? "huge"
         : regime == Regime::tiny   ? "tiny"
                                    : "subnormal");
  check_orientation<1>(regime);
  check_orientation<2>(regime);
  check_orientation<3>(regime);
  check_orientation<4>(regime);
  check_causal_face<1>(regime);
  check_causal_face<2>(regime);
  check_causal_face<3>(regime);
  check_acute<1>(regime);
  check_acute<2>(regime);
  check_acute<3>(regime);
}

}  // namespace
}  // namespace tents::properties
