// Bounded input cost (issue 17, item 5): a header's count is checked against the bytes the
// file has left before anything is reserved or read for it, in every reader, so that a
// lying header is refused on its own line in milliseconds with no memory. PLY headers are
// read here before OpenMesh, which would otherwise reserve for the count (10^18 vertices
// grew past 7 GB; 10^9 gave "out of memory" without a line).

#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <string>

#include "tents/meshes/readers.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::expect_input_error;
using testing::read_text;
using testing::ScratchDir;

// The counts of the issue: 10^18, 2^32 + 4 (wraps to 4 in 32 bits) and 10^9.
const char* const kCounts[] = {"1000000000000000000", "4294967300", "1000000000"};

// Refused at `line`, naming the count, well within a second.
void expect_refused(const std::function<void()>& call, long line, const std::string& count,
                    const std::string& what) {
  const auto start = std::chrono::steady_clock::now();
  expect_input_error(call, line, "header announces " + count + " " + what + ", but the rest");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 5.0) << count << " " << what;
}

std::string ply(const std::string& format, const std::string& vertices, const std::string& faces,
                const std::string& data) {
  return "ply\nformat " + format + " 1.0\nelement vertex " + vertices +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + faces +
         "\nproperty list uchar int vertex_indices\nend_header\n" + data;
}

const std::string kTriangleData = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

TEST(BoundedInput, PlyAsciiVertexAndFaceCounts) {
  ScratchDir dir;
  for (const std::string count : kCounts) {
    const auto vertices = dir.write("v.ply", ply("ascii", count, "1", kTriangleData));
    expect_refused([&] { read_space_mesh(vertices); }, 3, count, "vertices");
    const auto faces = dir.write("f.ply", ply("ascii", "3", count, kTriangleData));
    expect_refused([&] { read_space_mesh(faces); }, 7, count, "faces");
  }
}

TEST(BoundedInput, PlyBinaryCountsUseTheElementSizes) {
  ScratchDir dir;
  // Three float vertices (36 bytes) and one face (a uchar count and three ints: 13 bytes).
  const std::string data(36 + 13, '\0');
  for (const std::string count : kCounts) {
    const auto vertices = dir.write("v.ply", ply("binary_little_endian", count, "1", data));
    expect_refused([&] { read_space_mesh(vertices); }, 3, count, "vertices");
    const auto faces = dir.write("f.ply", ply("binary_big_endian", "3", count, data));
    expect_refused([&] { read_space_mesh(faces); }, 7, count, "faces");
  }
  // 5 vertices of 12 bytes do not fit in 49 bytes.
  const auto tight = dir.write("t.ply", ply("binary_little_endian", "5", "1", data));
  expect_input_error([&] { read_space_mesh(tight); }, 3,
                     "header announces 5 vertices, but the rest of the file (49 bytes) holds at "
                     "most 4 (at least 12 bytes each)");
}

// OpenMesh reserves for a list's count before reading its items: a count the rest of the
// file cannot hold is refused first (it took 27 s and ended "out of memory").
TEST(BoundedInput, PlyListCountsBeyondTheFile) {
  ScratchDir dir;
  std::string header = ply("ascii", "3", "1", "");
  header.replace(header.find("list uchar int"), 14, "list int int");
  expect_input_error(
      [&] {
        read_space_mesh(dir.write("a.ply", header + "0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n"));
      },
      13, "face 0: a list of 2000000000 items, but the rest of the file (6 bytes) holds at most 3");
  std::string binary = header;
  binary.replace(binary.find("ascii"), 5, "binary_little_endian");
  std::string data(36, '\0');
  data += std::string("\x00\x94\x35\x77", 4);  // 2000000000, little-endian
  data += std::string(12, '\0');
  expect_input_error([&] { read_space_mesh(dir.write("b.ply", binary + data)); }, 7,
                     "face 0: a list of 2000000000 items, but the rest of the file (12 bytes) "
                     "holds at most 3");
  std::string big = binary;
  big.replace(big.find("binary_little_endian"), 20, "binary_big_endian");
  std::string negative(36, '\0');
  negative += std::string("\xff\xff\xff\xfd", 4);  // -3
  negative += std::string(12, '\0');
  expect_input_error([&] { read_space_mesh(dir.write("c.ply", big + negative)); }, 7,
                     "face 0: a list of negative length");
}

