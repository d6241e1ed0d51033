#include <gtest/gtest.h>

#include "tents/meshes/readers.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::expect_input_error;
using testing::q;
using testing::read_text;

// Two triangles on sparse node tags, plus boundary lines and a point element (ignored) and
// an unused node 99 (kept).
const char* kSquare22 = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
1
2 1 "domain"
$EndPhysicalNames
$Nodes
5
10 0 0 0
20 0.1 0 0
30 0.1 1/3 0
40 0 1e-1 0
99 5 5 0
$EndNodes
$Elements
4
1 15 2 0 1 10
2 1 2 0 1 10 20
3 2 2 1 1 10 20 30
4 2 2 1 1 10 30 40
$EndElements
)";

TEST(GmshReader, Version22TrianglesWithSparseTags) {
  const SpaceMeshData mesh = read_text(read_space_gmsh, kSquare22);
  EXPECT_EQ(mesh.dimension, 2);
  ASSERT_EQ(mesh.vertex_count(), 5u);
  EXPECT_EQ(mesh.coordinates[2], q(1, 10));  // exactly 1/10, not the double
  EXPECT_EQ(mesh.coordinates[5], q(1, 3));
  EXPECT_EQ(mesh.coordinates[7], q(1, 10));
  EXPECT_EQ(mesh.simplices, (std::vector<int>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(mesh.vertex_lines, (std::vector<long>{10, 11, 12, 13, 14}));
  EXPECT_EQ(mesh.simplex_lines, (std::vector<long>{20, 21}));
  EXPECT_FALSE(mesh.slopes.has_value());
}

const char* kSquare41 = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Entities
0 0 1 0
1 0 0 0 1 1 0 0
$EndEntities
$Nodes
2 4 1 7
1 1 0 1
7
0 0 0
2 1 1 3
2
3
5
1 0 0 0.25 0.5
1 1 0 1 1
0 1 0 0 1
$EndNodes
$Elements
2 3 1 3
1 1 1 1
1 7 2
2 1 2 2
2 7 2 3
3 7 3 5
$EndElements
$NodeData
1
"slope"
1
0.0
3
0
1
4
7 1/2
2 0.25
3 3
5 1
$EndNodeData
)";

TEST(GmshReader, Version41BlocksParametricNodesAndSlopes) {
  const SpaceMeshData mesh = read_text(read_space_gmsh, kSquare41);
  EXPECT_EQ(mesh.dimension, 2);
  ASSERT_EQ(mesh.vertex_count(), 4u);
  EXPECT_EQ(mesh.coordinates,
            (std::vector<Rational>{q(0), q(0), q(1), q(0), q(1), q(1), q(0), q(1)}));
  EXPECT_EQ(mesh.simplices, (std::vector<int>{0, 1, 2, 0, 2, 3}));
  ASSERT_TRUE(mesh.slopes.has_value());
  EXPECT_EQ(*mesh.slopes, (std::vector<Rational>{q(1, 2), q(1, 4), q(3), q(1)}));
}

TEST(GmshReader, OneDimensionalAndThreeDimensionalMeshes) {
  const SpaceMeshData line = read_text(read_space_gmsh, R"($MeshFormat
2.2 0 8
$EndMeshFormat
$Nodes
3
1 0 0 0
2 0.5 0 0
3 1 0 0
$EndNodes
$Elements
3
1 15 0 1
2 1 0 1 2
3 1 0 2 3
$EndElements
)");
  EXPECT_EQ(line.dimension, 1);
  EXPECT_EQ(line.coordinates, (std::vector<Rational>{q(0), q(1, 2), q(1)}));
  EXPECT_EQ(line.simplices, (std::vector<int>{0, 1, 1, 2}));

  const SpaceMeshData tet = read_text(read_space_gmsh, R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Nodes
1 4 1 4
3 1 0 4
1
2
3
4
0 0 0
1 0 0
0 1 0
0 0 1
$EndNodes
$Elements
2 2 1 2
2 1 2 1
1 1 2 3
3 1 4 1
2 1 2 3 4
$EndElements
)");
  EXPECT_EQ(tet.dimension, 3);
  EXPECT_EQ(tet.simplices, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(tet.simplex_lines, (std::vector<long>{21}));
}

// A 2.2 file with one node line replaced.
std::string square_with_node(const std::string& node_line) {
  std::string text = kSquare22;
  const std::string original = "30 0.1 1/3 0";
  return text.replace(text.find(original), original.size(), node_line);
}

TEST(GmshReaderErrors, NotANumber) {
  expect_input_error([] { read_text(read_space_gmsh, square_with_node("30 0.1 abc 0")); }, 12,
                     "not a number: 'abc'");
}

TEST(GmshReaderErrors, NanIsNotACoordinate) {
  expect_input_error([] { read_text(read_space_gmsh, square_with_node("30 nan 0 0")); }, 12,
                     "NaN is not a coordinate");
  expect_input_error([] { read_text(read_space_gmsh, square_with_node("30 -inf 0 0")); }, 12,
                     "infinity is not a coordinate");
}

TEST(GmshReaderErrors, WrongCoordinateCount) {
  expect_input_error([] { read_text(read_space_gmsh, square_with_node("30 0.1 0")); }, 12,
                     "expected 3 coordinates, got 2");
}

TEST(GmshReaderErrors, NonZeroTrailingCoordinate) {
  expect_input_error([] { read_text(read_space_gmsh, square_with_node("30 0.1 0 0.5")); }, 12,
                     "z = 1/2 must be 0 in a 2D mesh");
}

TEST(GmshReaderErrors, DuplicateNodeTag) {
  expect_input_error([] { read_text(read_space_gmsh, square_with_node("20 0.1 0 0")); }, 12,
                     "duplicate node tag 20");
}

TEST(GmshReaderErrors, NodeTagOutOfRange) {
  std::string text = kSquare22;
  text.replace(text.find("10 30 40"), 8, "10 30 17");
  expect_input_error([&] { read_text(read_space_gmsh, text); }, 21, "node tag 17 out of range");
}

TEST(GmshReaderErrors, QuadrangleInATwoDimensionalMesh) {
  std::string text = kSquare22;
  text.replace(text.find("4 2 2 1 1 10 30 40"), 18, "4 3 2 1 1 10 20 30 40");
  expect_input_error([&] { read_text(read_space_gmsh, text); }, 21,
                     "element type 3 (quadrangle) is not supported for a 2D space mesh");
}

TEST(GmshReaderErrors, WrongNodeCountForElementType) {
  std::string text = kSquare22;
  text.replace(text.find("4 2 2 1 1 10 30 40"), 18, "4 2 2 1 1 10 30");
  expect_input_error([&] { read_text(read_space_gmsh, text); }, 21,
                     "element type 2 (triangle) needs 3 nodes, got 2");
}

TEST(GmshReaderErrors, UnknownElementType) {
  std::string text = kSquare22;
  text.replace(text.find("4 2 2 1 1 10 30 40"), 18, "4 99 0 1 2");
  expect_input_error([&] { read_text(read_space_gmsh, text); }, 21, "unknown element type 99");
}

TEST(GmshReaderErrors, BinaryFile) {
  expect_input_error(
      [] {
        read_text(read_space_gmsh, "$MeshFormat\n4.1 1 8\n\x01\x00\x00\x00\n$EndMeshFormat\n");
      },
      2, "binary Gmsh files are not supported");
}

TEST(GmshReaderErrors, UnsupportedVersion) {
  expect_input_error([] { read_text(read_space_gmsh, "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n"); },
                     2, "Gmsh format version '3.0' is not supported");
}

TEST(GmshReaderErrors, NotAGmshFile) {
  expect_input_error([] { read_text(read_space_gmsh, "hello\n"); }, 1, "not a Gmsh file");
}

TEST(GmshReaderErrors, TruncatedNodes) {
  const std::string text = std::string(kSquare22).substr(0, std::string(kSquare22).find("40 0"));
  // The count is checked against the bytes left first: 5 nodes cannot fit in 33 bytes.
  expect_input_error([&] { read_text(read_space_gmsh, text); }, 9,
                     "header announces 5 nodes, but the rest of the file (33 bytes) holds at "
                     "most 4 (at least 8 bytes each)");
  // Nodes that fit in the bytes but are not all there: the end of the file is the error.
  expect_input_error([&] { read_text(read_space_gmsh, text + "\n\n\n\n\n\n\n\n\n"); }, 21,
                     "unexpected end of file in $Nodes");
}

TEST(GmshReaderErrors, CountLargerThanDataIsAClearErrorNotAnAllocation) {
  std::string text = kSquare22;
  text.replace(text.find("$Nodes\n5\n"), 9, "$Nodes\n999999999999999\n");
  expect_input_error([&] { read_text(read_space_gmsh, text); }, 9,
                     "header announces 999999999999999 nodes, but the rest of the file");
}

TEST(GmshReaderErrors, NoElementsSection) {
  const std::string text =
      std::string(kSquare22).substr(0, std::string(kSquare22).find("$Elements"));
  expect_input_error([&] { read_text(read_space_gmsh, text); }, 15, "no $Elements section");
}

TEST(GmshReaderErrors, NonPositiveSlope) {
  std::string text = kSquare41;
  text.replace(text.find("2 0.25"), 6, "2 -0.25");
  expect_input_error([&] { read_text(read_space_gmsh, text); }, 39, "slope must be positive");
}

TEST(GmshReaderErrors, SlopeViewMissingNodes) {
  std::string text = kSquare41;
  text.replace(text.find("1\n4\n7 1/2"), 9, "1\n3\n7 1/2");
  text.replace(text.find("5 1\n"), 4, "");
  expect_input_error([&] { read_text(read_space_gmsh, text); }, 29,
                     "$NodeData \"slope\" has 3 values, the mesh has 4 nodes");
}

// 1D x TIME: triangles with nodes (x, t, 0), a tent view per element.
const char* kSlab1D = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Nodes
1 3 1 3
2 1 0 3
1
2
3
0 0 0
1 0 0
0.5 0.1 0
$EndNodes
$Elements
2 2 1 3
1 1 1 1
1 1 2
2 1 2 1
3 1 2 3
$EndElements
$ElementData
1
"tent"
1
0
3
0
1
1
3 7
$EndElementData
)";

TEST(GmshSpacetimeReader, OneDimensionTimesTimeFromTriangles) {
  const SpaceTimeMeshData mesh = read_text(read_spacetime_gmsh, kSlab1D);
  EXPECT_EQ(mesh.space_dimension, 1);
  EXPECT_EQ(mesh.coordinates, (std::vector<Rational>{q(0), q(0), q(1), q(0), q(1, 2), q(1, 10)}));
  EXPECT_EQ(mesh.simplices, (std::vector<int>{0, 1, 2}));
  ASSERT_TRUE(mesh.tents.has_value());
  EXPECT_EQ(*mesh.tents, (std::vector<long>{7}));
}

TEST(GmshSpacetimeReader, TwoDimensionsTimesTimeFromTetrahedra) {
  const SpaceTimeMeshData mesh = read_text(read_spacetime_gmsh, R"($MeshFormat
2.2 0 8
$EndMeshFormat
$Nodes
4
1 0 0 0
2 1 0 0
3 0 1 0
4 0 0 0.5
$EndNodes
$Elements
2
1 2 0 1 2 3
2 4 0 1 2 3 4
$EndElements
)");
  EXPECT_EQ(mesh.space_dimension, 2);
  EXPECT_EQ(mesh.coordinates.size(), 12u);
  EXPECT_EQ(mesh.coordinates[11], q(1, 2));
  EXPECT_EQ(mesh.simplices, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(mesh.simplex_lines, (std::vector<long>{14}));
}

TEST(GmshSpacetimeReaderErrors, ThirdCoordinateOfOneDimensionTimesTime) {
  std::string text = kSlab1D;
  text.replace(text.find("0.5 0.1 0"), 9, "0.5 0.1 2");
  expect_input_error([&] { read_text(read_spacetime_gmsh, text); }, 12,
                     "z = 2 must be 0 in a 1D x TIME mesh");
}

TEST(GmshSpacetimeReaderErrors, LinesOnlyIsNotASpaceTimeMesh) {
  expect_input_error(
      [] {
        read_text(read_spacetime_gmsh, R"($MeshFormat
2.2 0 8
$EndMeshFormat
$Nodes
2
1 0 0 0
2 1 0 0
$EndNodes
$Elements
1
1 1 0 1 2
$EndElements
)");
      },
      9, "no triangles (1D x TIME) or tetrahedra (2D x TIME)");
}

TEST(GmshSpacetimeReaderErrors, PrismIsNotSupported) {
  expect_input_error(
      [] {
        read_text(read_spacetime_gmsh, R"($MeshFormat
2.2 0 8
$EndMeshFormat
$Nodes
1
1 0 0 0
$EndNodes
$Elements
1
1 6 0 1 1 1 1 1 1
$EndElements
)");
      },
      10, "element type 6 (prism) is not supported for a 2D x TIME space-time mesh");
}

}  // namespace
}  // namespace tents
