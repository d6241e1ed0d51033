#include "element_reach.hpp"

#include <array>
#include <cmath>
#include <limits>

#include "distinct_cones.hpp"
#include "largest_true_double.hpp"
#include "tents/mesh/dimension.hpp"
#include "tents/predicates/acute.hpp"
#include "tents/predicates/linear_algebra.hpp"

namespace tents {

namespace {

template <int Dim>
using Vector = std::array<Rational, Dim>;

// One element in exact form: G_i = det * g_i (the adjugate columns), det = det(E).
template <int Dim>
struct ExactElement {
  std::array<Vector<Dim>, Dim + 1> scaled_gradient;
  Rational det_squared;
  std::array<Cone, Dim + 1> cones;  // distinct rule cones of T's vertices
  int cone_count = 0;
};

template <int Dim>
ExactElement<Dim> exact_element(const SpaceMesh& mesh, std::span<const Cone> cones, int s) {
  const auto ids = mesh.simplex(s);
  Matrix<Rational, Dim> rows{};
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) {
      rows[i][j] = to_rational(mesh.point(ids[i + 1])[j]) - to_rational(mesh.point(ids[0])[j]);
    }
  }
  ExactElement<Dim> e;
  e.scaled_gradient = barycentric_gradients_from_rows<Rational, Dim>(rows);
  const Rational det = determinant<Rational, Dim>(rows);
  e.det_squared = det * det;
  for (int i = 0; i <= Dim; ++i) add_distinct(e.cones, e.cone_count, cones[ids[i]]);
  return e;
}

// speed^2 v^T M v / slope^2 for v = det * g: det^2 load(g), the largest over the cones.
template <int Dim>
Rational scaled_load(const ExactElement<Dim>& e, const Vector<Dim>& v) {
  Rational largest = 0;
  for (int c = 0; c < e.cone_count; ++c) {
    const Cone& cone = e.cones[c];
    Rational form = 0;
    for (int a = 0; a < Dim; ++a) {
      for (int b = 0; b < Dim; ++b) {
        const double m = cone.isotropic ? (a == b ? 1.0 : 0.0) : cone.metric[packed_index(a, b)];
        if (m != 0.0) form += to_rational(m) * v[a] * v[b];
      }
    }
    const Rational speed = to_rational(cone.speed);
    const Rational slope = to_rational(cone.slope);
    const Rational load = form * speed * speed / (slope * slope);
    if (load > largest) largest = load;
  }
  return largest;
}

// The largest double x >= 0 with x^2 * a <= b (a, b > 0), from the estimate `guess`: the
// condition holds on an interval [0, X], so the exact search from the guess finds it.
double largest_double_with_square_below(const Rational& a, const Rational& b, double guess) {
  auto fits = [&](double x) {
    const Rational r = to_rational(x);
    return r * r * a <= b;
  };
  const double hint = std::isfinite(guess) && guess > 0.0 ? guess : 0.0;
  return largest_true_double(fits, 0.0, std::numeric_limits<double>::max(), hint).value_or(0.0);
}

double approx_sqrt_ratio(const Rational& b, const Rational& a) {
  return std::sqrt(static_cast<double>(Rational(b / a)));
}

bool acute_and_isotropic(const SpaceMesh& mesh, std::span<const Cone> cones, int s, auto dim) {
  constexpr int Dim = decltype(dim)::value;
  const auto ids = mesh.simplex(s);
  SimplexPoints<Dim, double> points{};
  for (int i = 0; i <= Dim; ++i) {
    if (!cones[ids[i]].isotropic) return false;
    for (int j = 0; j < Dim; ++j) points[i][j] = mesh.point(ids[i])[j];
  }
  return is_acute<Dim>(points);
}

}  // namespace

std::vector<double> box_reaches(const SpaceMesh& mesh, std::span<const Cone> cones,
                                bool skip_acute) {
  return with_dimension(mesh.dimension(), [&](auto dim) {
    constexpr int Dim = decltype(dim)::value;
    std::vector<double> reach(static_cast<std::size_t>(mesh.simplex_count()) * (Dim + 1), kNoReach);
    for (int s = 0; s < mesh.simplex_count(); ++s) {
      if (skip_acute && acute_and_isotropic(mesh, cones, s, dim)) continue;
      const ExactElement<Dim> e = exact_element<Dim>(mesh, cones, s);
      // r_i ~ h_i = det / sqrt(det^2 load(g_i)) (a construction: any positive r is sound).
      std::array<Rational, Dim + 1> r;
      for (int i = 0; i <= Dim; ++i) {
        double ri = approx_sqrt_ratio(e.det_squared, scaled_load<Dim>(e, e.scaled_gradient[i]));
        if (!(ri > 0.0) || !std::isfinite(ri)) ri = std::numeric_limits<double>::min();
        r[i] = to_rational(ri);
      }
      // det^2 m_T: the largest scaled load over the corners of the box (every nonempty
      // proper subset S of the vertices; the empty set and the whole set give 0).
      Rational corner_load = 0;
      for (unsigned subset = 1; subset + 1 < (1u << (Dim + 1)); ++subset) {
        Vector<Dim> v{};
        for (int i = 0; i <= Dim; ++i) {
          if ((subset >> i & 1u) == 0) continue;
          for (int j = 0; j < Dim; ++j) v[j] += r[i] * e.scaled_gradient[i][j];
        }
        const Rational load = scaled_load<Dim>(e, v);
        if (load > corner_load) corner_load = load;
      }
      // kappa_i <= theta r_i  <=>  kappa^2 (det^2 m_T) <= r_i^2 det^2.
      for (int i = 0; i <= Dim; ++i) {
        const Rational bound = r[i] * r[i] * e.det_squared;
        const double guess = approx_sqrt_ratio(bound, corner_load);
        reach[static_cast<std::size_t>(s) * (Dim + 1) + i] =
            largest_double_with_square_below(corner_load, bound, guess);
      }
    }
    return reach;
  });
}

