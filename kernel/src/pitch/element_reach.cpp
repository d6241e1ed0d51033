#include "element_reach.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "distinct_cones.hpp"
#include "largest_true_double.hpp"
#include "tents/mesh/dimension.hpp"
#include "tents/number/sign.hpp"
#include "tents/predicates/acute.hpp"
#include "tents/predicates/linear_algebra.hpp"
#include "tents/predicates/number_traits.hpp"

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

// The same element for the filtered decisions: its points, the r_i and its distinct cones,
// all doubles; every comparison below is a polynomial sign in them (tents/predicates/
// number_traits.hpp: filter, then Dyadic, then Rational), so no rational is built unless the
// filter is unsure.
template <int Dim>
struct ElementInputs {
  SimplexPoints<Dim, double> x{};
  std::array<double, Dim + 1> r{};
  std::array<Cone, Dim + 1> cones{};
  int cone_count = 0;
};

template <int Dim>
ElementInputs<Dim> element_inputs(const SpaceMesh& mesh, std::span<const Cone> cones, int s) {
  ElementInputs<Dim> e;
  const auto ids = mesh.simplex(s);
  for (int i = 0; i <= Dim; ++i) {
    for (int j = 0; j < Dim; ++j) e.x[i][j] = mesh.point(ids[i])[j];
    add_distinct(e.cones, e.cone_count, cones[ids[i]]);
  }
  return e;
}

template <class N, int Dim>
Matrix<N, Dim> difference_rows(const ElementInputs<Dim>& e) {
  Matrix<N, Dim> rows{};
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) rows[i][j] = lift<N>(e.x[i + 1][j]) - lift<N>(e.x[0][j]);
  }
  return rows;
}

// sum over i in subset of r_i G_i (G_i = det g_i); a single vertex when r is not used.
template <class N, int Dim>
std::array<N, Dim> corner(const ElementInputs<Dim>& e, unsigned subset, bool weighted) {
  const auto g = barycentric_gradients_from_rows<N, Dim>(difference_rows<N, Dim>(e));
  std::array<N, Dim> v{};
  for (int i = 0; i <= Dim; ++i) {
    if ((subset >> i & 1u) == 0) continue;
    const N w = weighted ? lift<N>(e.r[i]) : lift<N>(1.0);
    for (int j = 0; j < Dim; ++j) v[j] += w * g[i][j];
  }
  return v;
}

// speed^2 v^T M v of cone c (the load's numerator; its denominator is slope^2).
template <class N, int Dim>
N cone_form(const Cone& c, const std::array<N, Dim>& v) {
  N form{};
  for (int a = 0; a < Dim; ++a) {
    for (int b = 0; b < Dim; ++b) {
      if (c.isotropic && a != b) continue;
      const N term = v[a] * v[b];
      form += c.isotropic ? term : lift<N>(c.metric[packed_index(a, b)]) * term;
    }
  }
  return lift<N>(c.speed) * lift<N>(c.speed) * form;
}

// Sign of load_a(corner S) - load_b(corner S'), each load speed^2 v^T M v / slope^2.
template <int Dim>
int compare_loads(const ElementInputs<Dim>& e, unsigned sa, int a, unsigned sb, int b) {
  return decide_sign<double>([&](auto tag) {
    using N = typename decltype(tag)::type;
    const Cone& ca = e.cones[a];
    const Cone& cb = e.cones[b];
    return cone_form<N, Dim>(ca, corner<N, Dim>(e, sa, true)) * lift<N>(cb.slope) *
               lift<N>(cb.slope) -
           cone_form<N, Dim>(cb, corner<N, Dim>(e, sb, true)) * lift<N>(ca.slope) *
               lift<N>(ca.slope);
  });
}

// k^2 load_c(corner S, weighted or a single gradient) <= factor^2 det^2 (factor = w * r_i,
// or 1 - eps given as one_minus = {1, eps}): decided exactly.
template <int Dim>
bool scaled_fits(const ElementInputs<Dim>& e, unsigned subset, bool weighted, int c, double k,
                 double factor, double minus) {
  return decide_sign<double>([&](auto tag) {
           using N = typename decltype(tag)::type;
           const Cone& cone = e.cones[c];
           const N det = determinant<N, Dim>(difference_rows<N, Dim>(e));
           const N f = lift<N>(factor) - lift<N>(minus);
           return f * f * det * det * lift<N>(cone.slope) * lift<N>(cone.slope) -
                  lift<N>(k) * lift<N>(k) *
                      cone_form<N, Dim>(cone, corner<N, Dim>(e, subset, weighted));
         }) >= 0;
}

