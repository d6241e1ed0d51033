// ngstents' "edge" rule (EdgeGradientPitcher::GetPoleHeight and CalcLocalCTau in ngstents'
// src/tents.cpp), with its local factor on (local_ct = True) and without its 1 - eps or
// global factor (every apex is confirmed causal exactly): vertex v may rise to
// min over its neighbours u of tau(u) + ct(e) |e| / c_e, c_e the largest wave speed on the
// elements of the edge e = uv; a base is ready when its room (that bound - tau(v)) exceeds
// half its room at a flat front.
//
// ct(e) |e| is ngstents' local length of the edge: in 2D the least height, over the edge's
// triangles, of either end of e over its opposite side (1 / |grad phi|); in 3D the least,
// over the edge's tetrahedra K, the faces f of K through e and the ends w of e, of
// |P_f grad phi_w| / |grad phi_w|^2 (P_f the projection onto f). ngstents caps the 3D value
// at 1, a length compared with a number; the cap is left out so that the rule does not
// depend on the unit (the value is at most the height, hence at most |e|, anyway). In 1D
// ct = 1, as in ngstents. Without the local factor the bound would never bind: a causal
// front rises along an edge by at most |e| / c, so it would be paper's rule.
//
// Anisotropic cones: a front gradient g with speed^2 g^T M g <= slope^2 rises along e by
// at most (slope / speed) sqrt(e^T M^-1 e), which is |e| / c for an isotropic cone; so
// |e| / c_e is read as the least of these over the edge's cones, and the rise allowed is
// L_e = ct(e) min over those cones of (slope / speed) sqrt(e^T M^-1 e).
//
// The ceiling is the largest double t with t <= tau(u) + L_e for every neighbour u, decided
// exactly as t <= tau(u) or (t - tau(u))^2 <= L_e^2, L_e^2 a rational.

#include <cmath>

#include "ngstents_bounds.hpp"
#include "ngstents_cones.hpp"
#include "progress_rule.hpp"
#include "tents/mesh/dimension.hpp"

namespace tents {

namespace {

using ngstents::Interval;

// (ct(e) |e|)^2 on element k of the edge vw (2D and 3D), exactly.
template <int Dim>
Rational local_length2(const SpaceMesh& mesh, int k, int v, int w) {
  const auto g = ngstents::barycentric_gradients<Dim>(mesh, k);
  const auto ids = mesh.simplex(k);
  Rational least = -1;
  auto keep = [&least](const Rational& x) {
    if (least < 0 || x < least) least = x;
  };
  for (int end : {v, w}) {
    const auto& ge = g[mesh.local_index(k, end)];
    const Rational g2 = ngstents::dot<Dim>(ge, ge);
    if constexpr (Dim == 2) {
      keep(1 / g2);
    } else {
      for (int third : ids) {
        if (third == v || third == w) continue;
        std::array<Rational, 3> a{}, b{};
        for (int j = 0; j < 3; ++j) {
          a[j] = to_rational(mesh.point(w)[j]) - to_rational(mesh.point(v)[j]);
          b[j] = to_rational(mesh.point(third)[j]) - to_rational(mesh.point(v)[j]);
        }
        const std::array<Rational, 3> normal{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                                             a[0] * b[1] - a[1] * b[0]};
        const Rational along = ngstents::dot<3>(normal, ge);
        const Rational in_face2 = g2 - along * along / ngstents::dot<3>(normal, normal);
        keep(in_face2 / (g2 * g2));
      }
    }
  }
  return least;
}

// slope^2 e^T M^-1 e / speed^2 for the edge vector e.
template <int Dim>
Rational squared_rise(const Cone& cone, const std::array<Rational, Dim>& e) {
  const auto m = ngstents::metric_block<Dim>(cone);
  const auto adj = adjugate<Rational, Dim>(m);
  Rational form = 0;
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) form += e[i] * adj[i][j] * e[j];
  }
  const Rational slope = to_rational(cone.slope);
  const Rational speed = to_rational(cone.speed);
  return slope * slope * form / (determinant<Rational, Dim>(m) * speed * speed);
}

