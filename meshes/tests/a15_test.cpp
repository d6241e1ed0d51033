// The A15 block generator: the template tiles space (positive volumes summing to one cell,
// blocks that are conforming embedded meshes of volume NX * NY * NZ), every element is
// acute (decided exactly), the sizes follow their formulas, and jitter keeps all of it.

#include "tents/meshes/a15.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "tents/mesh/space_mesh.hpp"
#include "tents/number/error.hpp"
#include "tents/predicates/acute.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents {
namespace {

SimplexPoints<3, double> corners(const SpaceMeshData& mesh, std::size_t s) {
  SimplexPoints<3, double> p{};
  for (int i = 0; i < 4; ++i) {
    const auto v = static_cast<std::size_t>(mesh.simplices[4 * s + i]);
    for (int j = 0; j < 3; ++j) {
      double x = 0;
      EXPECT_TRUE(exactly_double(mesh.coordinates[3 * v + j], &x));
      p[i][j] = x;
    }
  }
  return p;
}

// The largest dihedral angle in degrees (rounded arithmetic: for reporting, not deciding).
double largest_dihedral_degrees(const SimplexPoints<3, double>& p) {
  const auto g = scaled_barycentric_gradients<double, 3>(p);
  double largest = 0;
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      const double c =
          -gradient_dot<double, 3>(g, i, j) /
          std::sqrt(gradient_dot<double, 3>(g, i, i) * gradient_dot<double, 3>(g, j, j));
      largest = std::max(largest, std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI);
    }
  }
  return largest;
}

A15Mesh block(int nx, int ny, int nz, std::optional<std::uint64_t> seed = {}, int steps = 32) {
  A15Options options;
  options.cells = {nx, ny, nz};
  options.jitter_seed = seed;
  options.jitter_steps = steps;
  return generate_a15(options);
}

// Every tetrahedron positively oriented and acute, exactly; returns the largest angle.
double expect_acute_and_positive(const SpaceMeshData& mesh) {
  double largest = 0;
  for (std::size_t s = 0; s < mesh.simplex_count(); ++s) {
    const auto p = corners(mesh, s);
    EXPECT_GT(orientation_sign<3>(p), 0) << "tetrahedron " << s;
    EXPECT_TRUE(is_acute<3>(p)) << "tetrahedron " << s;
    largest = std::max(largest, largest_dihedral_degrees(p));
  }
  return largest;
}

TEST(A15Template, FortySixPositiveAcuteTetrahedraFillingOneCell) {
  ASSERT_EQ(a15_template().size(), 46u);
  Rational six_volumes(0);
  std::set<std::vector<int>> distinct;
  for (const A15Tetrahedron& t : a15_template()) {
    SimplexPoints<3, double> p{};
    std::vector<int> key;
    for (int i = 0; i < 4; ++i) {
      ASSERT_GE(t[i].point, 0);
      ASSERT_LT(t[i].point, 8);
      for (int j = 0; j < 3; ++j) {
        ASSERT_LE(std::abs(t[i].cell[j]), 1);
        p[i][j] = a15_points()[t[i].point][j] + t[i].cell[j];
        key.push_back(4 * (t[i].cell[j] + 1) + t[i].point);
      }
    }
    EXPECT_GT(orientation_sign<3>(p), 0);
    EXPECT_TRUE(is_acute<3>(p));
    EXPECT_LT(largest_dihedral_degrees(p), 78.5);
    // The centroid lies in the cell [0, 1)^3: one tetrahedron per translation class.
    for (int j = 0; j < 3; ++j) {
      const double centroid = (p[0][j] + p[1][j] + p[2][j] + p[3][j]) / 4;
      EXPECT_GE(centroid, 0);
      EXPECT_LT(centroid, 1);
    }
    six_volumes += orientation_determinant<Rational, 3>(p);
    std::sort(key.begin(), key.end());
    distinct.insert(key);
  }
  EXPECT_EQ(six_volumes, Rational(6));  // the cell's volume is 1
  EXPECT_EQ(distinct.size(), 46u);
}

TEST(A15Block, SizesFollowTheirFormulas) {
  for (const auto& [nx, ny, nz] :
       {std::array<int, 3>{1, 1, 1}, {2, 1, 1}, {1, 3, 2}, {3, 3, 3}, {4, 2, 5}, {6, 1, 1}}) {
    const A15Mesh mesh = block(nx, ny, nz);
    EXPECT_EQ(mesh.data.dimension, 3);
    EXPECT_EQ(mesh.data.vertex_count(),
              static_cast<std::size_t>((2 * nx + 1) * (2 * ny + 1) * (2 * nz + 1)))
        << nx << "x" << ny << "x" << nz;
    EXPECT_EQ(mesh.data.simplex_count(), static_cast<std::size_t>(46 * nx * ny * nz));
    EXPECT_EQ(mesh.interior_vertices, (2 * nx - 1) * (2 * ny - 1) * (2 * nz - 1));
    EXPECT_EQ(mesh.data.coordinates.size(), 3 * mesh.data.vertex_count());
    EXPECT_EQ(mesh.data.simplex_lines.size(), mesh.data.simplex_count());
  }
}

