// ngstents' "vol" rule (VolumeGradientPitcher::GetPoleHeight and CalcLocalCTau in ngstents'
// src/tents.cpp), with its local factor on (local_ct = True) and without its 1 - eps or
// global factor (every apex is confirmed causal exactly).
//
// On each element E of v's star and each cone C of E (ngstents: the element's largest wave
// speed; here each distinct cone of E's vertices, ngstents_cones.hpp), the front gradient
// with v raised by w is g(w) = g0 + w grad(phi_v), and C holds where
// f(w) = speed^2 g(w)^T M g(w) - slope^2 <= 0. The element allows v to rise by
// ct(v, E) * u, u the larger root of f ("the cone root"); an element where f has no real
// root bounds nothing (as in ngstents), and a vertex bounded by no element does not rise.
// ct(v, E) is ngstents' local factor: the least, over the faces of E through v, of the
// length of the face's edge opposite v over the longest of its two edges at v, capped at 1
// (1 in 1D). The ceiling is the largest double t with t - tau(v) <= ct u on every (E, C),
// decided exactly: with d = t - tau(v) > 0 and w = d / ct, w <= u iff f(w) <= 0 or w lies
// left of f's vertex, both signs of a + b sqrt(ct^2) with rational a, b (ct^2 is a ratio of
// squared lengths). A base is ready when its room exceeds half its room at a flat front.

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "ngstents_bounds.hpp"
#include "ngstents_cones.hpp"
#include "progress_rule.hpp"
#include "tents/mesh/dimension.hpp"

namespace tents {

namespace {

using ngstents::Interval;
using ngstents::point;

// a + b sqrt(r) <= 0, exactly (r > 0).
bool at_most_zero_with_root(const Rational& a, const Rational& b, const Rational& r) {
  if (a <= 0 && b <= 0) return true;
  if (a >= 0 && b >= 0) return false;
  if (a > 0) return a * a <= b * b * r;  // b < 0
  return b * b * r <= a * a;             // a < 0 < b
}

template <int Dim>
class VolRule final : public ProgressRule {
  static constexpr int kPacked = (Dim + 1) * (Dim + 2) / 2;

  // speed^2 grad(phi_i)^T M grad(phi_j) over the element's vertices i <= j, and slope^2.
  struct ExactCone {
    std::array<Rational, kPacked> gram;
    Rational slope2;
  };
  struct FilterCone {
    std::array<Interval, kPacked> gram;
    Interval slope2;
  };
  // One bound on the vertex: element, the vertex's place in it, one of its cones, and the
  // star slot that holds ct(v, E).
  struct Atom {
    int element;
    int local;
    int cone;
    int slot;
  };
  template <class Number>
  struct Quadratic {
    Number a2, a1, a0, discriminant;
  };

 public:
  VolRule(const SpaceMesh& mesh, std::span<const Cone> cones) : mesh_(mesh) {
    const int ne = mesh.simplex_count();
    const int nv = mesh.vertex_count();
    cone_offset_.assign(ne + 1, 0);
    std::vector<Cone> element_cones;
    for (int e = 0; e < ne; ++e) {
      element_cones.clear();
      for (int w : mesh.simplex(e)) ngstents::add_constraint(element_cones, cones[w]);
      const auto gradients = ngstents::barycentric_gradients<Dim>(mesh, e);
      scale_.push_back(size_exponent(e));
      for (const Cone& cone : element_cones) add_cone(cone, gradients, scale_.back());
      cone_offset_[e + 1] = static_cast<int>(exact_.size());
    }
    atom_offset_.assign(nv + 1, 0);
    reference_.assign(nv, HUGE_VAL);
    for (int v = 0; v < nv; ++v) {
      for (int e : mesh.star(v)) {
        const int slot = static_cast<int>(ratio2_.size());
        ratio2_.push_back(local_factor_squared(v, e));
        ratio_.push_back(ngstents::enclose_sqrt(ratio2_.back()));
        const int local = mesh.local_index(e, v);
        for (int c = cone_offset_[e]; c < cone_offset_[e + 1]; ++c) {
          atoms_.push_back({e, local, c, slot});
          // At a flat front g0 = 0: u = slope / sqrt(speed^2 grad^T M grad).
          const Interval flat =
              ratio_[slot] *
              ngstents::scaled(ngstents::sqrt_of(filter_[c].slope2) /
                                   ngstents::sqrt_of(filter_[c].gram[packed_index(local, local)]),
                               scale_[e]);
          reference_[v] = std::min(reference_[v], ngstents::middle(flat));
        }
      }
      atom_offset_[v + 1] = static_cast<int>(atoms_.size());
    }
  }

