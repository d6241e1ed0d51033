#pragma once
// The double path's coordinates as 64-bit fixed-point integers x * 2^E, one E for the whole
// mesh (the largest number of fraction bits of any coordinate), and exact determinants of
// their differences in WideInteger: no allocation and no filter, since they are exact.
//
// It applies when every |x| * 2^E < 2^61. Then each entry p_i - p_0 of a D x D difference
// matrix has |entry| < 2^62, and |det| <= D! * (2^62)^D <= 24 * 2^248 < 2^253 for D <= 4:
// inside WideInteger<4>'s range [-2^255, 2^255), so the modular arithmetic gives the exact
// determinant (wide_integer.hpp).

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "wide_integer.hpp"

namespace tents::verify::detail {

// E: the largest number of fraction bits of any coordinate (at least 0).
long fixed_point_exponent(const std::vector<double>& coordinates);

// Every coordinate times 2^exponent, or nullopt when one of them is not below 2^61 in
// magnitude (or the exponent is out of reach).
std::optional<std::vector<std::int64_t>> small_fixed_point(const std::vector<double>& coordinates,
                                                           long exponent);

template <int D>
using IntegerRows = std::array<std::array<std::int64_t, D>, D>;

// Laplace expansion along row `row` over the columns not in `used`.
template <int D>
WideInteger<4> wide_minor(const IntegerRows<D>& m, int row, unsigned used) {
  WideInteger<4> sum;
  bool plus = true;
  for (int c = 0; c < D; ++c) {
    if (used & (1u << c)) continue;
    const WideInteger<4> term = row == D - 1
                                    ? WideInteger<4>::from(m[row][c])
                                    : wide_minor<D>(m, row + 1, used | (1u << c)).times(m[row][c]);
    if (plus) {
      sum += term;
    } else {
      sum -= term;
    }
    plus = !plus;
  }
  return sum;
}

// det[p_1 - p_0; ...; p_D - p_0] of the vertices `ids`, from D fixed-point numbers per vertex.
template <int D>
WideInteger<4> fixed_point_determinant(const std::vector<std::int64_t>& fixed, const int* ids) {
  IntegerRows<D> rows;
  const std::int64_t* p0 = fixed.data() + static_cast<std::size_t>(ids[0]) * D;
  for (int i = 0; i < D; ++i) {
    const std::int64_t* p = fixed.data() + static_cast<std::size_t>(ids[i + 1]) * D;
    for (int j = 0; j < D; ++j) rows[i][j] = p[j] - p0[j];
  }
  return wide_minor<D>(rows, 0, 0);
}

__extension__ typedef __int128 SignedWord2;

// The sign of det[p_1 - p_0; ...; p_D - p_0], as fixed_point_determinant(...).sign(), in
// 128-bit words for D <= 3. Entries are below 2^62 (see above), so a 2 x 2 minor is below
// 2^125. For D = 3, det = sum_j a_j m_j (a_j < 2^62, m_j = h_j 2^64 + l_j, 0 <= l_j < 2^64,
// |h_j| < 2^61) = H 2^64 + L with H = sum_j a_j h_j (< 3 2^123) and L = sum_j a_j l_j kept
// in [0, 2^64) by moving its carries into H (each a_j l_j is below 2^126): then the sign is
// H's, or L's when H = 0.
template <int D>
int fixed_point_sign(const std::vector<std::int64_t>& fixed, const int* ids) {
  if constexpr (D > 3) {
    return fixed_point_determinant<D>(fixed, ids).sign();
  } else {
    std::int64_t r[D][D];
    const std::int64_t* p0 = fixed.data() + static_cast<std::size_t>(ids[0]) * D;
    for (int i = 0; i < D; ++i) {
      const std::int64_t* p = fixed.data() + static_cast<std::size_t>(ids[i + 1]) * D;
      for (int j = 0; j < D; ++j) r[i][j] = p[j] - p0[j];
    }
    const auto product = [](std::int64_t a, std::int64_t b) {
      return static_cast<SignedWord2>(a) * b;
    };
    if constexpr (D == 1) {
      return r[0][0] > 0 ? 1 : (r[0][0] < 0 ? -1 : 0);
    } else if constexpr (D == 2) {
      const SignedWord2 det = product(r[0][0], r[1][1]) - product(r[0][1], r[1][0]);
      return det > 0 ? 1 : (det < 0 ? -1 : 0);
    } else {
      const SignedWord2 m[3] = {product(r[1][1], r[2][2]) - product(r[1][2], r[2][1]),
                                product(r[1][2], r[2][0]) - product(r[1][0], r[2][2]),
                                product(r[1][0], r[2][1]) - product(r[1][1], r[2][0])};
      SignedWord2 high = 0, low = 0;
      for (int j = 0; j < 3; ++j) {
        const SignedWord2 h = m[j] >> 64;  // floor: m = h 2^64 + l
        const auto l = static_cast<std::uint64_t>(m[j]);
        high += static_cast<SignedWord2>(r[0][j]) * h;
        low += static_cast<SignedWord2>(r[0][j]) * static_cast<SignedWord2>(l);
        high += low >> 64;
        low = static_cast<std::uint64_t>(low);
      }
      return high > 0 ? 1 : (high < 0 ? -1 : (low > 0 ? 1 : 0));
    }
  }
}

}  // namespace tents::verify::detail
