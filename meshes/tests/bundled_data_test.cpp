// The meshes in meshes/data: they read, have the announced sizes, and are acute (every
// triangle angle and every tetrahedron dihedral angle below 90 degrees), checked exactly.

#include <gtest/gtest.h>

#include <array>

#include "tents/meshes/readers.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

std::string data_file(const std::string& name) {
  return std::string(TENTS_MESHES_DATA_DIR) + "/" + name;
}

using Vector = std::array<Rational, 3>;

Vector point(const SpaceMeshData& mesh, int vertex) {
  Vector p{Rational(0), Rational(0), Rational(0)};
  for (int k = 0; k < mesh.dimension; ++k) p[k] = mesh.coordinates[vertex * mesh.dimension + k];
  return p;
}

Vector minus(const Vector& a, const Vector& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Rational dot(const Vector& a, const Vector& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vector cross(const Vector& a, const Vector& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Triangles: at each corner the two edges make a positive dot product.
void expect_acute_triangles(const SpaceMeshData& mesh) {
  for (std::size_t s = 0; s < mesh.simplex_count(); ++s) {
    for (int corner = 0; corner < 3; ++corner) {
      const Vector a = point(mesh, mesh.simplices[3 * s + corner]);
      const Vector b = point(mesh, mesh.simplices[3 * s + (corner + 1) % 3]);
      const Vector c = point(mesh, mesh.simplices[3 * s + (corner + 2) % 3]);
      EXPECT_GT(dot(minus(b, a), minus(c, a)), 0) << "triangle " << s << " corner " << corner;
    }
    // Counter-clockwise.
    const Vector a = point(mesh, mesh.simplices[3 * s]);
    const Vector b = point(mesh, mesh.simplices[3 * s + 1]);
    const Vector c = point(mesh, mesh.simplices[3 * s + 2]);
    EXPECT_GT(cross(minus(b, a), minus(c, a))[2], 0) << "triangle " << s;
  }
}

// Tetrahedra: the dihedral angle between two faces is acute exactly when their outward
// normals make a negative dot product.
void expect_acute_tetrahedra(const SpaceMeshData& mesh) {
  for (std::size_t s = 0; s < mesh.simplex_count(); ++s) {
    std::array<Vector, 4> corners;
    for (int k = 0; k < 4; ++k) corners[k] = point(mesh, mesh.simplices[4 * s + k]);
    EXPECT_GT(dot(minus(corners[1], corners[0]),
                  cross(minus(corners[2], corners[0]), minus(corners[3], corners[0]))),
              0)
        << "tetrahedron " << s << " is not positively oriented";
    std::array<Vector, 4> normals;
    for (int opposite = 0; opposite < 4; ++opposite) {
      std::array<Vector, 3> face;
      int f = 0;
      for (int k = 0; k < 4; ++k) {
        if (k != opposite) face[f++] = corners[k];
      }
      Vector normal = cross(minus(face[1], face[0]), minus(face[2], face[0]));
      if (dot(normal, minus(corners[opposite], face[0])) > 0) {
        for (auto& x : normal) x = -x;
      }
      normals[opposite] = normal;
    }
    for (int i = 0; i < 4; ++i) {
      for (int j = i + 1; j < 4; ++j) {
        EXPECT_LT(dot(normals[i], normals[j]), 0) << "tetrahedron " << s << " faces " << i << j;
      }
    }
  }
}

TEST(BundledData, Interval) {
  const SpaceMeshData mesh = read_space_mesh(data_file("interval-10.sm"));
  EXPECT_EQ(mesh.dimension, 1);
  EXPECT_EQ(mesh.vertex_count(), 11u);
  EXPECT_EQ(mesh.simplex_count(), 10u);
  EXPECT_EQ(mesh.coordinates.front(), 0);
  EXPECT_EQ(mesh.coordinates.back(), 1);
}

TEST(BundledData, EquilateralStripInThreeFormatsIsOneAcuteMesh) {
  const SpaceMeshData native = read_space_mesh(data_file("strip-equilateral.sm"));
  const SpaceMeshData gmsh = read_space_mesh(data_file("strip-equilateral.msh"));
  const SpaceMeshData off = read_space_mesh(data_file("hexagon.off"));
  EXPECT_EQ(native.dimension, 2);
  EXPECT_EQ(native.vertex_count(), 34u);
  EXPECT_EQ(native.simplex_count(), 48u);
  expect_acute_triangles(native);
  for (const SpaceMeshData* other : {&gmsh, &off}) {
    EXPECT_EQ(other->coordinates, native.coordinates) << other->file;
    EXPECT_EQ(other->simplices, native.simplices) << other->file;
  }
}

TEST(BundledData, IcosahedronStarIsAcute) {
  const SpaceMeshData mesh = read_space_mesh(data_file("icosahedron-star.sm"));
  EXPECT_EQ(mesh.dimension, 3);
  EXPECT_EQ(mesh.vertex_count(), 13u);
  EXPECT_EQ(mesh.simplex_count(), 20u);
  expect_acute_tetrahedra(mesh);
}

}  // namespace
}  // namespace tents