  double ceiling(int p, const FrontView& front) const override {
    const double tau = front.time[p];
    if (!(tau < front.end_time)) return tau;
    const Atom* atoms = atoms_.data() + atom_offset_[p];
    const int count = atom_offset_[p + 1] - atom_offset_[p];
    if (!some_element_bounds(atoms, count, front, tau)) return tau;
    auto enclosure = [&](int a) { return bound(atoms[a], front, tau); };
    auto exact = [&](int a) {
      const Atom& atom = atoms[a];
      const Quadratic<Rational> q = quadratic<Rational>(atom, front, tau);
      return [q, tau, &ratio2 = ratio2_[atom.slot]](double t) {
        if (t <= tau || q.discriminant < 0) return true;
        const Rational d = to_rational(t) - to_rational(tau);
        const Rational d2 = d * d;
        // f(d / ct) <= 0, times ct^2: a2 d^2 + a0 ct^2 + a1 d ct <= 0.
        if (at_most_zero_with_root(q.a2 * d2 + q.a0 * ratio2, q.a1 * d, ratio2)) return true;
        // d / ct <= -a1 / (2 a2): a1 < 0 and 4 a2^2 d^2 <= a1^2 ct^2.
        return q.a1 < 0 && 4 * q.a2 * q.a2 * d2 <= q.a1 * q.a1 * ratio2;
      };
    };
    return ngstents::exact_min_floor(count, tau, front.end_time, enclosure, exact);
  }

  // ngstents' kt > 0.5 refdt. A scheduling choice, not a causality decision (like the heap
  // keys): taken on the doubles in the middle of the bounds' enclosures.
  bool ready(int p, double apex, const FrontView& front) const override {
    (void)apex;
    const double tau = front.time[p];
    double room = HUGE_VAL;
    bool bounded = false;
    for (int a = atom_offset_[p]; a < atom_offset_[p + 1]; ++a) {
      const Interval b = bound(atoms_[a], front, tau);
      if (!std::isfinite(b.lo) || !std::isfinite(b.hi)) continue;
      room = std::min(room, ngstents::middle(b));
      bounded = true;
    }
    return bounded && room - tau > 0.5 * reference_[p];
  }

 private:
  using Gradients = ngstents::Gradients<Dim>;

  // k with 2^k about the size of element e: the filter works in its units (lengths and
  // times over 2^k), in which the Gram entries are near 1 at any scale.
  int size_exponent(int e) const {
    const auto ids = mesh_.simplex(e);
    double largest = 0.0;
    for (int i = 1; i <= Dim; ++i) {
      for (int j = 0; j < Dim; ++j) {
        largest = std::max(largest, std::fabs(mesh_.point(ids[i])[j] - mesh_.point(ids[0])[j]));
      }
    }
    if (!(largest > 0.0) || !std::isfinite(largest)) return 0;
    return std::clamp(std::ilogb(largest), -1000, 1000);
  }

  void add_cone(const Cone& cone, const Gradients& g, int exponent) {
    // 4^exponent, exactly.
    const Rational unit2 =
        exponent >= 0 ? Rational(Integer(1) << static_cast<unsigned>(2 * exponent))
                      : Rational(1) / Rational(Integer(1) << static_cast<unsigned>(-2 * exponent));
    const auto m = ngstents::metric_block<Dim>(cone);
    const Rational speed = to_rational(cone.speed);
    const Rational slope = to_rational(cone.slope);
    ExactCone exact;
    FilterCone filter;
    for (int j = 0; j <= Dim; ++j) {
      for (int i = 0; i <= j; ++i) {
        Rational form = 0;
        for (int a = 0; a < Dim; ++a) {
          for (int b = 0; b < Dim; ++b) form += g[i][a] * m[a][b] * g[j][b];
        }
        const int k = packed_index(i, j);
        exact.gram[k] = speed * speed * form;
        filter.gram[k] = ngstents::enclose(exact.gram[k] * unit2);
      }
    }
    exact.slope2 = slope * slope;
    filter.slope2 = ngstents::enclose(exact.slope2);
    exact_.push_back(std::move(exact));
    filter_.push_back(filter);
  }

  // ct(v, e)^2: the least, over the faces of e through v, of |ab|^2 / max(|va|^2, |vb|^2)
  // for the face's other vertices a, b; at most 1 (and 1 in 1D, as in ngstents).
  Rational local_factor_squared(int v, int e) const {
    Rational least = 1;
    const auto ids = mesh_.simplex(e);
    for (int a : ids) {
      for (int b : ids) {
        if (a == v || b == v || b <= a) continue;
        const Rational va = ngstents::squared_distance(mesh_.point(v), mesh_.point(a));
        const Rational vb = ngstents::squared_distance(mesh_.point(v), mesh_.point(b));
        const Rational ratio =
            ngstents::squared_distance(mesh_.point(a), mesh_.point(b)) / (va < vb ? vb : va);
        if (ratio < least) least = ratio;
      }
    }
    return least;
  }

