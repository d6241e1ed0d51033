#include "tents/mesh/space_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tents/number/error.hpp"
#include "test_meshes.hpp"

namespace tents {
namespace {

using testing::mesh_data;

std::string build_error(const SpaceMeshData& data, bool acute = true) {
  try {
    SpaceMesh::build(data, MeshOptions{acute});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SpaceMesh, StarsNeighboursAndBoundary) {
  const SpaceMesh mesh = SpaceMesh::build(testing::equilateral_patch(3, 3), {});
  EXPECT_EQ(mesh.vertex_count(), 16);
  EXPECT_EQ(mesh.simplex_count(), 18);
  const int interior = 5;  // (1, 1)
  EXPECT_EQ(mesh.star(interior).size(), 6u);
  EXPECT_EQ(mesh.neighbours(interior).size(), 6u);
  EXPECT_FALSE(mesh.on_boundary(interior));
  EXPECT_TRUE(mesh.on_boundary(0));
  EXPECT_EQ(mesh.largest_star(), 6);
  for (int s = 0; s < mesh.simplex_count(); ++s)
    EXPECT_GE(mesh.local_index(s, mesh.simplex(s)[0]), 0);
}

TEST(SpaceMesh, ExactMeasure) {
  const SpaceMesh line = SpaceMesh::build(testing::interval(10, 1.0), {});
  Rational total = 0;
  for (int i = 0; i < 10; ++i) total += to_rational(1.0 * (i + 1) / 10) - to_rational(1.0 * i / 10);
  EXPECT_EQ(line.measure(), total);
}

TEST(SpaceMesh, NegativeSimplicesAreFlipped) {
  const SpaceMesh mesh = SpaceMesh::build(mesh_data(1, {0, 1, 2}, {1, 0, 1, 2}), {});
  EXPECT_EQ(mesh.simplex(0)[0], 0);
  EXPECT_EQ(mesh.simplex(0)[1], 1);
}

TEST(SpaceMeshErrors, DegenerateSimplex) {
  EXPECT_NE(build_error(mesh_data(2, {0, 0, 1, 0, 2, 0}, {0, 1, 2})).find("degenerate"),
            std::string::npos);
}
TEST(SpaceMeshErrors, DuplicateVertices) {
  EXPECT_NE(build_error(mesh_data(1, {0, 1, 1, 2}, {0, 1, 2, 3})).find("duplicates vertex 1"),
            std::string::npos);
}
TEST(SpaceMeshErrors, IndexOutOfRange) {
  EXPECT_NE(build_error(mesh_data(1, {0, 1}, {0, 2})).find("out of range"), std::string::npos);
}
TEST(SpaceMeshErrors, FacetInThreeSimplices) {
  EXPECT_NE(build_error(mesh_data(1, {0, 1, 2, 3}, {0, 1, 1, 2, 1, 3})).find("non-manifold"),
            std::string::npos);
}
TEST(SpaceMeshErrors, OverlappingAcrossFacet) {
  // Two segments [0,2] and [1,2] share the vertex 2 from the same side.
  EXPECT_NE(build_error(mesh_data(1, {0, 1, 2}, {0, 2, 1, 2})).find("non-conforming"),
            std::string::npos);
}
TEST(SpaceMeshErrors, BowTieVertex) {
  const double h = std::sqrt(3.0) / 2;
  EXPECT_NE(build_error(mesh_data(2, {0, 0, 1, 0, 0.5, h, 1.5, h, 2, 0}, {0, 1, 2, 2, 3, 4}))
                .find("not connected"),
            std::string::npos);
}
TEST(SpaceMeshErrors, NonAcuteListedWithLargestAngle) {
  const std::string message = build_error(mesh_data(2, {0, 0, 1, 0, 0, 1}, {0, 1, 2}));
  EXPECT_NE(message.find("not acute"), std::string::npos);
  EXPECT_NE(message.find("largest angle 90"), std::string::npos);
  EXPECT_EQ(build_error(mesh_data(2, {0, 0, 1, 0, 0, 1}, {0, 1, 2}), false), "");
}
TEST(SpaceMeshErrors, NonAcuteCarriesTheFactsAndNoCommandLine) {
  // Two right triangles and one acute one: the error says which and how badly, and leaves
  // what to do about it (a command-line flag, say) to whoever drives the kernel.
  const double h = std::sqrt(3.0) / 2;
  SpaceMeshData data = mesh_data(2, {0, 0, 1, 0, 0, 1, 0.5, -h, 1, 1}, {0, 1, 2, 1, 0, 3, 1, 4, 2});
  data.simplex_lines = {11, 12, 13};
  try {
    SpaceMesh::build(data, MeshOptions{true});
    FAIL() << "a mesh with right triangles was accepted as acute";
  } catch (const NonAcuteError& e) {
    EXPECT_EQ(e.count(), 2u);
    ASSERT_EQ(e.examples().size(), 2u);
    EXPECT_EQ(e.examples()[0].index, 0);
    EXPECT_EQ(e.examples()[0].line, 11);
    EXPECT_EQ(e.examples()[1].index, 2);
    EXPECT_NEAR(e.examples()[0].largest_angle_degrees, 90.0, 1e-9);
    EXPECT_EQ(e.line(), 11);
    const std::string what = e.what();
    EXPECT_NE(what.find("2 simplices are not acute"), std::string::npos) << what;
    EXPECT_EQ(what.find("--"), std::string::npos) << what;
    EXPECT_EQ(what.find("allow"), std::string::npos) << what;
    const std::string advised = e.message("do this");
    EXPECT_NE(advised.find("degrees; do this): simplex 0 (line 11"), std::string::npos) << advised;
  }
}
TEST(SpaceMeshErrors, CoordinateBeyondDoubles) {
  SpaceMeshData data = mesh_data(1, {0, 1}, {0, 1});
  data.coordinates[1] = Rational(Integer(1) << 1100);
  EXPECT_NE(build_error(data).find("range of doubles"), std::string::npos);
}
TEST(SpaceMeshErrors, BadDimension) {
  SpaceMeshData data = mesh_data(1, {0, 1}, {0, 1});
  data.dimension = 4;
  EXPECT_NE(build_error(data).find("dimension"), std::string::npos);
}

}  // namespace
}  // namespace tents
