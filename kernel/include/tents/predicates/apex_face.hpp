#pragma once
// face_is_causal for the probes of one apex search, where only the apex time varies: the
// parts of the margin that depend on space alone (det(Dm) and adj(Dm), in Filtered and in
// DoubleWord) are computed once per face and search, and each probe pays for the rise of the
// apex, w = adj(Dm) b and the margins. The decisions go through the same ladder as every
// other predicate (decide.hpp): each certain answer is the exact one, so the apex found is
// the same double as with face_is_causal.

#include <array>
#include <cmath>
#include <optional>
#include <span>

#include "tents/predicates/apex_margin_filter.hpp"
#include "tents/predicates/causal_face.hpp"
#include "tents/predicates/decide.hpp"

namespace tents {

template <int Dim>
class ApexFace {
 public:
  // The face with every coordinate but time[slot], the apex's time, which each probe sets,
  // and the cones every probe decides it at (they must outlive the probes, unchanged).
  void prepare(const FaceCoordinates<Dim, double>& face, int slot, std::span<const Cone> cones) {
    face_ = face;
    slot_ = slot;
    cones_ = cones;
    // Nothing of the previous face survives, whichever way this one is decided: an expansion
    // kept from it would decide this face's probes wrongly.
    semi_static_ = false;
    exact_ready_ = false;
    expansion_ready_ = false;
    expansion_pending_ = false;
    exact_zero_ = {};
    Matrix<Filtered, Dim> rows{};
    double largest = 0.0;
    bool finite = true;
    for (int i = 0; i < Dim; ++i) {
      for (int j = 0; j < Dim; ++j) {
        rows[i][j] = Filtered(face.space[i + 1][j]) - Filtered(face.space[0][j]);
        finite = finite && std::isfinite(rows[i][j].value);
        largest = std::max(largest, std::fabs(rows[i][j].value));
      }
    }
    // Near 1 the unscaled filter decides as the scaled one would (face_causality_by_filter);
    // elsewhere, and for non-finite inputs, the probes take face_is_causal's stages whole.
    const int ks = largest > 0.0 ? binary_exponent(largest) : 0;
    moderate_space_ = finite && largest > 0.0 && ks >= -64 && ks <= 64;
    if (!moderate_space_) return;
    det_ = determinant<Filtered, Dim>(rows);
    adj_ = adjugate<Filtered, Dim>(rows);
    moderate_cones_ = moderate_cones(cones);
    if (moderate_cones_) semi_static_ = filter_.prepare(det_, adj_, cones);
  }

