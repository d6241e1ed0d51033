#include <gtest/gtest.h>

#include "tents/meshes/readers.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::expect_input_error;
using testing::q;
using testing::read_text;

// The shape ngstents' DrawPitchedTentsVTK writes: a soup of tetrahedra, 6-digit floats,
// point data tentlevel / tentnumber; numbers wrap lines freely.
const char* kNgstents = R"(# vtk DataFile Version 3.0
vtk output
ASCII
DATASET UNSTRUCTURED_GRID
POINTS 5 float
0 0 0 1 0 0
0 1 0 0.333333 0.333333 0.141421
1 1
0
CELLS 2 10
4 0 3 1 2
4 1 3 4 2
CELL_TYPES 2
10
10
POINT_DATA 5
FIELD FieldData 2
tentlevel 1 5 float
0 0 0 1 0
tentnumber 1 5 float
0 0 0 0 0
CELL_DATA 2
SCALARS tent int 1
LOOKUP_TABLE default
3 5
)";

TEST(VtkLegacyReader, NgstentsStyleTetrahedra) {
  const SpaceTimeMeshData mesh = read_text(read_spacetime_vtk_legacy, kNgstents);
  EXPECT_EQ(mesh.space_dimension, 2);
  ASSERT_EQ(mesh.vertex_count(), 5u);
  EXPECT_EQ(mesh.coordinates[9], q(333333, 1000000));
  EXPECT_EQ(mesh.coordinates[11], q(141421, 1000000));
  EXPECT_EQ(mesh.vertex_lines, (std::vector<long>{6, 6, 7, 7, 8}));
  EXPECT_EQ(mesh.simplices, (std::vector<int>{0, 3, 1, 2, 1, 3, 4, 2}));
  EXPECT_EQ(mesh.simplex_lines, (std::vector<long>{11, 12}));
  ASSERT_TRUE(mesh.tents.has_value());
  EXPECT_EQ(*mesh.tents, (std::vector<long>{3, 5}));
  EXPECT_FALSE(mesh.slopes.has_value());
}

