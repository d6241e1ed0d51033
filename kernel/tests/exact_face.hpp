#pragma once
// The exact causality of a face (Rational throughout) and a cone from its slope and speed,
// the references of the apex-face tests.

#include <span>

#include "tents/number/rational.hpp"
#include "tents/predicates/causal_face.hpp"

namespace tents::test {

template <int Dim>
bool exactly_causal(const FaceCoordinates<Dim, double>& face, std::span<const Cone> cones) {
  const FaceGradient<Rational, Dim> g = face_gradient<Rational, Dim>(face);
  if (g.det.is_zero()) return false;
  for (const Cone& cone : cones) {
    if (exact_sign(cone_margin(g, cone)) < 0) return false;
  }
  return true;
}

inline Cone cone_of(double slope, double speed) {
  Cone c = Cone::from_slope(slope);
  c.speed = speed;
  return c;
}

}  // namespace tents::test