  // True iff the face with its apex at time t is causal at every prepared cone (exact).
  bool causal(double t) {
    const std::span<const Cone> cones = cones_;
    face_.time[slot_] = t;
    if (semi_static_) {
      // Not NaN, not infinite, no rise beyond 2^64: else nullopt, and the ladder decides.
      if (const std::optional<bool> quick = filter_.decide(face_.time)) {
        ++filter_stats().decided_by_filter;
        return *quick;
      }
    }
    if (semi_static_ && expansion_pending_ && !expansion_ready_) expand();
    if (semi_static_ && expansion_ready_) {
      if (const std::optional<bool> near = decide_by_expansion(t)) {
        FilterStats& stats = filter_stats();
        ++stats.decided_by_filter;
        ++stats.decided_by_double_word;
        return *near;
      }
    }
    bool finite = true;
    for (double time : face_.time) finite = finite && std::isfinite(time);
    if (!moderate_space_ || !finite || !moderate_cones_) {
      return face_is_causal<Dim, double, double>(face_, cones);
    }
    return decide_signs<bool>([&](auto tag) -> std::optional<bool> {
      using Number = typename decltype(tag)::type;
      if constexpr (std::is_same_v<Number, Filtered>) {
        // After the semi-static filter the running-error one decides about 2% of what is
        // left (129^2 lattice): the probe goes straight on to the double-word stage.
        if (semi_static_) return std::nullopt;
        return causal_face_detail::causality_from_gradient(gradient(det_, adj_), cones);
      } else if constexpr (std::is_same_v<Number, DoubleWord>) {
        if (!exact_ready_) prepare_double_word();
        const FaceGradient<DoubleWord, Dim> g = gradient(exact_det_, exact_adj_);
        if (cones.size() > kMaxCones) return causal_face_detail::causality_from_gradient(g, cones);
        std::array<std::optional<int>, kMaxCones> signs{};
        for (std::size_t k = 0; k < cones.size(); ++k) {
          const DoubleWord margin = cone_margin(g, cones[k]);
          signs[k] = certain_sign(margin);
          if (semi_static_ && !expansion_ready_) pending_margin_[k] = margin;
        }
        // Kept for an expansion around t (expand()), should a later probe need it.
        if (semi_static_ && !expansion_ready_) {
          pending_w_ = g.w;
          expansion_t0_ = t;
          expansion_pending_ = true;
        }
        return causality_from_signs(certain_sign(g.det), signs);
      } else if constexpr (std::is_same_v<Number, Dyadic>) {
        const FaceGradient<Dyadic, Dim> g = face_gradient<Dyadic, Dim>(face_);
        bool overflow = g.det.overflow();
        for (const Dyadic& wi : g.w) overflow = overflow || wi.overflow();
        if (overflow) return std::nullopt;
        if (cones.size() > kMaxCones) return causal_face_detail::causality_from_gradient(g, cones);
        std::array<std::optional<int>, kMaxCones> signs{};
        for (std::size_t k = 0; k < cones.size(); ++k) {
          signs[k] = certain_sign(cone_margin(g, cones[k]));
        }
        note_exact_zeros(t, signs);
        return causality_from_signs(certain_sign(g.det), signs);
      } else {
        const FaceGradient<Rational, Dim> exact = face_gradient<Rational, Dim>(face_);
        if (exact.det.is_zero()) return false;
        if (cones.size() > kMaxCones) {
          for (const Cone& cone : cones) {
            if (exact_sign(cone_margin(exact, cone)) < 0) return false;
          }
          return true;
        }
        std::array<std::optional<int>, kMaxCones> signs{};
        for (std::size_t k = 0; k < cones.size(); ++k) {
          signs[k] = exact_sign(cone_margin(exact, cones[k]));
        }
        note_exact_zeros(t, signs);
        return causality_from_signs(exact_sign(exact.det), signs).value();
      }
    });
  }

  const FaceCoordinates<Dim, double>& face() const { return face_; }

 private:
  // The cones near 1 as face_causality_by_filter's moderate(): the unscaled filter then
  // stays in the normal range.
  static bool moderate_cones(std::span<const Cone> cones) {
    auto near_one = [](double x) {
      const double m = std::fabs(x);
      return m >= 0x1p-64 && m <= 0x1p64;
    };
    for (const Cone& cone : cones) {
      if (!near_one(cone.slope) || !near_one(cone.speed)) return false;
      if (!cone.isotropic) {
        for (double m : cone.metric) {
          if (m != 0.0 && !near_one(m)) return false;
        }
      }
    }
    return true;
  }

  static constexpr std::size_t kMaxCones = ApexMarginFilter<Dim>::kMaxCones;

  std::optional<bool> causality_from_signs(
      std::optional<int> det_sign, const std::array<std::optional<int>, kMaxCones>& signs) const {
    if (!det_sign) return std::nullopt;
    if (*det_sign == 0) return false;
    return causal_face_detail::all_non_negative(cones_.size(),
                                                [&](std::size_t k) { return signs[k]; });
  }

  // The margins next to a root, where the probes of a search gather (the apex and the
  // doubles above and below it). With tau = t - t0 and w(t) = w(t0) + tau C (C = dw/dt, a
  // column of adj(Dm) or minus the sum of its columns, exact), the margin at each isotropic
  // cone is the quadratic P - tau (Q + tau R) with P the margin at t0, Q = 2 v^2 w(t0).C and
  // R = v^2 |C|^2: exact identities. The coefficients are taken once, in double-word, at the
  // first probe that reaches that stage (t0); each later probe is one Filtered evaluation of
  // the quadratic, whose terms are all of the size of the margin itself (tau is a few ulps),
  // so its bound is some 2^-50 of it and it decides where the filters of the whole margin
  // cannot. P is exactly zero when an exact stage found it so at t0. Only with the
  // semi-static filter on: its cones are isotropic and det(Dm)'s sign is certain and not zero,
  // so the margins decide the face alone.
  // The second probe to need it builds it, from the first one's w(t0) and margins: most
  // faces that need the double-word stage need it at one probe of a search only.
  void expand() {
    expansion_pending_ = false;
    for (const Cone& cone : cones_) {
      if (!cone.isotropic) return;
    }
    std::array<DoubleWord, Dim> c{};
    for (int i = 0; i < Dim; ++i) {
      if (slot_ == 0) {
        DoubleWord sum = exact_adj_[i][0];
        for (int j = 1; j < Dim; ++j) sum += exact_adj_[i][j];
        c[i] = -sum;
      } else {
        c[i] = exact_adj_[i][slot_ - 1];
      }
    }
    DoubleWord dot = pending_w_[0] * c[0];
    DoubleWord norm = c[0] * c[0];
    for (int i = 1; i < Dim; ++i) {
      dot += pending_w_[i] * c[i];
      norm += c[i] * c[i];
    }
    for (std::size_t k = 0; k < cones_.size(); ++k) {
      const DoubleWord speed(cones_[k].speed);
      const DoubleWord v2 = speed * speed;
      const Filtered p = exact_zero_[k] ? Filtered(0.0, 0.0) : as_filtered(pending_margin_[k]);
      expansion_[k] = {p, as_filtered(v2 * (dot + dot)), as_filtered(v2 * norm)};
    }
    expansion_ready_ = true;
  }

