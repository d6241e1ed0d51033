// ApexFace (apex_face.hpp) decides the probes of one apex search; every answer must be the
// exact one whichever of its stages gives it: the semi-static filter, the expansion around a
// root (built at the second probe that needs the double-word stage), or the exact stages.
// The probes walk across a face's root a few ulps at a time, as the apex search does.

#include "tents/predicates/apex_face.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "exact_face.hpp"

namespace tents {
namespace {

using test::cone_of;
using test::exactly_causal;

// Probes t, then the doubles around it in the order the search takes them (up, down, up by
// more), each checked against the exact answer. Returns the number of probes.
template <int Dim>
int walk(ApexFace<Dim>& apex, FaceCoordinates<Dim, double> face, int slot,
         std::span<const Cone> cones, double t) {
  const int steps[] = {0, 1, -1, 2, -2, 3, 1, 0, -4, 8, 0, 1};
  int probes = 0;
  for (int step : steps) {
    double x = t;
    for (int s = 0; s < std::abs(step); ++s) x = std::nextafter(x, step > 0 ? HUGE_VAL : -HUGE_VAL);
    face.time[slot] = x;
    EXPECT_EQ(apex.causal(x), exactly_causal<Dim>(face, cones)) << "t = " << x;
    ++probes;
  }
  return probes;
}

template <int Dim>
void check_random_roots(std::uint64_t seed, int cases) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> pick(0.5, 2.0);
  for (int c = 0; c < cases; ++c) {
    FaceCoordinates<Dim, double> face{};
    for (int i = 0; i <= Dim; ++i) {
      for (int j = 0; j < Dim; ++j) face.space[i][j] = 0.1 * (unit(rng) + (i == j + 1 ? 2 : 0));
      face.time[i] = 0.25 + 0.02 * unit(rng);
    }
    const int slot = static_cast<int>(c % (Dim + 1));
    std::vector<Cone> cones = {cone_of(pick(rng), 1.0)};
    if (c % 2 == 0) cones.push_back(cone_of(pick(rng), pick(rng)));
    auto causal_at = [&](double t) {
      FaceCoordinates<Dim, double> f = face;
      f.time[slot] = t;
      return exactly_causal<Dim>(f, cones);
    };
    double lo = face.time[slot];
    double hi = lo + 1.0;
    if (!causal_at(lo) || causal_at(hi)) continue;
    for (int k = 0; k < 70; ++k) {
      const double mid = 0.5 * (lo + hi);
      (causal_at(mid) ? lo : hi) = mid;
    }
    ApexFace<Dim> apex;
    apex.prepare(face, slot, cones);
    walk<Dim>(apex, face, slot, cones, lo);
  }
}

TEST(ApexFace, ProbesAcrossARootAreExactIn1D2D3D) {
  check_random_roots<1>(31, 200);
  check_random_roots<2>(32, 200);
  check_random_roots<3>(33, 100);
}

// A face exactly on its cone: the unit right triangle with time rising by 1 along x has
// |grad t| = 1, so at slope 1 its margin is exactly zero at the apex time 1. The exact stage
// finds the zero, and the expansion around it must then decide the neighbours of 1 exactly.
TEST(ApexFace, AMarginExactlyZeroAtTheFirstExactProbe) {
  FaceCoordinates<2, double> face{};
  face.space = {{{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}}};
  face.time = {0.0, 1.0, 0.0};
  const Cone cones[1] = {cone_of(1.0, 1.0)};
  ApexFace<2> apex;
  apex.prepare(face, 1, cones);
  walk<2>(apex, face, 1, cones, 1.0);
  ApexFace<2> below;
  below.prepare(face, 1, cones);
  EXPECT_TRUE(below.causal(1.0));
  EXPECT_FALSE(below.causal(std::nextafter(1.0, 2.0)));
  EXPECT_TRUE(below.causal(std::nextafter(1.0, 0.0)));
  EXPECT_FALSE(below.causal(-1.5));  // |grad t| = 1.5 there
}

}  // namespace
}  // namespace tents

namespace tents {
namespace {

// Regression (properties.BoxProgress.GradedIntervalsReachTWithinBound, a 1D graded interval
// at 2^60 pitched to T = 2^64): a face whose space differences exceed 2^64 is decided by the
// exact ladder alone, and an expansion built for the face prepared before it in the same
// object must not decide its probes. It did (P kept as exactly zero from the other face).
TEST(ApexFace, AnExpansionDoesNotOutliveItsFace) {
  const Cone cones[1] = {cone_of(1.0, 1.0)};
  ApexFace<1> apex;
  // Exactly on the cone at t0 = 0x1.6p+63 (rise 2^62 over 2^62): P = 0, and an expansion
  // around t0 from which the probes below are exact differences.
  FaceCoordinates<1, double> near{};
  near.space = {{{0.0}, {0x1p+62}}};
  near.time = {0x1.cp+62, 0x1.6p+63};
  apex.prepare(near, 1, cones);
  walk<1>(apex, near, 1, cones, 0x1.6p+63);
  FaceCoordinates<1, double> wide{};
  wide.space = {{{0x1.d64p+62}, {0x1.7d5p+65}}};
  wide.time = {0x1.0b2p+63, 0.0};
  apex.prepare(wide, 1, cones);
  for (double t : {0x1.6p+63, 0x1p+64, std::nextafter(0x1p+64, 0.0), 0x1.ffffffffffe01p+63}) {
    wide.time[1] = t;
    EXPECT_EQ(apex.causal(t), exactly_causal<1>(wide, cones)) << t;
  }
}

}  // namespace
}  // namespace tents
