#pragma once
// A semi-static filter for the causal margin of an apex face (apex_face.hpp): the margin in
// plain doubles, and a bound on its error whose parts that depend on space alone are prepared
// once per face and search; per probe it takes the magnitudes of the rises and of w. Most probes of
// a search are far from every face's root and are decided here at about twice the cost of a plain
// double decision; the others, and every case outside the filter's assumptions, go on to the
// running-error ladder (decide.hpp).
//
// The computation, for one isotropic cone (slope s, speed v) and a face of dimension n, in
// binary64 with round to nearest and no fused operations (u = 2^-53):
//   prepared per face: D^ = det(Dm) with |D^ - det| <= eD, A^_ij = adj(Dm)_ij with
//     |A^_ij - adj_ij| <= eA (Filtered values and their bounds);
//   prepared per cone: S2 = fl(s s), V2 = fl(v v), L = fl(S2 fl(D^ D^)) and
//     beta0 = 4 u L + S2 (1 + 2u) eD (2 |D^| + eD)   (>= |L - s^2 det^2|);
//   per probe: r_j = fl(t_(j+1) - t_0), w_i = fl(sum_j fl(A^_ij r_j)) (left to right),
//     q = fl(sum_i fl(w_i w_i)), R = fl(V2 q), M = fl(L - R).
// The error of the rises, of w and of q (g = (n + 1) u >= gamma_n / (1 - gamma_n), Higham 2nd
// ed., 3.1): |r_j - rho_j| <= u |r_j| for the exact rises rho_j = t_(j+1) - t_0, and
//   Ei = (g + u)(1 + g) sum_j |A^_ij| |r_j| + (1 + u) eA sum_j |r_j|  >= |w_i - w*_i|,
//   eq = g q + sum_i Ei (2 |w_i| + Ei)                                >= |q - |w*|^2|,
// w* = adj rho. Then |R - v^2 |w*|^2| <= u R + V2 ((1 + u) eq + u q), and the exact margin
// M* = s^2 det^2 - v^2 |w*|^2 satisfies
//   |M - M*| <= u |M| + beta0 + u R + V2 ((1 + u) eq + u q),
// in the absence of underflow. The filter decides when |M| exceeds that bound computed in
// floating point, times kBetaInflate: every term of the bound is non-negative and takes fewer
// than 40 roundings, each of which can lose at most a factor (1 + u). (The factors 1 + u and
// 1 + 2u above round to 1 and 1 + 2^-52 in binary64; kBetaInflate covers that too.) kBoundFloor
// is added to beta0 for the underflows: with every rise at most 2^64 (the probe checks), the
// space differences, slopes and speeds within 2^+-64 (the face checks), each underflow adds at
// most 2^-1075 to one rounded product, and the factors that carry it to M stay below 2^400.
//
// Proved in Coq (proofs/gappa/ApexMarginFilter.v, apex_margin{1,2,3}_sound and _sign), operation
// by operation, for n = 1, 2, 3: the certain signs are exact, under the named hypothesis that
// four products (A^ r, the eA and size terms of Ei, and S2 (1 + 2u) eD) do not underflow; every
// other underflow is proved covered by kBoundFloor. The chain takes (1 + u)^22 <= kBetaInflate.

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <span>

#include "tents/number/filtered.hpp"
#include "tents/predicates/cone.hpp"
#include "tents/predicates/linear_algebra.hpp"

namespace tents {

namespace apex_margin_filter_detail {
inline constexpr double kUnitRoundoff = 0x1p-53;
inline constexpr double kBetaInflate = 1.0 + 0x1p-40;  // >= (1 + u)^40, and the 3 roundings of B
inline constexpr double kBoundFloor = 0x1p-600;        // every underflow (see above)
inline constexpr double kLargestRise = 0x1p64;         // rho beyond it: the ladder decides
inline constexpr double kDetFactor = 4.0;
// g = (n + 1) u for a face of dimension n: at least gamma_n / (1 - gamma_n).
inline constexpr double kGamma1 = 2 * kUnitRoundoff;
inline constexpr double kGamma2 = 3 * kUnitRoundoff;
inline constexpr double kGamma3 = 4 * kUnitRoundoff;
template <int Dim>
double gamma_bound() {
  static_assert(Dim >= 1 && Dim <= 3);
  return Dim == 1 ? kGamma1 : Dim == 2 ? kGamma2 : kGamma3;
}  // 4 u L >= gamma_3 / (1 - gamma_3) L
}  // namespace apex_margin_filter_detail

template <int Dim>
class ApexMarginFilter {
 public:
  static constexpr int kMaxCones = Dim + 3;

