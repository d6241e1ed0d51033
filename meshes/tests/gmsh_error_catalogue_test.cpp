// These tests name each bad-input class the fuzzers (fuzz/) reached in the Gmsh readers, with
// its error message: one test per class, on a small hand-written file.

#include <gtest/gtest.h>

#include <string>

#include "tents/meshes/readers.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::expect_input_error;
using testing::read_text;

// One triangle: a 1D x TIME space-time mesh, 13 lines.
const char* kTriangle22 = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$Nodes
3
1 0 0 0
2 1 0 0
3 0 1 0
$EndNodes
$Elements
1
1 2 0 1 2 3
$EndElements
)";

// A slope view for kTriangle22, lines 14 to 26.
const char* kSlopeView = R"($NodeData
1
"slope"
1
0.0
3
0
1
3
1 1
2 1
3 1
$EndNodeData
)";

// `text` with its first `original` replaced.
std::string with(std::string text, const std::string& original, const std::string& replacement) {
  return text.replace(text.find(original), original.size(), replacement);
}

// kTriangle22 followed by kSlopeView, with one piece of the view replaced.
std::string with_view(const std::string& original, const std::string& replacement) {
  return std::string(kTriangle22) + with(kSlopeView, original, replacement);
}

TEST(GmshErrorCatalogue, NodeDataWithMoreThanOneComponent) {
  expect_input_error([] { read_text(read_spacetime_gmsh, with_view("0\n1\n3\n", "0\n2\n3\n")); },
                     22, "$NodeData \"slope\" must have 1 component, not 2");
}

TEST(GmshErrorCatalogue, ElementWithTheWrongNodeCountForItsType) {
  const auto element = [](const std::string& line) {
    return with(kTriangle22, "1 2 0 1 2 3", line);
  };
  expect_input_error([&] { read_text(read_spacetime_gmsh, element("1 20 0 1 2 3")); }, 12,
                     "element type 20 (9-node triangle) needs 9 nodes, got 3");
  expect_input_error([&] { read_text(read_spacetime_gmsh, element("1 1 0 1 2 3")); }, 12,
                     "element type 1 (line) needs 2 nodes, got 3");
  expect_input_error([&] { read_text(read_spacetime_gmsh, element("1 15 0 1 2")); }, 12,
                     "element type 15 (point) needs 1 nodes, got 2");
  expect_input_error([&] { read_text(read_spacetime_gmsh, element("1 8 0 1 2")); }, 12,
                     "element type 8 (second-order line) needs 3 nodes, got 2");
  expect_input_error([&] { read_text(read_spacetime_gmsh, element("1 4 0 1 2 3")); }, 12,
                     "element type 4 (tetrahedron) needs 4 nodes, got 3");
}

TEST(GmshErrorCatalogue, PrismInASpaceMesh) {
  expect_input_error(
      [] { read_text(read_space_gmsh, with(kTriangle22, "1 2 0 1 2 3", "1 6 0 1 2 3 1 2 3")); }, 12,
      "element type 6 (prism) is not supported for a 3D space mesh");
}

TEST(GmshErrorCatalogue, SectionWithoutItsEndMarker) {
  expect_input_error([] { read_text(read_spacetime_gmsh, "$MeshFormat\n2.2 0 8\n$Nodes\n"); }, 3,
                     "expected $EndMeshFormat, got '$Nodes'");
  // One element more than the count announces.
  expect_input_error(
      [] {
        read_text(read_spacetime_gmsh,
                  with(kTriangle22, "1 2 0 1 2 3\n", "1 2 0 1 2 3\n2 2 0 1 2 3\n"));
      },
      13, "expected $EndElements, got '2 2 0 1 2 3'");
  expect_input_error([] { read_text(read_spacetime_gmsh, with_view("3 1\n", "3 1\n4 1\n")); }, 26,
                     "expected $EndNodeData, got '4 1'");
}

TEST(GmshErrorCatalogue, LineThatIsNotASection) {
  expect_input_error(
      [] {
        read_text(read_spacetime_gmsh, with(kTriangle22, "$Nodes\n", "hello world\n$Nodes\n"));
      },
      4, "expected a section such as $Nodes, got 'hello world'");
  expect_input_error(
      [] { read_text(read_spacetime_gmsh, with(kTriangle22, "$Nodes\n", "$Nodes 3\n")); }, 4,
      "expected a section such as $Nodes, got '$Nodes 3'");
}

