// These tests name each bad-input class the fuzzers (fuzz/) reached in the VTU reader and its
// XML scanner, with its error message: one test per class, on a small hand-written file.

#include <gtest/gtest.h>

#include <string>

#include "tents/meshes/readers.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::expect_input_error;
using testing::read_text;

// One triangle (1D x TIME), 14 lines, no newline at the end: errors found at the end of the
// input are reported on line 14.
const char* kVtu = R"(<VTKFile type="UnstructuredGrid">
<UnstructuredGrid>
<Piece NumberOfPoints="3" NumberOfCells="1">
<Points>
<DataArray NumberOfComponents="3">0 0 0 1 0 0 0 1 0</DataArray>
</Points>
<Cells>
<DataArray Name="connectivity">0 1 2</DataArray>
<DataArray Name="offsets">3</DataArray>
<DataArray Name="types">5</DataArray>
</Cells>
</Piece>
</UnstructuredGrid>
</VTKFile>)";

const char* kPointsArray = R"(<DataArray NumberOfComponents="3">0 0 0 1 0 0 0 1 0</DataArray>)";

// kVtu with its first `original` replaced.
std::string vtu_with(const std::string& original, const std::string& replacement) {
  std::string text = kVtu;
  return text.replace(text.find(original), original.size(), replacement);
}

void read(const std::string& text) {
  read_text(read_spacetime_vtu, text);
}

TEST(VtuErrorCatalogue, PieceWithoutACount) {
  expect_input_error(
      [] { read(vtu_with(R"(NumberOfPoints="3" NumberOfCells="1")", R"(NumberOfPoints="3")")); }, 3,
      "<Piece> needs NumberOfCells");
  expect_input_error(
      [] { read(vtu_with(R"(NumberOfPoints="3" NumberOfCells="1")", R"(NumberOfCells="1")")); }, 3,
      "<Piece> needs NumberOfPoints");
}

// An empty count used to give "not an integer: ''", which quotes nothing and names nothing.
TEST(VtuErrorCatalogue, PieceWithAnEmptyCount) {
  expect_input_error([] { read(vtu_with(R"(NumberOfPoints="3")", R"(NumberOfPoints="")")); }, 3,
                     "<Piece> NumberOfPoints is empty, expected a count");
  expect_input_error([] { read(vtu_with(R"(NumberOfCells="1")", R"(NumberOfCells="")")); }, 3,
                     "<Piece> NumberOfCells is empty, expected a count");
}

TEST(VtuErrorCatalogue, DataArrayOutsideAPiece) {
  expect_input_error(
      [] {
        read(std::string("<VTKFile type=\"UnstructuredGrid\">\n<Points>\n") + kPointsArray +
             "\n</Points>\n</VTKFile>");
      },
      3, "DataArray outside a <Piece>");
}

TEST(VtuErrorCatalogue, PointsWithoutThreeComponents) {
  expect_input_error(
      [] { read(vtu_with(R"(NumberOfComponents="3")", R"(NumberOfComponents="2")")); }, 5,
      "Points must have NumberOfComponents=\"3\"");
  expect_input_error([] { read(vtu_with(R"( NumberOfComponents="3")", "")); }, 5,
                     "Points must have NumberOfComponents=\"3\"");
}

TEST(VtuErrorCatalogue, SlopeArrayWithTwoComponents) {
  expect_input_error(
      [] {
        read(vtu_with("</Points>\n",
                      "</Points>\n<PointData>\n"
                      "<DataArray Name=\"slope\" NumberOfComponents=\"2\">1 1 1 1 1 1</DataArray>\n"
                      "</PointData>\n"));
      },
      8, "array 'slope' must have 1 component");
}

TEST(VtuErrorCatalogue, DuplicateCellsArray) {
  expect_input_error(
      [] {
        read(vtu_with(R"(<DataArray Name="offsets">3</DataArray>)",
                      R"(<DataArray Name="connectivity">0 1 2</DataArray>)"));
      },
      9, "duplicate Cells array");
}

