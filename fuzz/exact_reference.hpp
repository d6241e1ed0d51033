#pragma once
// Slow, obviously-correct exact linear algebra for the differential targets: Gaussian
// elimination over rationals. Deliberately a different formula from the kernel's
// (cofactor expansions and adjugates in linear_algebra.hpp), so that a shared mistake in
// a formula cannot hide.

#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "check.hpp"
#include "tents/number/filtered.hpp"
#include "tents/number/rational.hpp"

namespace tents::fuzz {

using RationalMatrix = std::vector<std::vector<Rational>>;

// det(m) by elimination with row swaps.
inline Rational reference_determinant(RationalMatrix m) {
  const std::size_t n = m.size();
  Rational det(1);
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    while (pivot < n && m[pivot][col] == 0) ++pivot;
    if (pivot == n) return Rational(0);
    if (pivot != col) {
      std::swap(m[pivot], m[col]);
      det = -det;
    }
    det *= m[col][col];
    for (std::size_t r = col + 1; r < n; ++r) {
      const Rational factor = m[r][col] / m[col][col];
      for (std::size_t c = col; c < n; ++c) m[r][c] -= factor * m[col][c];
    }
  }
  return det;
}

// The inverse of m by Gauss-Jordan; false when m is singular.
inline bool reference_inverse(RationalMatrix m, RationalMatrix* inverse) {
  const std::size_t n = m.size();
  RationalMatrix inv(n, std::vector<Rational>(n, Rational(0)));
  for (std::size_t i = 0; i < n; ++i) inv[i][i] = 1;
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    while (pivot < n && m[pivot][col] == 0) ++pivot;
    if (pivot == n) return false;
    std::swap(m[pivot], m[col]);
    std::swap(inv[pivot], inv[col]);
    const Rational scale = m[col][col];
    for (std::size_t c = 0; c < n; ++c) {
      m[col][c] /= scale;
      inv[col][c] /= scale;
    }
    for (std::size_t r = 0; r < n; ++r) {
      if (r == col || m[r][col] == 0) continue;
      const Rational factor = m[r][col];
      for (std::size_t c = 0; c < n; ++c) {
        m[r][c] -= factor * m[col][c];
        inv[r][c] -= factor * inv[col][c];
      }
    }
  }
  *inverse = std::move(inv);
  return true;
}

inline int sign_of(const Rational& x) {
  return x.sign() > 0 ? 1 : x.sign() < 0 ? -1 : 0;
}

// The filter's contract against the exact value: |exact - value| <= error (checked exactly,
// when the filter's numbers are finite), and a sign it claims is the exact sign.
inline void check_filter_bound(const Filtered& f, const Rational& exact) {
  if (!std::isfinite(f.value) || !std::isfinite(f.error)) return;
  Rational gap = to_rational(f.value) - exact;
  if (gap < 0) gap = -gap;
  require(gap <= to_rational(f.error), "filter error bound does not hold");
  const std::optional<int> s = certain_sign(f);
  require(!s || *s == sign_of(exact), "filter claims a wrong sign");
}

}  // namespace tents::fuzz