TEST(BoundedInput, PlyHeaderErrorsNameTheirLine) {
  ScratchDir dir;
  expect_input_error([&] { read_space_mesh(dir.write("a.ply", "ply\nformat ascii 1.0\n")); }, 2,
                     "unexpected end of file in the PLY header");
  expect_input_error(
      [&] {
        read_space_mesh(dir.write(
            "b.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n"));
      },
      4, "unknown PLY property type");
  expect_input_error(
      [&] {
        read_space_mesh(
            dir.write("c.ply", "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n0\n0\n0\n"));
      },
      3, "element 'vertex' has no properties");
  expect_input_error(
      [&] { read_space_mesh(dir.write("d.ply", ply("ascii", "3", "0", "0 0 0\n1 0 0\n0 1 0\n"))); },
      7, "the mesh has no faces");
}

TEST(BoundedInput, NativeCounts) {
  for (const std::string count : kCounts) {
    expect_refused(
        [&] {
          read_text(read_space_native, "tents-space 1\ndimension 2\nvertices " + count +
                                           "\n0 0\n1 0\n0 1\nsimplices 1\n0 1 2\n");
        },
        3, count, "vertices");
    expect_refused(
        [&] {
          read_text(read_space_native,
                    "tents-space 1\ndimension 2\nvertices 3\n0 0\n1 0\n0 "
                    "1\nsimplices " +
                        count + "\n0 1 2\n");
        },
        7, count, "simplices");
    expect_refused(
        [&] {
          read_text(read_spacetime_native,
                    "tents-spacetime 1\ndimension 1\nvertices " + count + "\n0 0\n1 0\n0 1\n");
        },
        3, count, "vertices");
  }
}

TEST(BoundedInput, ExactlyFullFilesStillRead) {
  // The smallest lines there are, and no newline at the end: the bound is not too tight.
  const SpaceMeshData mesh = read_text(
      read_space_native, "tents-space 1\ndimension 1\nvertices 2\n0\n1\nsimplices 1\n0 1");
  EXPECT_EQ(mesh.vertex_count(), 2u);
  EXPECT_EQ(mesh.simplex_count(), 1u);
  const SpaceMeshData off = read_text(read_space_off, "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2");
  EXPECT_EQ(off.simplex_count(), 1u);
}

TEST(BoundedInput, GmshCounts) {
  for (const std::string count : kCounts) {
    const std::string head = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
    expect_refused(
        [&] { read_text(read_space_gmsh, head + "$Nodes\n" + count + "\n1 0 0 0\n$EndNodes\n"); },
        5, count, "nodes");
    expect_refused(
        [&] {
          read_text(read_space_gmsh, head + "$Nodes\n2\n1 0 0 0\n2 1 0 0\n$EndNodes\n$Elements\n" +
                                         count + "\n1 1 0 1 2\n$EndElements\n");
        },
        10, count, "elements");
    const std::string head41 = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
    expect_refused(
        [&] {
          read_text(read_space_gmsh, head41 + "$Nodes\n1 " + count +
                                         " 1 2\n1 1 0 2\n1\n2\n0 0 0\n1 0 0\n$EndNodes\n");
        },
        5, count, "nodes");
    expect_refused(
        [&] {
          read_text(read_space_gmsh, head41 + "$Nodes\n" + count + " 2 1 2\n1 1 0 2\n$EndNodes\n");
        },
        5, count, "node blocks");
  }
}

TEST(BoundedInput, OffCounts) {
  for (const std::string count : kCounts) {
    expect_refused([&] { read_text(read_space_off, "OFF\n" + count + " 1 0\n" + kTriangleData); },
                   2, count, "vertices");
    expect_refused([&] { read_text(read_space_off, "OFF\n3 " + count + " 0\n" + kTriangleData); },
                   2, count, "faces");
  }
}

