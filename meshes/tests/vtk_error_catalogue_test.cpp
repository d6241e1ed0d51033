// These tests name each bad-input class the fuzzers (fuzz/) reached in the legacy VTK reader,
// with its error message: one test per class, on a small hand-written file.

#include <gtest/gtest.h>

#include <string>

#include "tents/meshes/readers.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::expect_input_error;
using testing::read_text;

// Lines 1 to 4.
const std::string kHeader =
    "# vtk DataFile Version 3.0\ncatalogue\nASCII\nDATASET UNSTRUCTURED_GRID\n";
// Lines 5 and 6.
const std::string kPoints = "POINTS 3 double\n0 0 0 1 0 0 0 1 0\n";
// One triangle, lines 7 to 10: kHeader + kPoints + kTriangle is a valid 1D x TIME mesh.
const std::string kTriangle = "CELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n5\n";
const std::string kMesh = kHeader + kPoints + kTriangle;

void read(const std::string& text) {
  read_text(read_spacetime_vtk_legacy, text);
}

TEST(VtkLegacyErrorCatalogue, CellsHoldMoreIntegersThanTheHeaderAnnounces) {
  expect_input_error([] { read(kHeader + kPoints + "CELLS 1 3\n3 0 1 2\n"); }, 8,
                     "CELLS holds more than the 3 integers its header announces");
}

TEST(VtkLegacyErrorCatalogue, CellDataBeforeTheCells) {
  expect_input_error([] { read(kHeader + kPoints + "CELL_DATA 1\n"); }, 7,
                     "CELL_DATA before the geometry it describes");
}

TEST(VtkLegacyErrorCatalogue, CellDataCountDiffersFromTheMesh) {
  expect_input_error([] { read(kMesh + "CELL_DATA 2\n"); }, 11,
                     "CELL_DATA has 2 values, the mesh has 1");
}

TEST(VtkLegacyErrorCatalogue, EmptyOffsets) {
  expect_input_error([] { read(kHeader + kPoints + "CELLS 0 0\nOFFSETS vtktypeint64\n"); }, 8,
                     "OFFSETS needs at least one entry");
}

TEST(VtkLegacyErrorCatalogue, WantedArrayWithTwoComponents) {
  expect_input_error(
      [] { read(kMesh + "POINT_DATA 3\nSCALARS slope double 2\nLOOKUP_TABLE default\n1 1 1\n"); },
      13, "array 'slope' must have 1 component, not 2");
  expect_input_error([] { read(kMesh + "CELL_DATA 1\nFIELD FieldData 1\ntent 2 1 int\n3 4\n"); },
                     13, "array 'tent' must have 1 component, not 2");
}

TEST(VtkLegacyErrorCatalogue, EncodingOtherThanAscii) {
  expect_input_error([] { read("# vtk DataFile Version 3.0\ncatalogue\nUTF8\n"); }, 3,
                     "expected ASCII, got 'UTF8'");
}

TEST(VtkLegacyErrorCatalogue, OffsetsNotFollowedByConnectivity) {
  expect_input_error(
      [] { read(kHeader + kPoints + "CELLS 2 3\nOFFSETS vtktypeint64\n0 3\nCELL_TYPES 1\n5\n"); },
      10, "expected CONNECTIVITY after OFFSETS");
}

TEST(VtkLegacyErrorCatalogue, ScalarsWithoutLookupTable) {
  expect_input_error([] { read(kMesh + "POINT_DATA 3\nSCALARS slope double 1\ndefault\n1 1 1\n"); },
                     13, "expected LOOKUP_TABLE after SCALARS 'slope'");
}

TEST(VtkLegacyErrorCatalogue, SecondSectionOfTheSameKind) {
  expect_input_error([] { read(kMesh + "POINTS 1 double\n0 0 0\n"); }, 11,
                     "more than one POINTS section");
  expect_input_error([] { read(kMesh + "CELLS 1 4\n3 0 1 2\n"); }, 11,
                     "more than one CELLS section");
  expect_input_error([] { read(kMesh + "CELL_TYPES 1\n5\n"); }, 11,
                     "more than one CELL_TYPES section");
}

TEST(VtkLegacyErrorCatalogue, MissingSection) {
  expect_input_error([] { read(kHeader); }, 4, "no POINTS section");
  expect_input_error([] { read(kHeader + kPoints); }, 6, "no CELLS section");
}

TEST(VtkLegacyErrorCatalogue, TooManyPoints) {
  expect_input_error([] { read(kHeader + "POINTS 2147483648 double\n"); }, 5,
                     "header announces 2147483648 points, but the rest of the file (7 bytes)");
}

// A keyword where a value should be: the header announced more values than the section holds.
TEST(VtkLegacyErrorCatalogue, KeywordInsideARunOfValues) {
  expect_input_error([] { read(kHeader + "POINTS 3 double\n0 0 0 1 0 0\nSCALARS\n"); }, 7,
                     "unexpected SCALARS in POINTS: fewer values than its header announces");
  expect_input_error([] { read(kHeader + kPoints + "CELLS 1 4\n3 0 1\nCELL_TYPES 1\n5\n"); }, 9,
                     "unexpected CELL_TYPES in CELLS: fewer values than its header announces");
  expect_input_error([] { read(kHeader + kPoints + "CELL_TYPES 2\n5\n" + kTriangle); }, 9,
                     "unexpected CELLS in CELL_TYPES: fewer values than its header announces");
  expect_input_error(
      [] {
        read(kHeader + kPoints +
             "CELLS 3 3\nOFFSETS vtktypeint64\n0 3\nCONNECTIVITY vtktypeint64\n0 1 2\n");
      },
      10, "unexpected CONNECTIVITY in OFFSETS: fewer values than its header announces");
  expect_input_error(
      [] {
        read(kMesh +
             "POINT_DATA 3\nSCALARS slope double\nLOOKUP_TABLE default\n1 1\nCELL_DATA 1\n");
      },
      15, "unexpected CELL_DATA in POINT_DATA: fewer values than its header announces");
}

TEST(VtkLegacyErrorCatalogue, EndOfFileInsideASection) {
  expect_input_error([] { read("# vtk DataFile Version 3.0\n"); }, 1,
                     "unexpected end of file in the VTK header");
  expect_input_error([] { read("# vtk DataFile Version 3.0\ncatalogue\nASCII\n"); }, 3,
                     "unexpected end of file in the VTK header");
  // Trailing blanks so that the announced values would fit: the end of the file is the error.
  expect_input_error([] { read(kHeader + kPoints + "CELLS 1 4\n3 0 1  \n"); }, 8,
                     "unexpected end of file in CELLS");
  expect_input_error([] { read(kHeader + kPoints + "CELLS 2 3\nOFFSETS vtktypeint64\n0\n"); }, 9,
                     "unexpected end of file in OFFSETS");
  expect_input_error(
      [] { read(kMesh + "POINT_DATA 3\nSCALARS slope double\nLOOKUP_TABLE default\n1 1   \n"); },
      14, "unexpected end of file in POINT_DATA");
  expect_input_error([] { read(kMesh + "CELL_DATA 1\nSCALARS tent int\n"); }, 12,
                     "unexpected end of file in CELL_DATA");
  expect_input_error([] { read(kMesh + "FIELD FieldData\n"); }, 11,
                     "unexpected end of file in FIELD");
}

}  // namespace
}  // namespace tents