class EdgeRule final : public ProgressRule {
 public:
  template <int Dim>
  static std::unique_ptr<EdgeRule> build(const SpaceMesh& mesh, std::span<const Cone> cones) {
    auto rule = std::unique_ptr<EdgeRule>(new EdgeRule());
    const int nv = mesh.vertex_count();
    rule->offset_.assign(nv + 1, 0);
    for (int v = 0; v < nv; ++v) {
      rule->offset_[v + 1] = rule->offset_[v] + static_cast<int>(mesh.neighbours(v).size());
    }
    rule->rise2_.resize(rule->offset_[nv]);
    rule->rise_.resize(rule->offset_[nv]);
    rule->reference_.assign(nv, HUGE_VAL);
    std::vector<Cone> edge_cones;
    for (int v = 0; v < nv; ++v) {
      const auto nb = mesh.neighbours(v);
      for (std::size_t i = 0; i < nb.size(); ++i) {
        const int u = nb[i];
        edge_cones.clear();
        Rational length2 = -1;  // (ct(e) |e|)^2
        for (int element : mesh.star(v)) {
          const auto ids = mesh.simplex(element);
          bool has_u = false;
          for (int w : ids) has_u = has_u || w == u;
          if (!has_u) continue;
          for (int w : ids) ngstents::add_constraint(edge_cones, cones[w]);
          if constexpr (Dim > 1) {
            const Rational l2 = local_length2<Dim>(mesh, element, v, u);
            if (length2 < 0 || l2 < length2) length2 = l2;
          }
        }
        std::array<Rational, Dim> e{};
        for (int j = 0; j < Dim; ++j) {
          e[j] = to_rational(mesh.point(u)[j]) - to_rational(mesh.point(v)[j]);
        }
        Rational least;
        for (std::size_t k = 0; k < edge_cones.size(); ++k) {
          const Rational r = squared_rise<Dim>(edge_cones[k], e);
          if (k == 0 || r < least) least = r;
        }
        // ct(e)^2 = length2 / |e|^2 scales every cone's rise.
        if constexpr (Dim > 1) least *= length2 / ngstents::dot<Dim>(e, e);
        const int slot = rule->offset_[v] + static_cast<int>(i);
        rule->rise2_[slot] = least;
        rule->rise_[slot] = ngstents::enclose_sqrt(least);
        rule->reference_[v] = std::min(rule->reference_[v], ngstents::middle(rule->rise_[slot]));
      }
    }
    return rule;
  }

  double ceiling(int p, const FrontView& front) const override {
    const double tau = front.time[p];
    if (!(tau < front.end_time)) return tau;
    const auto nb = front.mesh.neighbours(p);
    const int base = offset_[p];
    auto enclosure = [&](int i) { return ngstents::point(front.time[nb[i]]) + rise_[base + i]; };
    auto exact = [&](int i) {
      const double below = front.time[nb[i]];
      const Rational& bound = rise2_[base + i];
      return [below, &bound](double t) {
        if (t <= below) return true;
        const Rational d = to_rational(t) - to_rational(below);
        return d * d <= bound;
      };
    };
    return ngstents::exact_min_floor(static_cast<int>(nb.size()), tau, front.end_time, enclosure,
                                     exact);
  }

  // ngstents' kt > 0.5 refdt. A scheduling choice, not a causality decision (like the heap
  // keys): taken on the doubles nearest the rises.
  bool ready(int p, double apex, const FrontView& front) const override {
    (void)apex;
    const auto nb = front.mesh.neighbours(p);
    double room = HUGE_VAL;
    for (std::size_t i = 0; i < nb.size(); ++i) {
      room = std::min(room, front.time[nb[i]] + ngstents::middle(rise_[offset_[p] + i]));
    }
    return room - front.time[p] > 0.5 * reference_[p];
  }

 private:
  EdgeRule() = default;
  std::vector<int> offset_;        // per vertex: its first slot (one per neighbour, in order)
  std::vector<Rational> rise2_;    // per slot: L_e^2
  std::vector<Interval> rise_;     // per slot: an enclosure of L_e
  std::vector<double> reference_;  // per vertex: refdt, its room at a flat front
};

}  // namespace

std::unique_ptr<ProgressRule> make_ngstents_edge_rule(const SpaceMesh& mesh,
                                                      std::span<const Cone> cones) {
  return with_dimension(mesh.dimension(), [&](auto d) -> std::unique_ptr<ProgressRule> {
    return EdgeRule::build<decltype(d)::value>(mesh, cones);
  });
}

}  // namespace tents
