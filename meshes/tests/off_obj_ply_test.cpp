#include <gtest/gtest.h>

#include "tents/meshes/readers.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::expect_input_error;
using testing::q;
using testing::read_text;
using testing::ScratchDir;

const char* kOff = R"(OFF
# two triangles
4 2 0
0 0 0
0.1 0 0
0.1 0.1 0
0 0.1 0
3 0 1 2
3 0 2 3 255 0 0
)";

TEST(OffReader, TrianglesReadExactly) {
  const SpaceMeshData mesh = read_text(read_space_off, kOff);
  EXPECT_EQ(mesh.dimension, 2);
  EXPECT_EQ(mesh.coordinates, (std::vector<Rational>{q(0), q(0), q(1, 10), q(0), q(1, 10), q(1, 10),
                                                     q(0), q(1, 10)}));
  EXPECT_EQ(mesh.simplices, (std::vector<int>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(mesh.vertex_lines, (std::vector<long>{4, 5, 6, 7}));
  EXPECT_EQ(mesh.simplex_lines, (std::vector<long>{8, 9}));
}

std::string off_with(const std::string& original, const std::string& replacement) {
  std::string text = kOff;
  return text.replace(text.find(original), original.size(), replacement);
}

TEST(OffReaderErrors, ZMustBeZero) {
  expect_input_error([] { read_text(read_space_off, off_with("0.1 0.1 0", "0.1 0.1 1")); }, 6,
                     "z = 1 must be 0 in a 2D mesh");
}

TEST(OffReaderErrors, OnlyTriangles) {
  expect_input_error([] { read_text(read_space_off, off_with("3 0 1 2", "4 0 1 2 3")); }, 8,
                     "face with 4 vertices: only triangles are supported");
}

TEST(OffReaderErrors, IndexOutOfRangeAndTruncation) {
  expect_input_error([] { read_text(read_space_off, off_with("3 0 1 2", "3 0 1 4")); }, 8,
                     "vertex index 4 out of range");
  expect_input_error([] { read_text(read_space_off, off_with("4 2 0", "4 3 0")); }, 9,
                     "unexpected end of file in the OFF faces");
  expect_input_error([] { read_text(read_space_off, off_with("0 0.1 0\n", "0 0.1\n")); }, 7,
                     "expected 3 coordinates, got 2");
}

TEST(ObjReader, FaceFormsAndNegativeIndices) {
  const SpaceMeshData mesh = read_text(read_space_obj, R"(# square
o square
v 0 0 0
v 1 0 0
vt 0 0
vn 0 0 1
v 1 1/2 0
f 1/1/1 2//1 3
v 0 1 0
f -4 -2 -1
)");
  EXPECT_EQ(mesh.vertex_count(), 4u);
  EXPECT_EQ(mesh.coordinates[5], q(1, 2));
  EXPECT_EQ(mesh.simplices, (std::vector<int>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(mesh.vertex_lines, (std::vector<long>{3, 4, 7, 9}));
  EXPECT_EQ(mesh.simplex_lines, (std::vector<long>{8, 10}));
}

TEST(ObjReaderErrors, QuadsAndBadIndices) {
  expect_input_error([] { read_text(read_space_obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 1\n"); }, 4,
                     "face with 4 vertices");
  expect_input_error([] { read_text(read_space_obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"); }, 4,
                     "vertex index 4 out of range");
  expect_input_error([] { read_text(read_space_obj, "v 0 0 0\nf 0 1 2\n"); }, 2,
                     "vertex index 0 out of range");
  expect_input_error([] { read_text(read_space_obj, "v 0 0 0.5\n"); }, 1,
                     "z = 1/2 must be 0 in a 2D mesh");
}

const char* kPly = R"(ply
format ascii 1.0
element vertex 4
property double x
property double y
property double z
element face 2
property list uchar int vertex_indices
end_header
0 0 0
0.5 0 0
0.5 0.25 0
0 0.25 0
3 0 1 2
3 0 2 3
)";

TEST(PlyReader, ThroughOpenMesh) {
  ScratchDir dir;
  const SpaceMeshData mesh = read_space_mesh(dir.write("square.ply", kPly));
  EXPECT_EQ(mesh.dimension, 2);
  // Values that are floats come through exactly.
  EXPECT_EQ(mesh.coordinates,
            (std::vector<Rational>{q(0), q(0), q(1, 2), q(0), q(1, 2), q(1, 4), q(0), q(1, 4)}));
  EXPECT_EQ(mesh.simplices, (std::vector<int>{0, 1, 2, 0, 2, 3}));
  // OpenMesh tells no lines: vertices and faces name the header line of their element.
  EXPECT_EQ(mesh.vertex_lines, (std::vector<long>{3, 3, 3, 3}));
  EXPECT_EQ(mesh.simplex_lines, (std::vector<long>{7, 7}));
}

TEST(PlyReaderErrors, ZMustBeZeroAndOnlyTriangles) {
  ScratchDir dir;
  std::string lifted = kPly;
  lifted.replace(lifted.find("0 0.25 0\n"), 9, "0 0.25 1\n");
  expect_input_error([&] { read_space_mesh(dir.write("lifted.ply", lifted)); }, 3,
                     "vertex 3: z = 1 must be 0 in a 2D mesh");
  std::string quad = kPly;
  quad.replace(quad.find("element face 2"), 14, "element face 1");
  quad.replace(quad.find("3 0 1 2\n3 0 2 3\n"), 16, "4 0 1 2 3\n");
  expect_input_error([&] { read_space_mesh(dir.write("quad.ply", quad)); }, 7,
                     "face 0 has 4 vertices: only triangles are supported");
}

TEST(PlyReaderErrors, GarbageIsACleanError) {
  ScratchDir dir;
  expect_input_error([&] { read_space_mesh(dir.write("garbage.ply", "ply\nnonsense\n")); }, 2,
                     "unexpected line in the PLY header: 'nonsense'");
  // A list count that is no count: found when the lists are checked, before OpenMesh.
  std::string bad = kPly;
  bad.replace(bad.find("3 0 1 2\n"), 8, "x y z w\n");
  expect_input_error([&] { read_space_mesh(dir.write("bad-data.ply", bad)); }, 14,
                     "not an integer: 'x'");
  // A list longer than the rest of the file.
  std::string short_face = kPly;
  short_face.replace(short_face.find("3 0 2 3\n"), 8, "3 0 2\n");
  expect_input_error(
      [&] { read_space_mesh(dir.write("short.ply", short_face)); }, 15,
      "face 1: a list of 3 items, but the rest of the file (4 bytes) holds at most 2");
  // A mesh OpenMesh repairs (the same face twice): the header's counts give it away.
  std::string twice = kPly;
  twice.replace(twice.find("3 0 2 3\n"), 8, "3 0 1 2\n");
  expect_input_error([&] { read_space_mesh(dir.write("twice.ply", twice)); }, 7,
                     "OpenMesh changed the mesh while reading it");
}

}  // namespace
}  // namespace tents
