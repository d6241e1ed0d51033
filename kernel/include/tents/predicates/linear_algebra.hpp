#pragma once
// Determinants and adjugates of small matrices (size 1 to 4), written once over the number
// type so that the same formula runs as a filter (Filtered) and exactly (Rational).

#include <array>

namespace tents {

template <class Number, int Size>
using Matrix = std::array<std::array<Number, Size>, Size>;

template <class Number, int Size>
Number determinant(const Matrix<Number, Size>& m) {
  if constexpr (Size == 1) {
    return m[0][0];
  } else if constexpr (Size == 2) {
    return m[0][0] * m[1][1] - m[0][1] * m[1][0];
  } else if constexpr (Size == 3) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  } else {
    static_assert(Size == 4, "determinants are provided up to size 4");
    // Laplace expansion along the first two rows: six 2x2 minors times their complements.
    const Number s0 = m[0][0] * m[1][1] - m[1][0] * m[0][1];
    const Number s1 = m[0][0] * m[1][2] - m[1][0] * m[0][2];
    const Number s2 = m[0][0] * m[1][3] - m[1][0] * m[0][3];
    const Number s3 = m[0][1] * m[1][2] - m[1][1] * m[0][2];
    const Number s4 = m[0][1] * m[1][3] - m[1][1] * m[0][3];
    const Number s5 = m[0][2] * m[1][3] - m[1][2] * m[0][3];
    const Number c5 = m[2][2] * m[3][3] - m[3][2] * m[2][3];
    const Number c4 = m[2][1] * m[3][3] - m[3][1] * m[2][3];
    const Number c3 = m[2][1] * m[3][2] - m[3][1] * m[2][2];
    const Number c2 = m[2][0] * m[3][3] - m[3][0] * m[2][3];
    const Number c1 = m[2][0] * m[3][2] - m[3][0] * m[2][2];
    const Number c0 = m[2][0] * m[3][1] - m[3][0] * m[2][1];
    return s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
  }
}

// adj(m) with adj(m) * m = det(m) * I.
template <class Number, int Size>
Matrix<Number, Size> adjugate(const Matrix<Number, Size>& m) {
  Matrix<Number, Size> adj{};
  if constexpr (Size == 1) {
    adj[0][0] = Number(1.0);
  } else if constexpr (Size == 2) {
    adj[0][0] = m[1][1];
    adj[0][1] = -m[0][1];
    adj[1][0] = -m[1][0];
    adj[1][1] = m[0][0];
  } else {
    static_assert(Size == 3, "adjugates are provided up to size 3");
    adj[0][0] = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    adj[0][1] = m[0][2] * m[2][1] - m[0][1] * m[2][2];
    adj[0][2] = m[0][1] * m[1][2] - m[0][2] * m[1][1];
    adj[1][0] = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    adj[1][1] = m[0][0] * m[2][2] - m[0][2] * m[2][0];
    adj[1][2] = m[0][2] * m[1][0] - m[0][0] * m[1][2];
    adj[2][0] = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    adj[2][1] = m[0][1] * m[2][0] - m[0][0] * m[2][1];
    adj[2][2] = m[0][0] * m[1][1] - m[0][1] * m[1][0];
  }
  return adj;
}

}  // namespace tents