// A conforming, embedded mesh (SpaceMesh::build checks it exactly) whose volume is exactly
// the block's: the template tiles without gaps or overlaps.
TEST(A15Block, TilesTheBlockAndIsAcute) {
  for (const auto& [nx, ny, nz] : {std::array<int, 3>{1, 1, 1}, {3, 2, 1}, {3, 3, 3}}) {
    const A15Mesh mesh = block(nx, ny, nz);
    const SpaceMesh built = SpaceMesh::build(mesh.data, MeshOptions{true});
    EXPECT_EQ(built.measure(), Rational(nx * ny * nz));
    long interior = 0;
    for (int v = 0; v < built.vertex_count(); ++v) interior += built.on_boundary(v) ? 0 : 1;
    EXPECT_EQ(interior, mesh.interior_vertices);
    EXPECT_LT(expect_acute_and_positive(mesh.data), 78.5);
  }
}

TEST(A15Block, ScaledByPowersOfTwoExactly) {
  const A15Mesh unit = block(2, 1, 1);
  for (const int exponent : {-40, -3, 5, 300}) {
    A15Options options;
    options.cells = {2, 1, 1};
    options.scale_exponent = exponent;
    const A15Mesh scaled = generate_a15(options);
    ASSERT_EQ(scaled.data.coordinates.size(), unit.data.coordinates.size());
    EXPECT_EQ(scaled.data.simplices, unit.data.simplices);
    for (std::size_t i = 0; i < unit.data.coordinates.size(); ++i) {
      double u = 0, s = 0;
      ASSERT_TRUE(exactly_double(unit.data.coordinates[i], &u));
      ASSERT_TRUE(exactly_double(scaled.data.coordinates[i], &s));
      EXPECT_EQ(s, std::ldexp(u, exponent));
    }
    expect_acute_and_positive(scaled.data);
  }
}

TEST(A15Block, JitterKeepsEveryTetrahedronAcuteAndTheDomain) {
  const A15Mesh plain = block(4, 4, 4);
  // 64 steps (1/16 of a cell) is enough to break some tetrahedra: both outcomes happen.
  const A15Mesh jittered = block(4, 4, 4, 7, 64);
  EXPECT_GT(jittered.jittered_vertices, 0);
  EXPECT_GT(jittered.rejected_moves, 0);
  EXPECT_LE(jittered.jittered_vertices + jittered.rejected_moves, jittered.interior_vertices);
  EXPECT_EQ(jittered.data.simplices, plain.data.simplices);
  const double largest = expect_acute_and_positive(jittered.data);
  EXPECT_LT(largest, 90.0);
  EXPECT_GT(largest, 78.5);  // it did move
  const SpaceMesh built = SpaceMesh::build(jittered.data, MeshOptions{true});
  EXPECT_EQ(built.measure(), Rational(64));
  // Boundary vertices stay; moved ones by multiples of 2^-10 of at most 64 of them.
  long moved = 0;
  for (std::size_t v = 0; v < plain.data.vertex_count(); ++v) {
    bool differs = false;
    for (int j = 0; j < 3; ++j) {
      const Rational d = jittered.data.coordinates[3 * v + j] - plain.data.coordinates[3 * v + j];
      const Rational steps = d * Rational(1024);
      double whole = 0;
      ASSERT_TRUE(exactly_double(steps, &whole));
      EXPECT_EQ(whole, std::trunc(whole));
      EXPECT_LE(std::abs(whole), 64);
      differs = differs || d != 0;
    }
    if (differs) {
      EXPECT_FALSE(built.on_boundary(static_cast<int>(v))) << "vertex " << v;
      ++moved;
    }
  }
  EXPECT_EQ(moved, jittered.jittered_vertices);
}

TEST(A15Block, JitterIsDeterministicInTheSeed) {
  const A15Mesh a = block(2, 2, 2, 11);
  const A15Mesh b = block(2, 2, 2, 11);
  const A15Mesh c = block(2, 2, 2, 12);
  EXPECT_EQ(a.data.coordinates, b.data.coordinates);
  EXPECT_NE(a.data.coordinates, c.data.coordinates);
  EXPECT_EQ(a.jittered_vertices, 27);  // 32 steps: every move of this seed is kept
}

TEST(A15Block, OptionsOutOfRangeAreInputErrors) {
  const auto rejects = [](A15Options options) { EXPECT_THROW(generate_a15(options), InputError); };
  A15Options options;
  options.cells = {0, 1, 1};
  rejects(options);
  options.cells = {1, -3, 1};
  rejects(options);
  options.cells = {kA15MaxCellsPerSide + 1, 1, 1};
  rejects(options);
  options.cells = {1000, 1000, 2};  // more than kA15MaxCells
  rejects(options);
  options.cells = {1, 1, 1};
  options.scale_exponent = 901;
  rejects(options);
  options.scale_exponent = 0;
  options.jitter_steps = 257;
  rejects(options);
}

}  // namespace
}  // namespace tents