  // A double-word number as a Filtered one: |exact - hi| <= |lo| + error, rounded up.
  static Filtered as_filtered(const DoubleWord& x) {
    return Filtered(x.hi, (std::fabs(x.lo) + x.error) * filtered_detail::kInflate);
  }

  // An exact stage after the double-word one at t0: the margins it found zero are exactly zero.
  void note_exact_zeros(double t, const std::array<std::optional<int>, kMaxCones>& signs) {
    if (!expansion_pending_ || t != expansion_t0_) return;
    for (std::size_t k = 0; k < cones_.size(); ++k) exact_zero_[k] = signs[k] && *signs[k] == 0;
  }

  std::optional<bool> decide_by_expansion(double t) const {
    // tau = t - t0 exactly (two_sum's error is zero), else the expansion is not used.
    const double_word_detail::Pair tau = double_word_detail::two_sum(t, -expansion_t0_);
    if (!std::isfinite(tau.high) || tau.low != 0.0) return std::nullopt;
    const Filtered x(tau.high);
    return causal_face_detail::all_non_negative(cones_.size(), [&](std::size_t k) {
      const Expansion& e = expansion_[k];
      return certain_sign(e.p - x * (e.q + x * e.r));
    });
  }

  void prepare_double_word() {
    Matrix<DoubleWord, Dim> rows{};
    for (int i = 0; i < Dim; ++i) {
      for (int j = 0; j < Dim; ++j) {
        rows[i][j] = DoubleWord(face_.space[i + 1][j]) - DoubleWord(face_.space[0][j]);
      }
    }
    exact_det_ = determinant<DoubleWord, Dim>(rows);
    exact_adj_ = adjugate<DoubleWord, Dim>(rows);
    exact_ready_ = true;
  }

  // det(Dm) and w = adj(Dm) b, b_i = t_(i+1) - t_0 with the apex's time in place.
  template <class Number>
  FaceGradient<Number, Dim> gradient(const Number& det, const Matrix<Number, Dim>& adj) const {
    std::array<Number, Dim> rise{};
    const Number t0(face_.time[0]);
    for (int i = 0; i < Dim; ++i) rise[i] = Number(face_.time[i + 1]) - t0;
    FaceGradient<Number, Dim> out{det, {}};
    for (int i = 0; i < Dim; ++i) {
      Number sum = adj[i][0] * rise[0];
      for (int j = 1; j < Dim; ++j) sum += adj[i][j] * rise[j];
      out.w[i] = sum;
    }
    return out;
  }

  FaceCoordinates<Dim, double> face_{};
  int slot_ = 0;
  std::span<const Cone> cones_;
  ApexMarginFilter<Dim> filter_;
  bool semi_static_ = false;
  bool moderate_cones_ = false;
  bool moderate_space_ = false;
  bool exact_ready_ = false;
  Filtered det_;
  Matrix<Filtered, Dim> adj_{};
  DoubleWord exact_det_;
  Matrix<DoubleWord, Dim> exact_adj_{};
  struct Expansion {
    Filtered p, q, r;
  };
  std::array<Expansion, kMaxCones> expansion_{};
  std::array<DoubleWord, Dim> pending_w_{};
  std::array<DoubleWord, kMaxCones> pending_margin_{};
  std::array<bool, kMaxCones> exact_zero_{};
  double expansion_t0_ = 0.0;
  bool expansion_pending_ = false;
  bool expansion_ready_ = false;
};

}  // namespace tents
