// The semi-static filter of the apex margin (apex_margin_filter.hpp) against the exact margin:
// every answer it is sure of is the exact one, on random faces in 1D, 2D and 3D at many scales
// and on probes a few ulps from a face's root, where the filter is meant to give up.

#include "tents/predicates/apex_margin_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "exact_face.hpp"
#include "tents/predicates/causal_face.hpp"

namespace tents {
namespace {

using test::cone_of;
using test::exactly_causal;

template <int Dim>
std::optional<bool> filtered(const FaceCoordinates<Dim, double>& face,
                             std::span<const Cone> cones) {
  Matrix<Filtered, Dim> rows{};
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) {
      rows[i][j] = Filtered(face.space[i + 1][j]) - Filtered(face.space[0][j]);
    }
  }
  ApexMarginFilter<Dim> filter;
  if (!filter.prepare(determinant<Filtered, Dim>(rows), adjugate<Filtered, Dim>(rows), cones)) {
    return std::nullopt;
  }
  return filter.decide(face.time);
}

struct Counts {
  long decided = 0;
  long total = 0;
};

// Random faces with coordinates near 2^scale and times rising at about the cone's slope, so
// that about half are causal; the apex (vertex 0) is moved a few ulps around the time at
// which the margin of the first cone changes sign, found by bisection in doubles.
template <int Dim>
Counts check_random_faces(std::uint64_t seed, int cases, int scale, bool near_root) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> slope_pick(0.5, 2.0);
  const double size = std::ldexp(1.0, scale);
  Counts counts;
  for (int c = 0; c < cases; ++c) {
    FaceCoordinates<Dim, double> face{};
    for (int i = 0; i <= Dim; ++i) {
      for (int j = 0; j < Dim; ++j) face.space[i][j] = size * (unit(rng) + (i == j + 1 ? 2 : 0));
      face.time[i] = 0.25 + size * 0.3 * unit(rng);
    }
    std::vector<Cone> cones = {cone_of(slope_pick(rng), 1.0)};
    if (c % 3 == 0) cones.push_back(cone_of(slope_pick(rng), slope_pick(rng)));
    if (near_root) {
      auto causal_double = [&](double t) {
        FaceCoordinates<Dim, double> f = face;
        f.time[0] = t;
        return exactly_causal<Dim>(f, cones);
      };
      double lo = face.time[0];
      double hi = face.time[0] + 4 * size;
      if (causal_double(lo) && !causal_double(hi)) {
        for (int k = 0; k < 60; ++k) {
          const double mid = 0.5 * (lo + hi);
          (causal_double(mid) ? lo : hi) = mid;
        }
        face.time[0] = lo;
        const int step = static_cast<int>(c % 9) - 4;
        for (int s = 0; s < std::abs(step); ++s) {
          face.time[0] = std::nextafter(face.time[0], step > 0 ? HUGE_VAL : -HUGE_VAL);
        }
      }
    }
    const std::optional<bool> quick = filtered<Dim>(face, cones);
    ++counts.total;
    if (quick) {
      ++counts.decided;
      EXPECT_EQ(*quick, exactly_causal<Dim>(face, cones))
          << "seed " << seed << " case " << c << " scale " << scale;
    }
  }
  return counts;
}

TEST(ApexMarginFilter, EveryCertainAnswerIsExactIn1D2D3DAtManyScales) {
  for (int scale : {-60, -7, 0, 5, 60}) {
    const Counts c1 = check_random_faces<1>(11, 300, scale, false);
    const Counts c2 = check_random_faces<2>(12, 300, scale, false);
    const Counts c3 = check_random_faces<3>(13, 300, scale, false);
    // Far from the roots the filter is meant to decide nearly everything.
    EXPECT_GT(c1.decided, c1.total * 9 / 10) << scale;
    EXPECT_GT(c2.decided, c2.total * 9 / 10) << scale;
    EXPECT_GT(c3.decided, c3.total * 9 / 10) << scale;
  }
}

TEST(ApexMarginFilter, ProbesNextToTheRootAreExactOrLeftToTheLadder) {
  for (int scale : {-7, 0, 3}) {
    check_random_faces<1>(21, 200, scale, true);
    check_random_faces<2>(22, 200, scale, true);
    check_random_faces<3>(23, 100, scale, true);
  }
}

TEST(ApexMarginFilter, DoesNotApplyOutsideItsAssumptions) {
  Matrix<Filtered, 2> rows{};
  rows[0] = {Filtered(1.0), Filtered(0.0)};
  rows[1] = {Filtered(0.0), Filtered(1.0)};
  const Filtered det = determinant<Filtered, 2>(rows);
  const Matrix<Filtered, 2> adj = adjugate<Filtered, 2>(rows);
  ApexMarginFilter<2> filter;
  const Cone steep[1] = {cone_of(0x1p70, 1.0)};
  EXPECT_FALSE(filter.prepare(det, adj, steep));
  Cone aniso = cone_of(1.0, 1.0);
  aniso.isotropic = false;
  const Cone skew[1] = {aniso};
  EXPECT_FALSE(filter.prepare(det, adj, skew));
  const Cone unit[1] = {cone_of(1.0, 1.0)};
  ASSERT_TRUE(filter.prepare(det, adj, unit));
  // A rise beyond 2^64, infinite or NaN is left to the ladder.
  EXPECT_EQ(filter.decide({0.0, 0x1p65, 0.0}), std::nullopt);
  EXPECT_EQ(filter.decide({0.0, HUGE_VAL, 0.0}), std::nullopt);
  EXPECT_EQ(filter.decide({0.0, std::nan(""), 0.0}), std::nullopt);
  EXPECT_EQ(filter.decide({0.0, 0.5, 0.5}), std::optional<bool>(true));
  EXPECT_EQ(filter.decide({0.0, 2.0, 0.0}), std::optional<bool>(false));
  // A degenerate projection (det exactly zero) is never the filter's.
  Matrix<Filtered, 2> flat{};
  flat[0] = {Filtered(1.0), Filtered(1.0)};
  flat[1] = {Filtered(2.0), Filtered(2.0)};
  EXPECT_FALSE(filter.prepare(determinant<Filtered, 2>(flat), adjugate<Filtered, 2>(flat), unit));
}

}  // namespace
}  // namespace tents