TEST(GmshErrorCatalogue, IntegerTagLineWithTwoNumbers) {
  expect_input_error([] { read_text(read_spacetime_gmsh, with_view("3\n0\n1\n", "3\n0 0\n1\n")); },
                     20, "expected an integer tag (1 numbers), got 2");
}

TEST(GmshErrorCatalogue, FewerThanThreeIntegerTags) {
  expect_input_error([] { read_text(read_spacetime_gmsh, with_view("3\n0\n1\n3\n", "2\n0\n1\n")); },
                     19, "expected at least 3 integer tags in $NodeData");
}

TEST(GmshErrorCatalogue, NodeTagLineWithTwoNumbers) {
  expect_input_error(
      [] {
        read_text(read_spacetime_gmsh, R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Nodes
1 3 1 3
2 1 0 3
1 2
$Padding so that the three announced nodes would fit: the error is the line, not the count
$EndPadding
)");
      },
      7, "expected one node tag, got 2 numbers");
}

TEST(GmshErrorCatalogue, IntegerTagCountWithTwoNumbers) {
  expect_input_error([] { read_text(read_space_gmsh, with_view("0.0\n3\n", "0.0\n3 0\n")); }, 19,
                     "expected the number of integer tags (1 numbers), got 2");
}

TEST(GmshErrorCatalogue, NodeCountWithTwoNumbers) {
  expect_input_error(
      [] { read_text(read_space_gmsh, with(kTriangle22, "$Nodes\n3\n", "$Nodes\n3 3\n")); }, 5,
      "expected the number of nodes (1 numbers), got 2");
}

TEST(GmshErrorCatalogue, StringTagCountWithTwoNumbers) {
  expect_input_error(
      [] { read_text(read_spacetime_gmsh, with_view("$NodeData\n1\n", "$NodeData\n1 1\n")); }, 15,
      "expected the number of string tags (1 numbers), got 2");
}

TEST(GmshErrorCatalogue, SecondNodesSection) {
  expect_input_error(
      [] {
        read_text(read_spacetime_gmsh,
                  std::string(kTriangle22) + "$Nodes\n1\n4 0 0 1\n$EndNodes\n");
      },
      14, "more than one $Nodes section");
}

TEST(GmshErrorCatalogue, NoNodesSection) {
  expect_input_error(
      [] {
        read_text(
            read_spacetime_gmsh,
            "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Elements\n1\n1 2 0 1 2 3\n$EndElements\n");
      },
      7, "no $Nodes section");
}

TEST(GmshErrorCatalogue, NodeTagTwiceInNodeData) {
  expect_input_error([] { read_text(read_spacetime_gmsh, with_view("1 1\n2 1\n", "1 1\n1 2\n")); },
                     24, "tag 1 appears twice in $NodeData");
}

TEST(GmshErrorCatalogue, NodeBlocksHoldFewerNodesThanTheHeader) {
  expect_input_error(
      [] {
        read_text(read_spacetime_gmsh, R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Nodes
1 4 1 4
2 1 0 3
1
2
3
0 0 0
1 0 0
0 1 0
$EndNodes
)");
      },
      12, "the node blocks hold 3 nodes, the $Nodes header says 4");
}

// A message quoting input bytes stays printable: the escape byte of a terminal colour code
// in an unknown section name comes out as the four characters \x1b.
TEST(GmshErrorCatalogue, MessageQuotingControlBytesIsPrintable) {
  const std::string text = std::string(kTriangle22) + "$Colour\x1b[31m\nred\n";
  expect_input_error([&] { read_text(read_spacetime_gmsh, text); }, 15,
                     "unexpected end of file in $Colour\\x1b[31m");
  try {
    read_text(read_spacetime_gmsh, text);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("\\x1b"), std::string::npos) << message;
    EXPECT_EQ(message.find('\x1b'), std::string::npos) << message;
    EXPECT_EQ(error.located().find('\x1b'), std::string::npos);
  }
}

}  // namespace
}  // namespace tents
