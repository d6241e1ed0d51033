#pragma once
// Orientation signs on the double path's hot loops (winding, conformity), by vertex ids:
// a semi-static filter in plain doubles, then the exact fixed-point determinant
// (fixed_point.hpp), and the kernel's orientation_sign only when the mesh has no fixed-point
// form. Each stage is exact where it answers, so the sign is the orientation_sign's.
//
// The filter. With a_ij = p_(i+1),j - p_0,j rounded once (|â - a| <= u |a|, u = 2^-53,
// exact when the result is subnormal), the determinant expanded along the rows in doubles
// gives each of its D! monomials with at most k = D + (D - 1) + D (D - 1) / 2 rounding
// factors (1 + d_i), |d_i| <= u: the D differences, D - 1 products, and at most m - 1 sums
// in each minor of order m. The permanent P^ (the same expansion over |â|) has at most k as
// well, so |det^ - det| <= ((1 + u)^k - 1) / (1 - u)^k P^ < 16 u P^ for D <= 4 (k <= 13).
// That needs no overflow and no underflow: every non-zero |â| in [2^-240, 2^240] keeps
// products of up to four entries, sums of up to 24 of them and 2^-49 P^ normal. Then
// |det^| > 2^-49 P^ (16 u P^, an exact scaling) fixes the sign, and P^ = 0 means every
// monomial has a zero entry (â = 0 iff a = 0): det = 0 exactly. Proved for D = 2, 3, 4 in
// proofs/gappa/CertifyOrientation.v (certify_orientation{2,3,4}_error, _sign).

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <vector>

#include "fixed_point.hpp"
#include "internal.hpp"
#include "tents/number/sign.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents::verify::detail {

// The filter's relative bound 2^-49 = 16 u on |det^ - det| / P^ (see above; listed in
// proofs/gappa/constants.txt, the value proved in proofs/gappa/CertifyOrientation.v).
inline constexpr double kOrientationFilterBound = 0x1p-49;

// The determinant and permanent of the D x D rows, minor of the rows from `row` over the
// columns not in `used`, in doubles.
template <int D>
void double_minor(const std::array<std::array<double, D>, D>& m, int row, unsigned used,
                  double& det, double& perm) {
  det = 0.0;
  perm = 0.0;
  bool plus = true;
  for (int c = 0; c < D; ++c) {
    if (used & (1u << c)) continue;
    double d = 1.0, p = 1.0;
    if (row < D - 1) double_minor<D>(m, row + 1, used | (1u << c), d, p);
    const double x = m[row][c];
    d *= x;
    p *= std::fabs(x);
    det = plus ? det + d : det - d;
    perm += p;
    plus = !plus;
  }
}

// The filter's sign, or nullopt.
template <int D>
std::optional<int> filtered_orientation(const std::vector<double>& coordinates, const int* ids) {
  static_assert(D >= 1 && D <= 4);
  std::array<std::array<double, D>, D> rows;
  const double* p0 = coordinates.data() + static_cast<std::size_t>(ids[0]) * D;
  for (int i = 0; i < D; ++i) {
    const double* p = coordinates.data() + static_cast<std::size_t>(ids[i + 1]) * D;
    for (int j = 0; j < D; ++j) {
      const double a = p[j] - p0[j];
      const double m = std::fabs(a);
      // NaN fails both comparisons and so returns here.
      if (a != 0.0 && !(m >= 0x1p-240 && m <= 0x1p240)) return std::nullopt;
      rows[i][j] = a;
    }
  }
  double det = 0.0, perm = 0.0;
  double_minor<D>(rows, 0, 0, det, perm);
  if (perm == 0.0) return 0;
  const double bound = perm * kOrientationFilterBound;
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return std::nullopt;
}

// The exact sign of det[p_1 - p_0; ...; p_D - p_0] for the vertices ids[0..D], D = N + 1
// coordinates per vertex. `fixed` is the fixed-point form of `coordinates` (empty: none).
// Counted in filter_stats as orientation_sign counts.
template <int D>
int orientation_of(const std::vector<double>& coordinates, const std::vector<std::int64_t>& fixed,
                   const int* ids) {
  if (const std::optional<int> quick = filtered_orientation<D>(coordinates, ids)) {
    ++filter_stats().decided_by_filter;
    return *quick;
  }
  if (!fixed.empty()) {
    ++filter_stats().needed_exact;
    return fixed_point_sign<D>(fixed, ids);
  }
  SimplexPoints<D, double> points;
  for (int i = 0; i <= D; ++i) {
    for (int j = 0; j < D; ++j)
      points[i][j] = coordinates[static_cast<std::size_t>(ids[i]) * D + j];
  }
  return orientation_sign<D>(points);
}

// The same for the Work's vertices (D = n + 1), on either path.
template <int D, class Input>
int orientation_by_ids(const Work<Input>& work, const std::array<int, D + 1>& ids) {
  if constexpr (std::is_same_v<Input, double>) {
    return orientation_of<D>(work.coordinates, work.fixed, ids.data());
  } else {
    SimplexPoints<D, Input> points;
    for (int i = 0; i <= D; ++i) {
      for (int j = 0; j < D; ++j) points[i][j] = work.coordinate(ids[i], j);
    }
    return orientation_sign<D>(points);
  }
}

}  // namespace tents::verify::detail
