// Issue 14: the exact measure of a space mesh as an integer sum (space_mesh_measure.hpp):
// in 128-bit integers where the coordinates allow, in GMP integers otherwise, always the
// number the plain rational formula gives.

#include "space_mesh_measure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "tents/mesh/space_mesh.hpp"
#include "tents/support/acute_meshes.hpp"

namespace tents {
namespace {

using mesh_measure::exact_measure;
using mesh_measure::measure_by_integers;
using mesh_measure::measure_by_rationals;
using mesh_measure::measure_by_small_integers;

// A right-triangle grid of n x n squares of side h from `origin`, each cut along a diagonal.
SpaceMeshData grid(int n, double h, double origin = 0.0) {
  std::vector<double> coordinates;
  std::vector<int> simplices;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      coordinates.push_back(origin + i * h);
      coordinates.push_back(origin + j * h);
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      simplices.insert(simplices.end(), {a, b, d, a, d, c});
    }
  }
  return support::mesh_data(2, coordinates, simplices);
}

// The six Kuhn tetrahedra of the box [lo, hi]^3.
SpaceMeshData kuhn_cube(double lo, double hi) {
  std::vector<double> coordinates;
  for (int v = 0; v < 8; ++v) {
    for (int axis = 0; axis < 3; ++axis) coordinates.push_back((v >> axis) & 1 ? hi : lo);
  }
  const int paths[6][3] = {{1, 2, 4}, {1, 4, 2}, {2, 1, 4}, {2, 4, 1}, {4, 1, 2}, {4, 2, 1}};
  std::vector<int> simplices;
  for (const auto& path : paths) {
    int v = 0;
    simplices.push_back(v);
    for (const int step : path) simplices.push_back(v |= step);
  }
  return support::mesh_data(3, coordinates, simplices);
}

SpaceMesh build(const SpaceMeshData& data) {
  return SpaceMesh::build(data, MeshOptions{false});
}

TEST(SpaceMeshMeasure, DyadicGridTakesTheIntegerPath) {
  const SpaceMesh mesh = build(grid(64, 1.0 / 64, -0.5));
  const auto by_integers = measure_by_small_integers(mesh);
  ASSERT_TRUE(by_integers.has_value());
  EXPECT_EQ(*by_integers, Rational(1));
  EXPECT_EQ(measure_by_rationals(mesh), Rational(1));
  EXPECT_EQ(mesh.measure(), Rational(1));
}

TEST(SpaceMeshMeasure, ThirtyOneBitsOfSpreadStillTakeTheIntegerPath) {
  // |x| < 2^11 and the lowest bit 2^-20: multiples of 2^-20 below 2^31.
  const double lo = -2048.0 + std::ldexp(1.0, -20);
  const double hi = 2047.0 + 0.75;
  const SpaceMesh mesh = build(kuhn_cube(lo, hi));
  const auto by_integers = measure_by_small_integers(mesh);
  ASSERT_TRUE(by_integers.has_value());
  const Rational side = to_rational(hi) - to_rational(lo);
  EXPECT_EQ(*by_integers, side * side * side);
  EXPECT_EQ(*by_integers, measure_by_rationals(mesh));
  EXPECT_EQ(mesh.measure(), *by_integers);
}

TEST(SpaceMeshMeasure, WiderSpreadFallsBackToRationals) {
  const double lo = -2048.0 + std::ldexp(1.0, -21);  // 32 bits
  const SpaceMesh mesh = build(kuhn_cube(lo, 2047.5));
  EXPECT_FALSE(measure_by_small_integers(mesh).has_value());
  const Rational side = to_rational(2047.5) - to_rational(lo);
  EXPECT_EQ(mesh.measure(), side * side * side);
  EXPECT_EQ(measure_by_integers(mesh), measure_by_rationals(mesh));
  EXPECT_EQ(exact_measure(mesh), measure_by_rationals(mesh));
}

