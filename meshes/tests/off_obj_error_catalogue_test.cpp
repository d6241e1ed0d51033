// These tests name each bad-input class the fuzzers (fuzz/) reached in the OFF and OBJ
// readers, with its error message: one test per class, on a small hand-written file.

#include <gtest/gtest.h>

#include <string>

#include "tents/mesh/space_mesh.hpp"
#include "tents/meshes/readers.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::expect_input_error;
using testing::read_text;

// One triangle, lines 1 to 6.
const char* kOff = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

// kOff with its first `original` replaced.
std::string off_with(const std::string& original, const std::string& replacement) {
  std::string text = kOff;
  return text.replace(text.find(original), original.size(), replacement);
}

void read_off(const std::string& text) {
  read_text(read_space_off, text);
}

TEST(OffErrorCatalogue, OffVariant) {
  expect_input_error([] { read_off(off_with("OFF\n", "COFF\n")); }, 1,
                     "OFF variant 'COFF' is not supported (expected OFF)");
  expect_input_error([] { read_off(off_with("OFF\n", "NOFF\n")); }, 1,
                     "OFF variant 'NOFF' is not supported (expected OFF)");
}

TEST(OffErrorCatalogue, FaceWithTooFewVertexIndices) {
  expect_input_error([] { read_off(off_with("3 0 1 2\n", "3 0 1\n# padding\n")); }, 6,
                     "expected 3 vertex indices, got 2");
}

TEST(OffErrorCatalogue, EndOfFileInTheHeader) {
  expect_input_error([] { read_off("OFF\n"); }, 1, "unexpected end of file in the OFF header");
  expect_input_error([] { read_off("# nothing but a comment\n"); }, 1,
                     "unexpected end of file in the OFF header");
}

TEST(OffErrorCatalogue, NonZeroZ) {
  expect_input_error([] { read_off(off_with("1 0 0\n", "1 0 -2\n")); }, 4,
                     "z = -2 must be 0 in a 2D mesh");
  expect_input_error([] { read_off(off_with("0 1 0\n", "0 1 1/3\n")); }, 5,
                     "z = 1/3 must be 0 in a 2D mesh");
  // OBJ vertices go through the same check.
  expect_input_error([] { read_text(read_space_obj, "v 0 0 0\nv 1 0 -0.5\n"); }, 2,
                     "z = -1/2 must be 0 in a 2D mesh");
}

// The OFF reader accepts a file without faces; the mesh it gives is then refused by
// SpaceMesh::build (the next step of the `off` fuzz target and of `tents pitch`).
TEST(OffErrorCatalogue, NoFacesIsNoMesh) {
  // Refused by the reader, on the line of the counts.
  expect_input_error([] { read_text(read_space_off, "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"); }, 2,
                     "the mesh has no faces");
}

}  // namespace
}  // namespace tents
