// Offline derivation of the A15 template of meshes/src/a15_generator.cpp (not part of the
// build; CGAL is needed only here and in meshes/tests/a15_cgal_test.cpp).
//
// Computes the Delaunay triangulation of a 5 x 5 x 5 block of A15 unit cells, keeps the
// tetrahedra whose centroid lies in the central cell [2,3)^3 (one per translation class:
// a centroid's floor is unique), checks that the triangulation is unique there (no point of
// the block on or inside a kept tetrahedron's circumsphere) and that the kept volumes sum
// to one cell (six times the volumes sum to 6), and prints the table of the generator:
// for each tetrahedron, positively oriented, its four corners as
// {point index 0..7, {cell offset dx, dy, dz}} relative to the tetrahedron's cell.
//
// Build and run (Debian libcgal-dev, header-only):
//   g++ -std=c++20 -O2 scripts/a15_template.cpp -o /tmp/a15_template -lgmp -lmpfr
//   /tmp/a15_template > /tmp/a15_table.txt

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel>;

namespace {

// The same table as a15_points in the generator.
constexpr double kCell[8][3] = {{0, 0, 0},      {0.5, 0.5, 0.5}, {0.25, 0, 0.5}, {0.75, 0, 0.5},
                                {0.5, 0.25, 0}, {0.5, 0.75, 0},  {0, 0.5, 0.25}, {0, 0.5, 0.75}};
constexpr int kBlock = 5;
constexpr int kCentre = 2;

struct Corner {
  int point;
  int offset[3];
};

Corner classify(const Point& p) {
  const double x[3] = {p.x(), p.y(), p.z()};
  Corner c{};
  double frac[3];
  for (int i = 0; i < 3; ++i) {
    const double f = std::floor(x[i]);
    c.offset[i] = static_cast<int>(f) - kCentre;
    frac[i] = x[i] - f;
  }
  for (int k = 0; k < 8; ++k) {
    if (frac[0] == kCell[k][0] && frac[1] == kCell[k][1] && frac[2] == kCell[k][2]) {
      c.point = k;
      return c;
    }
  }
  std::fprintf(stderr, "unclassified point\n");
  std::exit(1);
}

double largest_dihedral_degrees(const std::array<Point, 4>& p) {
  // Angle between faces opposite i and j: pi - angle between outward normals.
  double largest = 0;
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      int o[2], n = 0;
      for (int k = 0; k < 4; ++k) {
        if (k != i && k != j) o[n++] = k;
      }
      const auto e = p[o[1]] - p[o[0]];
      const auto a = p[i] - p[o[0]];
      const auto b = p[j] - p[o[0]];
      const auto na = CGAL::cross_product(e, a);
      const auto nb = CGAL::cross_product(e, b);
      const double c = na * nb / std::sqrt(na.squared_length() * nb.squared_length());
      largest = std::max(largest, std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI);
    }
  }
  return largest;
}

}  // namespace

int main() {
  std::vector<Point> points;
  for (int i = 0; i < kBlock; ++i) {
    for (int j = 0; j < kBlock; ++j) {
      for (int k = 0; k < kBlock; ++k) {
        for (const auto& q : kCell) points.emplace_back(i + q[0], j + q[1], k + q[2]);
      }
    }
  }
  const Delaunay dt(points.begin(), points.end());
  std::vector<std::array<Corner, 4>> table;
  double volume = 0, worst = 0;
  for (auto cell = dt.finite_cells_begin(); cell != dt.finite_cells_end(); ++cell) {
    std::array<Point, 4> p;
    for (int i = 0; i < 4; ++i) p[i] = cell->vertex(i)->point();
    const Point centroid = CGAL::centroid(p[0], p[1], p[2], p[3]);
    if (std::floor(centroid.x()) != kCentre || std::floor(centroid.y()) != kCentre ||
        std::floor(centroid.z()) != kCentre) {
      continue;
    }
    // Uniqueness: no other point on or inside the circumsphere (exact predicate).
    for (const Point& q : points) {
      if (q == p[0] || q == p[1] || q == p[2] || q == p[3]) continue;
      if (CGAL::side_of_bounded_sphere(p[0], p[1], p[2], p[3], q) != CGAL::ON_UNBOUNDED_SIDE) {
        std::fprintf(stderr, "degenerate or non-Delaunay tetrahedron\n");
        return 1;
      }
    }
    if (CGAL::orientation(p[0], p[1], p[2], p[3]) != CGAL::POSITIVE) std::swap(p[2], p[3]);
    // Six times the volume, exact in doubles: the entries are multiples of 1/4, the terms of
    // 1/64 and small.
    const auto a = p[1] - p[0], b = p[2] - p[0], c = p[3] - p[0];
    volume += CGAL::determinant(a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), c.x(), c.y(), c.z());
    worst = std::max(worst, largest_dihedral_degrees(p));
    table.push_back({classify(p[0]), classify(p[1]), classify(p[2]), classify(p[3])});
  }
  std::sort(table.begin(), table.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(
        a.begin(), a.end(), b.begin(), b.end(), [](const Corner& x, const Corner& y) {
          return std::tie(x.point, x.offset[0], x.offset[1], x.offset[2]) <
                 std::tie(y.point, y.offset[0], y.offset[1], y.offset[2]);
        });
  });
  std::fprintf(stderr, "%zu tetrahedra per cell, volume %.17g / 6, largest dihedral %.3f degrees\n",
               table.size(), volume, worst);
  for (const auto& t : table) {
    std::printf("    {{");
    for (int i = 0; i < 4; ++i) {
      std::printf("%s{%d, {%d, %d, %d}}", i ? ", " : "", t[i].point, t[i].offset[0], t[i].offset[1],
                  t[i].offset[2]);
    }
    std::printf("}},\n");
  }
  return volume == 6.0 ? 0 : 1;
}
