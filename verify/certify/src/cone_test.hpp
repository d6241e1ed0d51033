#pragma once
// The certifier's own test of a face against the cones at its vertices, written apart from
// the kernel's causal_face.hpp so that the pitcher and its judge do not share a formula.
//
// The face's N + 1 points P_0..P_N lie in R^(N+1) (time last). With the edge vectors
// E_i = P_i - P_0 (i = 1..N) as rows of an N x (N+1) matrix, the hyperplane through the face
// has the normal of cofactors
//
//     n_j = (-1)^(N+j) det(E without column j),   j = 0..N,
//
// so that n . (q - P_0) = det[E; q - P_0] = orientation_sign(P_0, ..., P_N, q)'s determinant
// (orientation.hpp), and n_t = n_N is the determinant of the projected edges: zero iff the
// space projection is degenerate. On the face t = t_0 - (n_x / n_t) . (y - y_0): the gradient
// is g = -n_x / n_t, and the cone speed^2 g^T M g <= slope^2 becomes, free of division,
//
//     speed^2 n_x^T M n_x <= slope^2 n_t^2,   n_t != 0.
//
// With --lipschitz L the bound is the smallest slope the field can reach on the face,
// s_face = min_u sigma_u - L diam (sigma_u = slope_u / speed_u, diam = the largest distance
// between two vertices' space positions), and the test at each vertex v is
// sqrt(g^T M_v g) <= s_face with s_face > 0. Multiplied by speed_u |n_t| and written as
// sqrt(A) + sqrt(B) <= sqrt(C) (A = speed_u^2 n_x^T M_v n_x, B = L^2 speed_u^2 n_t^2 D_ab,
// C = slope_u^2 n_t^2, D_ab a squared distance), it holds iff C - A - B >= 0 and
// (C - A - B)^2 >= 4AB: no square root is ever rounded. Taking it for EVERY u and every pair
// (a, b) is taking it for the smallest slope and the diameter, without deciding which they are.
//
// Each decision runs as a filter on doubles (Filtered), then exactly (Dyadic, then Rational),
// or exactly at once for rational inputs.

#include <array>
#include <cstdint>
#include <limits>

#include "tents/number/filtered.hpp"
#include "tents/number/rational.hpp"
#include "tents/predicates/cone.hpp"

namespace tents::verify::detail {

template <int N, class Input>
struct ConeFace {
  std::array<std::array<Input, N + 1>, N + 1> points;  // the N + 1 vertices, time last
  std::array<BasicCone<Input>, N + 1> cones;           // the cone at each vertex
  // The vertices' fixed-point coordinates (fixed_point.hpp) on the double path, or null:
  // the exact stage then runs in fixed-width integers where it can.
  std::array<const std::int64_t*, N + 1> fixed{};
};

// --lipschitz L in the forms the stages need.
struct Lipschitz {
  explicit Lipschitz(const Rational& value);
  Rational exact;
  double nearest = 0.0;
  bool is_double = false;  // nearest == exact: the dyadic stage can take it
  Filtered filtered;       // nearest, with a bound on |exact - nearest|
};

// Rigorous bounds on a face's slope ratio: lo <= ratio <= hi.
struct RatioBounds {
  double lo = 0.0;
  double hi = std::numeric_limits<double>::max();
};

struct ConeTest {
  bool causal = false;
  int up = 0;  // sign of n_t when causal: the side of the face that lies above it
  // The face's slope ratio: the largest over its vertices of sqrt(g^T M_v g) / bound, with
  // bound = slope_v / speed_v, or s_face under --lipschitz. Capped at the largest double
  // (also the ratio of a face whose s_face is <= 0). Infinite only where n_t = 0.
  bool vertical = false;  // n_t = 0: not causal, the ratio is infinite
  RatioBounds ratio;      // when not vertical
};

// Decides the face (one filter or exact decision in filter_stats). `lipschitz` may be null.
template <int N, class Input>
ConeTest test_face(const ConeFace<N, Input>& face, const Lipschitz* lipschitz);

// sign(ratio - x) exactly, for a face with n_t != 0 and a double x >= 0. Not counted in
// filter_stats: it is for the report's figure, not a decision.
template <int N, class Input>
int compare_ratio(const ConeFace<N, Input>& face, const Lipschitz* lipschitz, double x);

// The ratio rounded to the nearest double (ties to even; capped at the largest double), for
// a face with n_t != 0. `bounds` only speeds it up: they are checked, not trusted.
template <int N, class Input>
double rounded_ratio(const ConeFace<N, Input>& face, const Lipschitz* lipschitz,
                     RatioBounds bounds = {});

}  // namespace tents::verify::detail
