// Decisions 2 and 3 on every interior face, and the side below it (for decision 5).
//
// Sign conventions. With the face's vertices f_0..f_n in key order (ascending ids, the same
// order for both simplices) and q a point, side(q) = orientation_sign(f_0, ..., f_n, q)
// (orientation.hpp: the sign of det[f_1 - f_0; ...; f_n - f_0; q - f_0], time last).
//  - Conforming: side(a) and side(b) of the two opposite vertices are non-zero and differ.
//  - Above: q lies above the face (larger t on the vertical through q) iff side(q) equals
//    side(f_0 + e_t). Expanding that determinant along its last row (0, ..., 0, 1) leaves the
//    n x n determinant of the projected rows (y_i - y_0): det(Dm) of causal_face.hpp, which
//    is non-zero on a causal face. So no point f_0 + e_t (inexact in doubles) is formed.

#include <cmath>
#include <limits>
#include <type_traits>

#include "internal.hpp"
#include "tents/predicates/causal_face.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents::verify::detail {
namespace {

double approx(double x) {
  return x;
}
double approx(const Rational& x) {
  return nearest_double(x);
}

Cone approx(const Cone& c) {
  return c;
}
Cone approx(const ExactCone& c) {
  Cone out;
  out.speed = nearest_double(c.speed);
  out.slope = nearest_double(c.slope);
  out.isotropic = c.isotropic;
  for (std::size_t i = 0; i < c.metric.size(); ++i) out.metric[i] = nearest_double(c.metric[i]);
  return out;
}

// For messages only: max over the face's vertices of speed |g|_M / slope, in doubles;
// infinity for a face whose projection looks degenerate.
template <int N, class Input>
double slope_ratio(const Work<Input>& work, const FaceKey& key,
                   const FaceCoordinates<N, Input>& face) {
  FaceCoordinates<N, double> rounded;
  for (int i = 0; i <= N; ++i) {
    for (int j = 0; j < N; ++j) rounded.space[i][j] = approx(face.space[i][j]);
    rounded.time[i] = approx(face.time[i]);
  }
  const FaceGradient<double, N> g = face_gradient<double, N>(rounded);
  if (g.det == 0.0) return std::numeric_limits<double>::infinity();
  double ratio = 0.0;
  for (int i = 0; i <= N; ++i) {
    Cone cone = approx(work.cone(key[i]));
    const double speed = cone.speed, slope = cone.slope;
    cone.speed = 1.0;
    cone.slope = 0.0;  // now the margin is -(w^T M w)
    const double quadratic = -cone_margin(g, cone);
    ratio =
        std::max(ratio, speed * std::sqrt(std::max(quadratic, 0.0)) / (slope * std::fabs(g.det)));
  }
  return ratio;
}

// Two vertices of the face on one vertical line (a tent pole): the projection is degenerate,
// so the face is not causal. Exact equality, no arithmetic; worth it because a determinant
// that is exactly zero is never certain to the filter (its products carry an underflow
// allowance), and poles are a large share of the faces of any tent mesh.
template <int N, class Input>
bool has_vertical_edge(const FaceCoordinates<N, Input>& face) {
  for (int a = 0; a <= N; ++a) {
    for (int b = a + 1; b <= N; ++b) {
      if (face.space[a] == face.space[b]) return true;
    }
  }
  return false;
}

}  // namespace

template <int N, class Input>
std::vector<FaceDecision> decide_faces(const Work<Input>& work, const FaceTable& table) {
  constexpr int D = N + 1;
  std::vector<FaceDecision> decisions(table.interior.size());
  for (std::size_t f = 0; f < table.interior.size(); ++f) {
    const SharedFace& face = table.interior[f];
    FaceDecision& decision = decisions[f];
    SimplexPoints<D, Input> points;
    FaceCoordinates<N, Input> coordinates;
    std::array<BasicCone<Input>, N + 1> cones;
    for (int i = 0; i <= N; ++i) {
      for (int j = 0; j < D; ++j) points[i][j] = work.coordinate(face.key[i], j);
      for (int j = 0; j < N; ++j) coordinates.space[i][j] = work.coordinate(face.key[i], j);
      coordinates.time[i] = work.coordinate(face.key[i], N);
      cones[i] = work.cone(face.key[i]);
    }
    std::array<int, 2> side{};
    for (int k = 0; k < 2; ++k) {
      const int opposite =
          work.simplices[static_cast<std::size_t>(face.simplex[k]) * (N + 2) + face.local[k]];
      for (int j = 0; j < D; ++j) points[D][j] = work.coordinate(opposite, j);
      side[k] = orientation_sign<D>(points);
    }
    decision.conforming = side[0] * side[1] < 0;
    if (has_vertical_edge<N>(coordinates)) {
      decision.ratio = std::numeric_limits<double>::infinity();
      continue;  // not causal (and no direction is needed)
    }
    decision.causal =
        face_is_causal<N, Input, Input>(coordinates, std::span<const BasicCone<Input>>(cones));
    decision.ratio = slope_ratio<N>(work, face.key, coordinates);
    if (decision.causal && decision.conforming) {
      const int up = decide_sign<Input>([&](auto tag) {
        using Number = typename decltype(tag)::type;
        return face_gradient<Number, N>(coordinates).det;  // side(f_0 + e_t), see above
      });
      decision.below = side[0] == up ? 1 : 0;  // side 0 is above: side 1 is below
    }
  }
  return decisions;
}

#define TENTS_INSTANTIATE(N, T) \
  template std::vector<FaceDecision> decide_faces<N, T>(const Work<T>&, const FaceTable&);
TENTS_INSTANTIATE(1, double)
TENTS_INSTANTIATE(2, double)
TENTS_INSTANTIATE(3, double)
TENTS_INSTANTIATE(1, Rational)
TENTS_INSTANTIATE(2, Rational)
TENTS_INSTANTIATE(3, Rational)
#undef TENTS_INSTANTIATE

}  // namespace tents::verify::detail
