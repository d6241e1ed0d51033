#include <gtest/gtest.h>

#include "tents/meshes/readers.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::expect_input_error;
using testing::q;
using testing::read_text;

const char* kSquare = R"(tents-space 1
# a unit square in two triangles
dimension 2
vertices 4
0 0
1 0

1 1
0 1/3
simplices 2
0 1 2
0 2 3
times 4
0
0.1
0
-2.5e-1
slopes 4
1
1
1/2
3
)";

TEST(NativeReader, SpaceMeshWithCommentsTimesAndSlopes) {
  const SpaceMeshData mesh = read_text(read_space_native, kSquare);
  EXPECT_EQ(mesh.dimension, 2);
  EXPECT_EQ(mesh.coordinates,
            (std::vector<Rational>{q(0), q(0), q(1), q(0), q(1), q(1), q(0), q(1, 3)}));
  EXPECT_EQ(mesh.vertex_lines, (std::vector<long>{5, 6, 8, 9}));
  EXPECT_EQ(mesh.simplices, (std::vector<int>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(mesh.simplex_lines, (std::vector<long>{11, 12}));
  ASSERT_TRUE(mesh.times.has_value());
  EXPECT_EQ(*mesh.times, (std::vector<Rational>{q(0), q(1, 10), q(0), q(-1, 4)}));
  ASSERT_TRUE(mesh.slopes.has_value());
  EXPECT_EQ(*mesh.slopes, (std::vector<Rational>{q(1), q(1), q(1, 2), q(3)}));
}

TEST(NativeReader, SpacetimeMeshWithSlopesMetricsAndTents) {
  const SpaceTimeMeshData mesh = read_text(read_spacetime_native, R"(tents-spacetime 1
dimension 1
vertices 3
0 0
1 0
0.5 0.25
simplices 1
0 1 2
tents 1
4
metrics 3
1
2
1/4
slopes 3
1
1
1
)");
  EXPECT_EQ(mesh.space_dimension, 1);
  EXPECT_EQ(mesh.coordinates, (std::vector<Rational>{q(0), q(0), q(1), q(0), q(1, 2), q(1, 4)}));
  EXPECT_EQ(mesh.simplices, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(*mesh.tents, (std::vector<long>{4}));
  EXPECT_EQ(*mesh.metrics, (std::vector<Rational>{q(1), q(2), q(1, 4)}));
  EXPECT_EQ(mesh.slopes->size(), 3u);
}

TEST(NativeReader, MetricsOfTwoDimensionsHaveThreeNumbersPerVertex) {
  const SpaceTimeMeshData mesh = read_text(read_spacetime_native, R"(tents-spacetime 1
dimension 2
vertices 1
0 0 0
simplices 0
metrics 1
1 0 1
)");
  EXPECT_EQ(mesh.metrics->size(), 3u);
}

std::string square_with(const std::string& original, const std::string& replacement) {
  std::string text = kSquare;
  return text.replace(text.find(original), original.size(), replacement);
}

TEST(NativeReaderErrors, DimensionMustBeOneTwoOrThree) {
  expect_input_error(
      [] { read_text(read_space_native, square_with("dimension 2", "dimension 4")); }, 3,
      "dimension must be 1, 2 or 3");
}

TEST(NativeReaderErrors, WrongHeader) {
  expect_input_error([] { read_text(read_space_native, "tents-spacetime 1\n"); }, 1,
                     "expected 'tents-space 1'");
  expect_input_error([] { read_text(read_space_native, "tents-space 2\n"); }, 1,
                     "unsupported version");
}

TEST(NativeReaderErrors, WrongCoordinateCount) {
  expect_input_error([] { read_text(read_space_native, square_with("1 1\n", "1 1 0\n")); }, 8,
                     "expected 2 coordinates, got 3");
}

TEST(NativeReaderErrors, NotANumberAndNan) {
  expect_input_error([] { read_text(read_space_native, square_with("1 1\n", "1 abc\n")); }, 8,
                     "not a number: 'abc'");
  expect_input_error([] { read_text(read_space_native, square_with("1 1\n", "NaN 1\n")); }, 8,
                     "NaN is not a coordinate");
}

TEST(NativeReaderErrors, VertexIndexOutOfRange) {
  expect_input_error([] { read_text(read_space_native, square_with("0 2 3", "0 2 4")); }, 12,
                     "vertex index 4 out of range");
  expect_input_error([] { read_text(read_space_native, square_with("0 2 3", "0 -1 3")); }, 12,
                     "vertex index -1 out of range");
}

TEST(NativeReaderErrors, OptionalSectionCountMustMatch) {
  expect_input_error([] { read_text(read_space_native, square_with("slopes 4", "slopes 3")); }, 18,
                     "section 'slopes' has count 3, the mesh has 4 vertices");
}

TEST(NativeReaderErrors, UnknownAndRepeatedSections) {
  expect_input_error([] { read_text(read_space_native, square_with("times 4", "weights 4")); }, 13,
                     "unknown section 'weights'");
  expect_input_error(
      [] { read_text(read_space_native, std::string(kSquare) + "times 4\n0\n0\n0\n0\n"); }, 23,
      "section 'times' appears twice");
}

TEST(NativeReaderErrors, SlopeMustBePositive) {
  expect_input_error([] { read_text(read_space_native, square_with("1/2\n3", "0\n3")); }, 21,
                     "slope must be positive");
}

TEST(NativeReaderErrors, TruncatedFile) {
  const std::string text = std::string(kSquare).substr(0, std::string(kSquare).find("0 1/3"));
  expect_input_error([&] { read_text(read_space_native, text); }, 4,
                     "header announces 4 vertices, but the rest of the file (13 bytes) holds at "
                     "most 3 (at least 4 bytes each)");
  expect_input_error([&] { read_text(read_space_native, text + "#\n#\n"); }, 10,
                     "unexpected end of file in vertices");
}

TEST(NativeReaderErrors, CountLargerThanTheData) {
  expect_input_error(
      [] { read_text(read_space_native, square_with("vertices 4", "vertices 4000000")); }, 4,
      "header announces 4000000 vertices, but the rest of the file (86 bytes) holds at most 21");
  expect_input_error([] { read_text(read_space_native, square_with("vertices 4", "vertices 5")); },
                     10, "unexpected 'simplices' in section 'vertices'");
}

TEST(NativeReaderErrors, TentIdsAreNonNegativeIntegers) {
  const std::string head =
      "tents-spacetime 1\ndimension 1\nvertices 3\n0 0\n1 0\n0 1\n"
      "simplices 1\n0 1 2\ntents 1\n";
  expect_input_error([&] { read_text(read_spacetime_native, head + "1.5\n"); }, 10,
                     "not an integer: '1.5'");
  expect_input_error([&] { read_text(read_spacetime_native, head + "-1\n"); }, 10,
                     "tent id -1 out of range");
}

}  // namespace
}  // namespace tents