TEST(VtkLegacyReader, TrianglesWithSlopesAndLowerCellsIgnored) {
  const SpaceTimeMeshData mesh = read_text(read_spacetime_vtk_legacy, R"(# vtk DataFile Version 2.0

ascii
DATASET UNSTRUCTURED_GRID
POINTS 3 double
0 0 0  1 0 0  0.5 0.1 0
CELLS 2 7
2 0 1
3 0 1 2
CELL_TYPES 2
3 5
POINT_DATA 3
SCALARS slope double
LOOKUP_TABLE default
1 1/2 2
CELL_DATA 2
FIELD FieldData 1
tentnumber 1 2 int
9 4
)");
  EXPECT_EQ(mesh.space_dimension, 1);
  EXPECT_EQ(mesh.coordinates, (std::vector<Rational>{q(0), q(0), q(1), q(0), q(1, 2), q(1, 10)}));
  EXPECT_EQ(mesh.simplices, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(*mesh.slopes, (std::vector<Rational>{q(1), q(1, 2), q(2)}));
  EXPECT_EQ(*mesh.tents, (std::vector<long>{4}));  // the line cell is not a simplex
}

TEST(VtkLegacyReader, Version51OffsetsAndConnectivity) {
  const SpaceTimeMeshData mesh = read_text(read_spacetime_vtk_legacy, R"(# vtk DataFile Version 5.1
vtk output
ASCII
DATASET UNSTRUCTURED_GRID
POINTS 4 float
0 0 0 1 0 0 0 1 0 0 0 1
METADATA
INFORMATION 0

CELLS 2 4
OFFSETS vtktypeint64
0 4
CONNECTIVITY vtktypeint64
0 1 2 3
CELL_TYPES 1
10
)");
  EXPECT_EQ(mesh.space_dimension, 2);
  EXPECT_EQ(mesh.simplices, (std::vector<int>{0, 1, 2, 3}));
}

std::string ngstents_with(const std::string& original, const std::string& replacement) {
  std::string text = kNgstents;
  return text.replace(text.find(original), original.size(), replacement);
}

TEST(VtkLegacyReaderErrors, BinaryIsRejected) {
  expect_input_error([] { read_text(read_spacetime_vtk_legacy, ngstents_with("ASCII", "BINARY")); },
                     3, "binary VTK files are not supported");
}

TEST(VtkLegacyReaderErrors, NotAVtkFile) {
  expect_input_error([] { read_text(read_spacetime_vtk_legacy, "hello\n"); }, 1,
                     "not a legacy VTK file");
}

TEST(VtkLegacyReaderErrors, OtherDatasetsAreRejected) {
  expect_input_error(
      [] { read_text(read_spacetime_vtk_legacy, ngstents_with("UNSTRUCTURED_GRID", "POLYDATA")); },
      4, "dataset 'POLYDATA' is not supported");
}

TEST(VtkLegacyReaderErrors, UnsupportedCellTypeOfTheTopDimension) {
  expect_input_error(
      [] { read_text(read_spacetime_vtk_legacy, ngstents_with("10\n10\n", "10\n12\n")); }, 12,
      "VTK cell type 12 is not supported for a 2D x TIME mesh");
}

TEST(VtkLegacyReaderErrors, PointIndexOutOfRange) {
  expect_input_error(
      [] { read_text(read_spacetime_vtk_legacy, ngstents_with("4 1 3 4 2", "4 1 3 5 2")); }, 12,
      "point index 5 out of range");
}

TEST(VtkLegacyReaderErrors, NanCoordinate) {
  expect_input_error([] { read_text(read_spacetime_vtk_legacy, ngstents_with("0.141421", "nan")); },
                     7, "NaN is not a coordinate");
}

TEST(VtkLegacyReaderErrors, TruncatedPoints) {
  const std::string text = std::string(kNgstents).substr(0, std::string(kNgstents).find("1 1\n0"));
  expect_input_error([&] { read_text(read_spacetime_vtk_legacy, text); }, 7,
                     "unexpected end of file in POINTS");
}

TEST(VtkLegacyReaderErrors, HugeCountGivesEndOfFileNotAnAllocation) {
  expect_input_error(
      [] { read_text(read_spacetime_vtk_legacy, ngstents_with("POINTS 5", "POINTS 2000000000")); },
      5, "header announces 2000000000 points, but the rest of the file");
}

TEST(VtkLegacyReaderErrors, CellsSizeMismatch) {
  expect_input_error(
      [] { read_text(read_spacetime_vtk_legacy, ngstents_with("CELLS 2 10", "CELLS 2 11")); }, 12,
      "CELLS holds 10 integers, its header says 11");
}

TEST(VtkLegacyReaderErrors, TriangleWithNonZeroThirdCoordinate) {
  expect_input_error(
      [] {
        read_text(read_spacetime_vtk_legacy, R"(# vtk DataFile Version 3.0
t
ASCII
DATASET UNSTRUCTURED_GRID
POINTS 3 float
0 0 0
1 0 0
0 1 0.5
CELLS 1 4
3 0 1 2
CELL_TYPES 1
5
)");
      },
      8, "z = 1/2 must be 0 in a 1D x TIME mesh");
}

const char* kVtu = R"(<?xml version="1.0"?>
<!-- written by hand -->
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">
  <UnstructuredGrid>
    <Piece NumberOfPoints="3" NumberOfCells="1">
      <PointData Scalars="slope">
        <DataArray type="Float64" Name="slope" format="ascii">1 0.5 2</DataArray>
      </PointData>
      <CellData>
        <DataArray type="Int64" Name="tent" format="ascii">
          6
        </DataArray>
        <DataArray type="Int64" Name="level" format="ascii">2</DataArray>
      </CellData>
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">
          0 0 0
          1 0 0
          0.5 0.1 0
        </DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii">0 1 2</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">3</DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">5</DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
)";

