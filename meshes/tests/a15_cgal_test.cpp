// The A15 template against CGAL (a test-only dependency, built when find_package(CGAL)
// succeeds): a generated block's tetrahedra are exactly the tetrahedra of the Delaunay
// triangulation of the lattice whose centroids lie in the block, and that triangulation is
// unique there (no lattice point on or inside a circumsphere: no five points cospherical).

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "tents/meshes/a15.hpp"

namespace tents {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel>;
using Key = std::array<double, 3>;

Key key(const Point& p) {
  return {p.x(), p.y(), p.z()};
}

TEST(A15Cgal, BlockIsTheDelaunayTriangulationOfTheLattice) {
  constexpr int n = 3;
  constexpr int margin = 2;
  A15Options options;
  options.cells = {n, n, n};
  const SpaceMeshData mesh = generate_a15(options).data;

  std::vector<Point> points;
  for (int i = -margin; i < n + margin; ++i) {
    for (int j = -margin; j < n + margin; ++j) {
      for (int k = -margin; k < n + margin; ++k) {
        for (const auto& q : a15_points()) points.emplace_back(i + q[0], j + q[1], k + q[2]);
      }
    }
  }
  const Delaunay dt(points.begin(), points.end());
  ASSERT_TRUE(dt.is_valid());

  // The Delaunay tetrahedra with their centroid in the block, as sets of corners.
  std::set<std::array<Key, 4>> delaunay;
  for (auto cell = dt.finite_cells_begin(); cell != dt.finite_cells_end(); ++cell) {
    std::array<Point, 4> p;
    for (int i = 0; i < 4; ++i) p[i] = cell->vertex(i)->point();
    bool inside = true;
    for (int j = 0; j < 3; ++j) {
      // Exact: the coordinates are multiples of 1/4.
      const double centroid = (p[0][j] + p[1][j] + p[2][j] + p[3][j]) / 4;
      inside = inside && centroid >= 0 && centroid < n;
    }
    if (!inside) continue;
    // A point on or inside the circumsphere (radius R) lies within 2R of the centroid, which
    // is inside it; the rounded radius and distances are only a prefilter, with ample slack.
    const Point centre = CGAL::centroid(p[0], p[1], p[2], p[3]);
    const double reach = 4 * CGAL::squared_radius(p[0], p[1], p[2], p[3]) + 0.01;
    for (const Point& q : points) {
      if (std::find(p.begin(), p.end(), q) != p.end()) continue;
      if (CGAL::squared_distance(q, centre) > reach) continue;
      EXPECT_EQ(CGAL::side_of_bounded_sphere(p[0], p[1], p[2], p[3], q), CGAL::ON_UNBOUNDED_SIDE)
          << "a lattice point on or inside a circumsphere";
    }
    std::array<Key, 4> corners{key(p[0]), key(p[1]), key(p[2]), key(p[3])};
    std::sort(corners.begin(), corners.end());
    delaunay.insert(corners);
  }
  EXPECT_EQ(delaunay.size(), static_cast<std::size_t>(46 * n * n * n));

  std::set<std::array<Key, 4>> generated;
  for (std::size_t s = 0; s < mesh.simplex_count(); ++s) {
    std::array<Key, 4> corners{};
    for (int i = 0; i < 4; ++i) {
      const auto v = static_cast<std::size_t>(mesh.simplices[4 * s + i]);
      for (int j = 0; j < 3; ++j) {
        ASSERT_TRUE(exactly_double(mesh.coordinates[3 * v + j], &corners[i][j]));
      }
    }
    std::sort(corners.begin(), corners.end());
    generated.insert(corners);
  }
  EXPECT_EQ(generated.size(), mesh.simplex_count());
  EXPECT_EQ(generated, delaunay);
}

}  // namespace
}  // namespace tents
