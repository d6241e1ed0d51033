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
    semi_static_ = false;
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
    exact_ready_ = false;  // the double-word parts when a probe first needs them (profiled)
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
        return causal_face_detail::causality_from_gradient(gradient(exact_det_, exact_adj_), cones);
      } else if constexpr (std::is_same_v<Number, Dyadic>) {
        return face_causality_by_dyadic<Dim>(face_, cones);
      } else {
        const FaceGradient<Rational, Dim> exact = face_gradient<Rational, Dim>(face_);
        if (exact.det.is_zero()) return false;
        for (const Cone& cone : cones) {
          if (exact_sign(cone_margin(exact, cone)) < 0) return false;
        }
        return true;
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
};

}  // namespace tents