// Coordinates from 2^-1000 to 2^1000 (2000 bits of spread), negative ones, and subnormals:
// the general integer sum is exact where 128 bits are far too few.
TEST(SpaceMeshMeasure, ExtremeScalesAgreeWithRationals) {
  const double tiny = std::ldexp(1.0, -1000);
  const double huge = std::ldexp(1.0, 1000);
  const SpaceMeshData meshes[] = {
      support::mesh_data(2, {tiny, 0.0, huge, 0.0, 0.0, 1.0 / 3.0}, {0, 1, 2}),
      support::mesh_data(2, {-huge, -tiny, 0.1, -tiny, -3.0, huge}, {0, 1, 2}),
      support::mesh_data(1, {std::numeric_limits<double>::denorm_min(), 0.5, huge}, {0, 1, 1, 2}),
      kuhn_cube(-huge / 3, tiny * 7)};
  for (const SpaceMeshData& data : meshes) {
    const SpaceMesh mesh = build(data);
    EXPECT_FALSE(measure_by_small_integers(mesh).has_value());
    EXPECT_EQ(measure_by_integers(mesh), measure_by_rationals(mesh));
    EXPECT_EQ(mesh.measure(), measure_by_rationals(mesh));
  }
}

// The equilateral lattice of the benchmarks: y = row * spacing * sqrt(3) / 2 rounded, 60
// bits between its largest coordinate and its lowest bit.
TEST(SpaceMeshMeasure, EquilateralLatticeAgrees) {
  const SpaceMesh mesh = build(support::equilateral_patch(16, 16, 1.0 / 64));
  EXPECT_FALSE(measure_by_small_integers(mesh).has_value());
  EXPECT_EQ(measure_by_integers(mesh), measure_by_rationals(mesh));
  EXPECT_EQ(mesh.measure(), measure_by_rationals(mesh));
}

TEST(SpaceMeshMeasure, EveryPathAgreesOnOneTwoAndThreeDimensions) {
  const SpaceMeshData meshes[] = {support::interval(8, 1.0),
                                  support::interval(10, 1.0),
                                  support::equilateral_patch(5, 4, 0.25),
                                  grid(7, 0.375, 3.0),
                                  support::icosahedral_star(),
                                  kuhn_cube(-3.0, 5.5)};
  int integer_paths = 0;
  for (const SpaceMeshData& data : meshes) {
    const SpaceMesh mesh = build(data);
    const Rational reference = measure_by_rationals(mesh);
    EXPECT_EQ(mesh.measure(), reference);
    EXPECT_EQ(measure_by_integers(mesh), reference);
    if (const auto by_integers = measure_by_small_integers(mesh)) {
      EXPECT_EQ(*by_integers, reference);
      ++integer_paths;
    }
  }
  EXPECT_EQ(integer_paths, 3);  // the eighths, the grid, the cube: not the tenths, patch, star
}

// Random grids on random dyadic scales: the integer and the rational sums agree.
TEST(SpaceMeshMeasure, RandomDyadicGridsAgree) {
  std::mt19937 random(14);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 1 + static_cast<int>(random() % 9);
    const double h =
        std::ldexp(1.0 + static_cast<double>(random() % 255), -static_cast<int>(random() % 12));
    const double origin =
        std::ldexp(static_cast<double>(static_cast<int>(random() % 2001) - 1000), -5);
    const SpaceMesh mesh = build(grid(n, h, origin));
    const auto by_integers = measure_by_small_integers(mesh);
    ASSERT_TRUE(by_integers.has_value()) << trial;
    EXPECT_EQ(*by_integers, measure_by_rationals(mesh)) << trial;
    EXPECT_EQ(*by_integers, to_rational(n * h) * to_rational(n * h)) << trial;
  }
}

TEST(SpaceMeshMeasure, WideSumCarriesPastOneHundredTwentyEightBits) {
  using mesh_measure::Wide;
  const Wide big = static_cast<Wide>(1) << 126;
  mesh_measure::WideSum sum;
  for (int i = 0; i < 4; ++i) sum.add(big);  // 2^128: overflows the partial sum twice
  sum.add(-1);
  EXPECT_EQ(sum.total(), (Integer(1) << 128) - 1);
  mesh_measure::WideSum negative;
  for (int i = 0; i < 6; ++i) negative.add(-big);
  negative.add(3);
  EXPECT_EQ(negative.total(), Integer(3) - Integer(6) * (Integer(1) << 126));
}

}  // namespace
}  // namespace tents