  // The coefficients of f(w) = a2 w^2 + a1 w + a0 for the atom on this front, and its
  // discriminant. Number: Interval (a filter, in the element's unit: w and the rises over
  // 2^scale, the Gram entries times 4^scale, so f is the same) or Rational (exact).
  template <class Number>
  Quadratic<Number> quadratic(const Atom& atom, const FrontView& front, double tau) const {
    const auto ids = mesh_.simplex(atom.element);
    auto gram = [&](int i, int j) -> const Number& {
      if constexpr (std::is_same_v<Number, Rational>) {
        return exact_[atom.cone].gram[packed_index(i, j)];
      } else {
        return filter_[atom.cone].gram[packed_index(i, j)];
      }
    };
    auto number = [](double x) {
      if constexpr (std::is_same_v<Number, Rational>) {
        return to_rational(x);
      } else {
        return point(x);
      }
    };
    std::array<Number, Dim + 1> rise{};
    for (int i = 0; i <= Dim; ++i) {
      rise[i] = i == atom.local ? number(0.0) : number(front.time[ids[i]]) - number(tau);
      if constexpr (!std::is_same_v<Number, Rational>) {
        rise[i] = ngstents::scaled(rise[i], -scale_[atom.element]);
      }
    }
    Quadratic<Number> q{gram(atom.local, atom.local), number(0.0), number(0.0), number(0.0)};
    for (int i = 0; i <= Dim; ++i) {
      if (i == atom.local) continue;
      q.a1 = q.a1 + number(2.0) * rise[i] * gram(i, atom.local);
      for (int j = 0; j <= Dim; ++j) {
        if (j != atom.local) q.a0 = q.a0 + rise[i] * rise[j] * gram(i, j);
      }
    }
    if constexpr (std::is_same_v<Number, Rational>) {
      q.a0 -= exact_[atom.cone].slope2;
    } else {
      q.a0 = q.a0 - filter_[atom.cone].slope2;
    }
    q.discriminant = q.a1 * q.a1 - number(4.0) * q.a2 * q.a0;
    return q;
  }

  // An enclosure of tau + ct u; [+inf, +inf] when f certainly has no real root (no bound),
  // the whole line when that is not certain.
  Interval bound(const Atom& atom, const FrontView& front, double tau) const {
    const Quadratic<Interval> q = quadratic<Interval>(atom, front, tau);
    if (q.discriminant.hi < 0.0) return {HUGE_VAL, HUGE_VAL};
    if (q.discriminant.lo < 0.0) return ngstents::whole();
    const Interval root = ngstents::sqrt_of(q.discriminant);
    // The form without cancellation: -2 a0 / (a1 + root) when a1 > 0.
    const Interval u =
        q.a1.lo > 0.0 ? (point(-2.0) * q.a0) / (q.a1 + root) : (root - q.a1) / (point(2.0) * q.a2);
    return point(tau) + ratio_[atom.slot] * ngstents::scaled(u, scale_[atom.element]);
  }

  // Whether some element of the star has a real cone root (else the vertex does not rise).
  bool some_element_bounds(const Atom* atoms, int count, const FrontView& front, double tau) const {
    for (int a = 0; a < count; ++a) {
      if (quadratic<Interval>(atoms[a], front, tau).discriminant.lo >= 0.0) return true;
    }
    for (int a = 0; a < count; ++a) {
      const auto d = quadratic<Interval>(atoms[a], front, tau).discriminant;
      if (d.hi >= 0.0 && quadratic<Rational>(atoms[a], front, tau).discriminant >= 0) return true;
    }
    return false;
  }

  const SpaceMesh& mesh_;
  std::vector<int> cone_offset_;  // per element: its first cone
  std::vector<int> scale_;        // per element: the filter's unit, 2^scale (size_exponent)
  std::vector<ExactCone> exact_;
  std::vector<FilterCone> filter_;
  std::vector<int> atom_offset_;  // per vertex: its first atom
  std::vector<Atom> atoms_;
  std::vector<Rational> ratio2_;   // per (vertex, star element): ct^2
  std::vector<Interval> ratio_;    // an enclosure of ct
  std::vector<double> reference_;  // per vertex: refdt, its room at a flat front
};

}  // namespace

std::unique_ptr<ProgressRule> make_ngstents_vol_rule(const SpaceMesh& mesh,
                                                     std::span<const Cone> cones) {
  return with_dimension(mesh.dimension(), [&](auto d) -> std::unique_ptr<ProgressRule> {
    return std::make_unique<VolRule<decltype(d)::value>>(mesh, cones);
  });
}

}  // namespace tents
