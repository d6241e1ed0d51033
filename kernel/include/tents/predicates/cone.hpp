#pragma once
// The cone constraint at one vertex: a convex set of admissible front gradients g in R^n,
//
//     speed^2 * g^T M g <= slope^2,
//
// with M symmetric positive definite (identity when isotropic). Isotropic slope s is
// {speed 1, slope s, M = I}; wave speed c is {speed c, slope 1, M = I}; the paper's
// orientation-dependent alpha(x, theta) is a general M. All entries are exact numbers
// (doubles or rationals), so that no constraint is rounded on its way into a predicate.

#include <array>

namespace tents {

template <class Scalar>
struct BasicCone {
  Scalar speed = Scalar(1);
  Scalar slope = Scalar(1);
  bool isotropic = true;
  // Upper triangle of M, packed by columns: (0,0) (0,1) (1,1) (0,2) (1,2) (2,2).
  std::array<Scalar, 6> metric{Scalar(1), Scalar(0), Scalar(1), Scalar(0), Scalar(0), Scalar(1)};

  static BasicCone from_slope(Scalar s) {
    BasicCone c;
    c.slope = s;
    return c;
  }
  static BasicCone from_wave_speed(Scalar c) {
    BasicCone cone;
    cone.speed = c;
    return cone;
  }
};

using Cone = BasicCone<double>;

constexpr int packed_index(int i, int j) {
  return i <= j ? j * (j + 1) / 2 + i : i * (i + 1) / 2 + j;
}

}  // namespace tents