// A double estimate of the load of corner S at cone c (a construction: guesses only).
template <int Dim>
double approximate_load(const ElementInputs<Dim>& e, unsigned subset, bool weighted, int c) {
  const auto v = corner<double, Dim>(e, subset, weighted);
  const double det = determinant<double, Dim>(difference_rows<double, Dim>(e));
  return cone_form<double, Dim>(e.cones[c], v) / (e.cones[c].slope * e.cones[c].slope * det * det);
}
}  // namespace

std::vector<double> box_reaches(const SpaceMesh& mesh, std::span<const Cone> cones,
                                bool skip_acute) {
  return with_dimension(mesh.dimension(), [&](auto dim) {
    constexpr int Dim = decltype(dim)::value;
    std::vector<double> reach(static_cast<std::size_t>(mesh.simplex_count()) * (Dim + 1), kNoReach);
    for (int s = 0; s < mesh.simplex_count(); ++s) {
      if (skip_acute && acute_and_isotropic(mesh, cones, s, dim)) continue;
      ElementInputs<Dim> e = element_inputs<Dim>(mesh, cones, s);
      // r_i ~ h_i = 1 / sqrt(load(g_i)) (a construction: any positive r is sound).
      for (int i = 0; i <= Dim; ++i) {
        double load = 0.0;
        for (int c = 0; c < e.cone_count; ++c) {
          load = std::max(load, approximate_load<Dim>(e, 1u << i, false, c));
        }
        const double ri = 1.0 / std::sqrt(load);
        e.r[i] = ri > 0.0 && std::isfinite(ri) ? ri : 1.0;
      }
      // m_T: the largest load over the corners of the box (every nonempty proper subset S
      // of the vertices; the empty and the whole set give 0) and the cones, decided exactly.
      unsigned best_subset = 1;
      int best_cone = 0;
      for (unsigned subset = 1; subset + 1 < (1u << (Dim + 1)); ++subset) {
        for (int c = 0; c < e.cone_count; ++c) {
          if (compare_loads<Dim>(e, subset, c, best_subset, best_cone) > 0) {
            best_subset = subset;
            best_cone = c;
          }
        }
      }
      // kappa_i <= theta r_i  <=>  kappa^2 m_T <= r_i^2 (with the det^2 of G = det g).
      const double m = approximate_load<Dim>(e, best_subset, true, best_cone);
      for (int i = 0; i <= Dim; ++i) {
        const double ri = e.r[i];
        auto fits = [&](double k) {
          return scaled_fits<Dim>(e, best_subset, true, best_cone, k, ri, 0.0);
        };
        const double guess = ri / std::sqrt(m);
        reach[static_cast<std::size_t>(s) * (Dim + 1) + i] =
            largest_true_double(fits, 0.0, std::numeric_limits<double>::max(),
                                std::isfinite(guess) && guess > 0.0 ? guess : 0.0)
                .value_or(0.0);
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
                                     double eps) {
  return with_dimension(mesh.dimension(), [&](auto dim) {
    constexpr int Dim = decltype(dim)::value;
    std::vector<double> reach(static_cast<std::size_t>(mesh.simplex_count()) * (Dim + 1), kNoReach);
    for (int s = 0; s < mesh.simplex_count(); ++s) {
      const ElementInputs<Dim> e = element_inputs<Dim>(mesh, cones, s);
      // eta <= (1 - eps) h_i  <=>  eta^2 load_c(g_i) <= (1 - eps)^2 at every cone c.
      for (int i = 0; i <= Dim; ++i) {
        double load = 0.0;
        for (int c = 0; c < e.cone_count; ++c) {
          load = std::max(load, approximate_load<Dim>(e, 1u << i, false, c));
        }
        auto fits = [&](double k) {
          for (int c = 0; c < e.cone_count; ++c) {
            if (!scaled_fits<Dim>(e, 1u << i, false, c, k, 1.0, eps)) return false;
          }
          return true;
        };
        const double guess = (1.0 - eps) / std::sqrt(load);
        reach[static_cast<std::size_t>(s) * (Dim + 1) + i] =
            largest_true_double(fits, 0.0, std::numeric_limits<double>::max(),
                                std::isfinite(guess) && guess > 0.0 ? guess : 0.0)
                .value_or(0.0);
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