TEST(VtuReader, HandWrittenTriangle) {
  const SpaceTimeMeshData mesh = read_text(read_spacetime_vtu, kVtu);
  EXPECT_EQ(mesh.space_dimension, 1);
  EXPECT_EQ(mesh.coordinates, (std::vector<Rational>{q(0), q(0), q(1), q(0), q(1, 2), q(1, 10)}));
  EXPECT_EQ(mesh.vertex_lines, (std::vector<long>{17, 18, 19}));
  EXPECT_EQ(mesh.simplices, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(mesh.simplex_lines, (std::vector<long>{23}));
  EXPECT_EQ(*mesh.slopes, (std::vector<Rational>{q(1), q(1, 2), q(2)}));
  EXPECT_EQ(*mesh.tents, (std::vector<long>{6}));
}

std::string vtu_with(const std::string& original, const std::string& replacement) {
  std::string text = kVtu;
  return text.replace(text.find(original), original.size(), replacement);
}

// Inline binary is read (writer_test round-trips it); its text must be base64.
TEST(VtuReaderErrors, BinaryDataArrayThatIsNotBase64IsRejected) {
  expect_input_error(
      [] {
        read_text(read_spacetime_vtu, vtu_with(R"(NumberOfComponents="3" format="ascii")",
                                               R"(NumberOfComponents="3" format="binary")"));
      },
      16, "binary DataArray");
}

TEST(VtuReaderErrors, CompressedDataIsRejected) {
  expect_input_error(
      [] {
        read_text(read_spacetime_vtu,
                  vtu_with("<VTKFile ", R"(<VTKFile compressor="vtkZLibDataCompressor" )"));
      },
      3, "compressed VTU data is not supported");
}

TEST(VtuReaderErrors, BinaryByteCountMustMatchTheData) {
  // Without header_type the count is a UInt32: "EAAAAA==" says 16 bytes, then 8 follow
  // ("AAAAAAAAAAA=").
  expect_input_error(
      [] {
        read_text(read_spacetime_vtu,
                  vtu_with(R"(Name="slope" format="ascii">1 0.5 2)",
                           R"(Name="slope" format="binary">EAAAAA==AAAAAAAAAAA=)"));
      },
      7, "binary DataArray announces 16 bytes but holds 8");
}

TEST(VtuReaderErrors, AppendedDataIsRejected) {
  expect_input_error(
      [] {
        read_text(
            read_spacetime_vtu,
            vtu_with("</VTKFile>", "<AppendedData encoding=\"raw\">_xx</AppendedData></VTKFile>"));
      },
      29, "appended VTU data is not supported");
}

TEST(VtuReaderErrors, OtherDataSetTypes) {
  expect_input_error(
      [] {
        read_text(read_spacetime_vtu, vtu_with(R"(type="UnstructuredGrid")", R"(type="PolyData")"));
      },
      3, "VTK XML type 'PolyData' is not supported");
}

TEST(VtuReaderErrors, GarbageNumber) {
  expect_input_error([] { read_text(read_spacetime_vtu, vtu_with("0.5 0.1 0", "0.5 x 0")); }, 19,
                     "not a number: 'x'");
}

TEST(VtuReaderErrors, PointCountMismatch) {
  expect_input_error(
      [] {
        read_text(read_spacetime_vtu, vtu_with("NumberOfPoints=\"3\"", "NumberOfPoints=\"4\""));
      },
      20, "Points holds 9 numbers, expected 12");
}

TEST(VtuReaderErrors, TruncatedFile) {
  const std::string text = std::string(kVtu).substr(0, std::string(kVtu).find("</Cells>"));
  expect_input_error([&] { read_text(read_spacetime_vtu, text); }, 26,
                     "unexpected end of file in <Cells>");
}

TEST(VtuReaderErrors, ConnectivityOutOfRange) {
  expect_input_error([] { read_text(read_spacetime_vtu, vtu_with(">0 1 2<", ">0 1 3<")); }, 23,
                     "point index 3 out of range");
}

}  // namespace
}  // namespace tents