TEST(BoundedInput, VtkLegacyCounts) {
  const std::string head = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  const std::string points = "POINTS 3 float\n0 0 0 1 0 0 0 1 0\n";
  for (const std::string count : kCounts) {
    expect_refused(
        [&] { read_text(read_spacetime_vtk_legacy, head + "POINTS " + count + " float\n0 0 0\n"); },
        5, count, "points");
    expect_refused(
        [&] {
          read_text(read_spacetime_vtk_legacy, head + points + "CELLS 1 " + count + "\n3 0 1 2\n");
        },
        7, count, "cell integers");
    expect_refused(
        [&] {
          read_text(read_spacetime_vtk_legacy,
                    head + points + "CELLS 1 4\n3 0 1 2\nCELL_TYPES " + count + "\n5\n");
        },
        9, count, "cell types");
  }
  // Values on the rest of the keyword's line count as left: one line holds it all.
  const SpaceTimeMeshData mesh =
      read_text(read_spacetime_vtk_legacy,
                head + "POINTS 3 float 0 0 0 1 0 0 0 1 0 CELLS 1 4 3 0 1 2 CELL_TYPES 1 5");
  EXPECT_EQ(mesh.simplex_count(), 1u);
}

TEST(BoundedInput, VtuCounts) {
  for (const std::string count : kCounts) {
    for (const std::string attribute : {"NumberOfPoints", "NumberOfCells"}) {
      const std::string other = attribute == "NumberOfPoints" ? "NumberOfCells" : "NumberOfPoints";
      expect_refused(
          [&] {
            read_text(read_spacetime_vtu,
                      "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n<Piece " +
                          attribute + "=\"" + count + "\" " + other +
                          "=\"1\">\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
          },
          3, count,
          attribute == "NumberOfPoints" ? "points (NumberOfPoints)" : "cells (NumberOfCells)");
    }
  }
}

TEST(BoundedInput, SlopeFileShorterThanTheMeshIsReportedWhereItEnds) {
  // The count comes from the mesh: nothing is reserved beyond what the file's bytes hold.
  for (const std::size_t count :
       {std::size_t{1000000000000000000}, std::size_t{4294967300}, std::size_t{1000000000}}) {
    expect_input_error(
        [&] {
          std::istringstream in("1\n2\n");
          read_slope_stream(in, "test-input", count);
        },
        2, "slope file has 2 values, the mesh has " + std::to_string(count) + " vertices");
  }
}

TEST(BoundedInput, EmptyFilesNameLineOne) {
  expect_input_error([] { read_text(read_space_native, ""); }, 1, "the file is empty");
  expect_input_error([] { read_text(read_space_gmsh, ""); }, 1, "the file is empty");
  expect_input_error([] { read_text(read_space_off, ""); }, 1, "the file is empty");
  expect_input_error([] { read_text(read_space_obj, ""); }, 1, "the file is empty");
  expect_input_error([] { read_text(read_spacetime_vtk_legacy, ""); }, 1, "the file is empty");
  ScratchDir dir;
  expect_input_error([&] { read_space_mesh(dir.write("e.ply", "")); }, 1, "the file is empty");
}

TEST(BoundedInput, SpaceMeshesWithoutSimplicesNameTheirLine) {
  expect_input_error(
      [] {
        read_text(read_space_native, "tents-space 1\ndimension 1\nvertices 1\n0\nsimplices 0\n");
      },
      5, "the mesh has no simplices");
  expect_input_error([] { read_text(read_space_obj, "v 0 0 0\nv 1 0 0\n"); }, 2,
                     "the mesh has no faces");
  expect_input_error(
      [] {
        read_text(read_space_gmsh,
                  "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n"
                  "1\n1 15 0 1\n$EndElements\n");
      },
      8, "no line, triangle or tetrahedron elements");
}

}  // namespace
}  // namespace tents