std::vector<double> acute_rises(const SpaceMesh& mesh, std::span<const Cone> cones) {
  return with_dimension(mesh.dimension(), [&](auto dim) {
    constexpr int Dim = decltype(dim)::value;
    std::vector<double> rise(static_cast<std::size_t>(mesh.simplex_count()) * (Dim + 1), 0.0);
    for (int s = 0; s < mesh.simplex_count(); ++s) {
      if (!acute_and_isotropic(mesh, cones, s, dim)) continue;
      const ExactElement<Dim> e = exact_element<Dim>(mesh, cones, s);
      Rational slope_squared = -1;  // the smallest (slope / speed)^2 of T's cones
      for (int c = 0; c < e.cone_count; ++c) {
        const Rational ratio = to_rational(e.cones[c].slope) / to_rational(e.cones[c].speed);
        if (slope_squared < 0 || ratio * ratio < slope_squared) slope_squared = ratio * ratio;
      }
      const auto& g = e.scaled_gradient;
      for (int i = 0; i <= Dim; ++i) {
        const Rational gi = gradient_dot<Rational, Dim>(g, i, i);
        Rational cos_squared = -1;  // min over j != i of c_ij^2 (every c_ij > 0: acute)
        for (int j = 0; j <= Dim; ++j) {
          if (j == i) continue;
          const Rational dot = gradient_dot<Rational, Dim>(g, i, j);
          const Rational c2 = dot * dot / (gi * gradient_dot<Rational, Dim>(g, j, j));
          if (cos_squared < 0 || c2 < cos_squared) cos_squared = c2;
        }
        // eps^2 = s^2 h_i^2 4c^2 / (1 + 4c^2), h_i^2 = det^2 / |G_i|^2: increasing in c^2.
        const Rational eps_squared =
            slope_squared * e.det_squared / gi * 4 * cos_squared / (1 + 4 * cos_squared);
        rise[static_cast<std::size_t>(s) * (Dim + 1) + i] = largest_double_with_square_below(
            Rational(1), eps_squared, std::sqrt(static_cast<double>(eps_squared)));
      }
    }
    return rise;
  });
}

std::vector<double> erickson_reaches(const SpaceMesh& mesh, std::span<const Cone> cones,
                                     const Rational& factor) {
  return with_dimension(mesh.dimension(), [&](auto dim) {
    constexpr int Dim = decltype(dim)::value;
    std::vector<double> reach(static_cast<std::size_t>(mesh.simplex_count()) * (Dim + 1), kNoReach);
    for (int s = 0; s < mesh.simplex_count(); ++s) {
      const ExactElement<Dim> e = exact_element<Dim>(mesh, cones, s);
      // eta <= factor h_i  <=>  eta^2 det^2 load(g_i) <= factor^2 det^2.
      for (int i = 0; i <= Dim; ++i) {
        const Rational load = scaled_load<Dim>(e, e.scaled_gradient[i]);
        const Rational bound = factor * factor * e.det_squared;
        reach[static_cast<std::size_t>(s) * (Dim + 1) + i] =
            largest_double_with_square_below(load, bound, approx_sqrt_ratio(bound, load));
      }
    }
    return reach;
  });
}

double add_rounded_down(double a, double b) {
  if (b == kNoReach) return kNoReach;
  const double sum = a + b;
  if (!std::isfinite(sum)) return sum > 0 ? std::numeric_limits<double>::max() : sum;
  // Two-sum: sum + error == a + b exactly (no FMA here: plain additions, rounded to
  // nearest).
  const double bv = sum - a;
  const double av = sum - bv;
  const double error = (a - av) + (b - bv);
  return error < 0.0 ? std::nextafter(sum, -HUGE_VAL) : sum;
}

}  // namespace tents