TEST(VtuErrorCatalogue, EmptyDataArray) {
  expect_input_error([] { read(vtu_with(kPointsArray, R"(<DataArray NumberOfComponents="3"/>)")); },
                     5, "empty DataArray in <Points>");
  expect_input_error(
      [] {
        read(vtu_with(R"(<DataArray Name="types">5</DataArray>)", R"(<DataArray Name="types"/>)"));
      },
      10, "empty DataArray in <Cells>");
}

TEST(VtuErrorCatalogue, DataArrayNotClosed) {
  expect_input_error([] { read(vtu_with("0 1 0</DataArray>\n</Points>", "0 1 0\n</Points>")); }, 6,
                     "expected </DataArray>");
}

TEST(VtuErrorCatalogue, UnquotedAttributeValue) {
  expect_input_error([] { read(vtu_with(R"(type="UnstructuredGrid")", "type=UnstructuredGrid")); },
                     1, "expected a quoted value for attribute type");
}

TEST(VtuErrorCatalogue, MalformedTag) {
  // No name after '<'.
  expect_input_error([] { read(vtu_with("<UnstructuredGrid>", "< UnstructuredGrid>")); }, 2,
                     "malformed tag");
  // '/' not followed by '>'.
  expect_input_error([] { read(vtu_with(R"(NumberOfCells="1">)", R"(NumberOfCells="1"/ >)")); }, 3,
                     "malformed tag <Piece>");
}

TEST(VtuErrorCatalogue, SecondPieceOrArray) {
  expect_input_error(
      [] {
        read(vtu_with("</Piece>\n",
                      "</Piece>\n<Piece NumberOfPoints=\"0\" NumberOfCells=\"0\"/>\n"));
      },
      13, "more than one Piece is not supported");
  expect_input_error([] { read(vtu_with("</Points>", std::string(kPointsArray) + "\n</Points>")); },
                     6, "more than one Points array");
  expect_input_error(
      [] {
        read(vtu_with("</Points>\n",
                      "</Points>\n<PointData>\n<DataArray Name=\"slope\">1 1 1</DataArray>\n"
                      "<DataArray Name=\"slope\">1 1 1</DataArray>\n</PointData>\n"));
      },
      9, "more than one array 'slope'");
}

TEST(VtuErrorCatalogue, MissingPieceOrPoints) {
  expect_input_error(
      [] { read("<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid/>\n</VTKFile>"); }, 3,
      "no <Piece> in the file");
  expect_input_error(
      [] { read(vtu_with(std::string("<Points>\n") + kPointsArray + "\n</Points>\n", "")); }, 11,
      "no Points array");
}

TEST(VtuErrorCatalogue, NoVtkFileElement) {
  expect_input_error([] { read("<?xml version=\"1.0\"?>\n<PolyData/>"); }, 2,
                     "not a VTK XML file: no <VTKFile> element");
}

TEST(VtuErrorCatalogue, EndOfFileInsideMarkup) {
  expect_input_error([] { read("<!-- never closed"); }, 1, "unexpected end of file in a comment");
  expect_input_error([] { read("<VTKFile type=\"UnstructuredGrid\">\n<!DOCTYPE vtk"); }, 2,
                     "unexpected end of file in a declaration");
  expect_input_error([] { read("<?xml version=\"1.0\""); }, 1,
                     "unexpected end of file in a processing instruction");
  expect_input_error([] { read("<VTKFile type=\"Unstruct"); }, 1,
                     "unexpected end of file in a tag");
}

TEST(VtuErrorCatalogue, UnknownCellType) {
  expect_input_error([] { read(vtu_with(R"(Name="types">5<)", R"(Name="types">99<)")); }, 8,
                     "unknown VTK cell type 99");
}

}  // namespace
}  // namespace tents