  // Prepares the bounds for the face (det and adj in Filtered, with their bounds) and its
  // cones. Returns false (and the filter stays off) when the filter does not apply: a cone
  // that is not isotropic or not within 2^+-64, too many cones, or a det whose sign is not
  // certain (then the ladder decides, as before).
  bool prepare(const Filtered& det, const Matrix<Filtered, Dim>& adj, std::span<const Cone> cones) {
    using namespace apex_margin_filter_detail;
    ready_ = false;
    if (cones.empty() || cones.size() > static_cast<std::size_t>(kMaxCones)) return false;
    const std::optional<int> det_sign = certain_sign(det);
    if (!det_sign || *det_sign == 0) return false;
    for (const Cone& cone : cones) {
      if (!cone.isotropic || !moderate(cone.slope) || !moderate(cone.speed)) return false;
    }
    const double u = kUnitRoundoff;
    double ea = 0.0;
    for (int i = 0; i < Dim; ++i) {
      for (int j = 0; j < Dim; ++j) {
        adj_[i][j] = adj[i][j].value;
        abs_adj_[i][j] = std::fabs(adj[i][j].value);
        ea = std::max(ea, adj[i][j].error);
      }
    }
    adj_error_ = (1 + u) * ea;
    const double d = det.value;
    const double d2 = d * d;
    const double ed = det.error;
    for (std::size_t k = 0; k < cones.size(); ++k) {
      const double s2 = cones[k].slope * cones[k].slope;
      Terms& c = terms_[k];
      c.l = s2 * d2;
      c.v2 = cones[k].speed * cones[k].speed;
      c.beta0 =
          (kDetFactor * u * c.l + s2 * (1 + 2 * u) * ed * (2 * std::fabs(d) + ed)) + kBoundFloor;
      if (!std::isfinite(c.l) || !std::isfinite(c.beta0)) return false;
    }
    count_ = static_cast<int>(cones.size());
    ready_ = true;
    return true;
  }

  bool ready() const { return ready_; }

  // The certain answer for the face with times `time` (the apex's in place), every prepared
  // cone taken, or nullopt.
  std::optional<bool> decide(const std::array<double, Dim + 1>& time) const {
    using namespace apex_margin_filter_detail;
    const double u = kUnitRoundoff;
    const double g = gamma_bound<Dim>();
    std::array<double, Dim> r{};
    std::array<double, Dim> abs_r{};
    double rho = 0.0;
    double rise_sum = 0.0;
    for (int j = 0; j < Dim; ++j) {
      r[j] = time[j + 1] - time[0];
      abs_r[j] = std::fabs(r[j]);
      rho = std::max(rho, abs_r[j]);
      rise_sum += abs_r[j];
    }
    if (!(rho <= kLargestRise)) return std::nullopt;  // NaN too
    double q = 0.0;
    double spread = 0.0;  // sum_i Ei (2 |w_i| + Ei)
    const double rise_error = adj_error_ * rise_sum;
    for (int i = 0; i < Dim; ++i) {
      double w = adj_[i][0] * r[0];
      double size = abs_adj_[i][0] * abs_r[0];
      for (int j = 1; j < Dim; ++j) {
        w += adj_[i][j] * r[j];
        size += abs_adj_[i][j] * abs_r[j];
      }
      q += w * w;
      const double e = (g + u) * (1 + g) * size + rise_error;
      spread += e * (2 * std::fabs(w) + e);
    }
    const double eq = g * q + spread;
    const double gradient_side = (1 + u) * eq + u * q;
    bool unsure = false;
    for (int k = 0; k < count_; ++k) {
      const Terms& c = terms_[k];
      const double big_r = c.v2 * q;
      const double m = c.l - big_r;
      const double bound =
          ((c.beta0 + (u * big_r + c.v2 * gradient_side)) + u * std::fabs(m)) * kBetaInflate;
      if (-m > bound) return false;
      if (!(m > bound)) unsure = true;
    }
    if (unsure) return std::nullopt;
    return true;
  }

 private:
  static bool moderate(double x) {
    const double m = std::fabs(x);
    return m >= 0x1p-64 && m <= 0x1p64;
  }
  struct Terms {
    double l = 0.0;  // fl(S2 fl(D^ D^))
    double v2 = 0.0;
    double beta0 = 0.0;
  };
  Matrix<double, Dim> adj_{};
  Matrix<double, Dim> abs_adj_{};
  double adj_error_ = 0.0;  // fl((1 + u) eA)
  std::array<Terms, kMaxCones> terms_{};
  int count_ = 0;
  bool ready_ = false;
};

}  // namespace tents
