#include <gtest/gtest.h>

#include "tents/meshes/readers.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::expect_input_error;
using testing::q;
using testing::ScratchDir;

std::vector<Rational> read_slopes(const std::string& text, std::size_t count) {
  std::istringstream in(text);
  return read_slope_stream(in, "slopes.txt", count);
}

TEST(SlopeFile, OneNumberPerLineWithComments) {
  EXPECT_EQ(read_slopes("# slopes\n1\n\n0.5\n2/3\n", 3),
            (std::vector<Rational>{q(1), q(1, 2), q(2, 3)}));
}

TEST(SlopeFileErrors, SlopeMustBePositive) {
  expect_input_error([] { read_slopes("1\n0\n1\n", 3); }, 2, "slope must be positive");
  expect_input_error([] { read_slopes("1\n-1/2\n1\n", 3); }, 2, "slope must be positive");
}

TEST(SlopeFileErrors, WrongCount) {
  expect_input_error([] { read_slopes("1\n1\n1\n1\n1\n", 7); }, 5,
                     "slope file has 5 values, the mesh has 7 vertices");
  expect_input_error([] { read_slopes("1\n1\n1\n", 2); }, 3,
                     "slope file has more than 2 values, the mesh has 2 vertices");
}

TEST(SlopeFileErrors, GarbageAndTwoNumbersOnALine) {
  expect_input_error([] { read_slopes("1\nfast\n", 2); }, 2, "not a number: 'fast'");
  expect_input_error([] { read_slopes("1 2\n", 2); }, 1, "expected one slope per line");
  expect_input_error([] { read_slopes("inf\n", 1); }, 1, "infinity is not a slope");
}

TEST(SlopeFileErrors, MissingFile) {
  ScratchDir dir;
  expect_input_error([&] { read_slope_file(dir.file("none.txt"), 1); }, 0, "cannot open file");
}

TEST(ReadMesh, DispatchByExtensionIgnoringCase) {
  ScratchDir dir;
  const std::string path = dir.write("line.SM",
                                     "tents-space 1\ndimension 1\nvertices 2\n0\n1\n"
                                     "simplices 1\n0 1\n");
  const SpaceMeshData mesh = read_space_mesh(path);
  EXPECT_EQ(mesh.file, path);
  EXPECT_EQ(mesh.dimension, 1);
  const std::string spacetime =
      dir.write("slab.Stm",
                "tents-spacetime 1\ndimension 1\nvertices 3\n0 0\n1 0\n0 1\nsimplices 1\n0 1 2\n");
  EXPECT_EQ(read_spacetime_mesh(spacetime).space_dimension, 1);
}

TEST(ReadMeshErrors, UnknownExtension) {
  expect_input_error([] { read_space_mesh("mesh.xyz"); }, 0,
                     "unknown mesh format '.xyz' (expected .msh, .sm, .off, .obj, .ply)");
  expect_input_error([] { read_spacetime_mesh("mesh.sm"); }, 0,
                     "unknown mesh format '.sm' (expected .msh, .vtk, .vtu, .stm)");
}

TEST(ReadMeshErrors, CannotOpenFile) {
  ScratchDir dir;
  for (const char* name : {"missing.msh", "missing.sm", "missing.off", "missing.ply"}) {
    expect_input_error([&] { read_space_mesh(dir.file(name)); }, 0, "cannot open file");
  }
  expect_input_error([&] { read_spacetime_mesh(dir.file("missing.vtu")); }, 0, "cannot open file");
}

TEST(ReadMeshErrors, ErrorsNameThePath) {
  ScratchDir dir;
  const std::string path = dir.write("bad.sm", "tents-space 1\ndimension 7\n");
  try {
    read_space_mesh(path);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_EQ(error.located(), path + ":2: dimension must be 1, 2 or 3, not 7");
  }
}

// Every prefix of a valid file, and each prefix with a byte garbled, gives a mesh or an
// InputError: never a crash, a hang or another exception.
template <typename Reader>
void expect_only_input_errors(Reader reader, const std::string& valid) {
  for (std::size_t length = 0; length <= valid.size(); ++length) {
    for (const char garbage : {'\xff', '-', '9', '\n', '$', '<'}) {
      std::string text = valid.substr(0, length);
      if (length > 0) text[(length * 7) % length] = garbage;
      std::istringstream in(text);
      try {
        reader(in, "fuzz");
      } catch (const InputError&) {
      }
    }
  }
}

TEST(ReadMeshErrors, TruncatedAndGarbledFilesNeverCrash) {
  expect_only_input_errors(read_space_gmsh, R"($MeshFormat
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
0 1 0
$EndNodes
$Elements
1 1 1 1
2 1 2 1
1 1 2 3
$EndElements
$NodeData
1
"slope"
1
0
3
0
1
3
1 1
2 1
3 1
$EndNodeData
)");
  expect_only_input_errors(read_spacetime_native, R"(tents-spacetime 1
dimension 1
vertices 3
0 0
1 0
0 1
simplices 1
0 1 2
slopes 3
1
1
1
tents 1
0
)");
  expect_only_input_errors(read_spacetime_vtk_legacy, R"(# vtk DataFile Version 3.0
t
ASCII
DATASET UNSTRUCTURED_GRID
POINTS 3 float
0 0 0 1 0 0 0 1 0
CELLS 1 4
3 0 1 2
CELL_TYPES 1
5
CELL_DATA 1
SCALARS tent int 1
LOOKUP_TABLE default
0
)");
  expect_only_input_errors(read_spacetime_vtu, R"(<VTKFile type="UnstructuredGrid">
<UnstructuredGrid><Piece NumberOfPoints="3" NumberOfCells="1">
<Points><DataArray NumberOfComponents="3" format="ascii">0 0 0 1 0 0 0 1 0</DataArray></Points>
<Cells><DataArray Name="connectivity">0 1 2</DataArray><DataArray Name="offsets">3</DataArray>
<DataArray Name="types">5</DataArray></Cells>
</Piece></UnstructuredGrid></VTKFile>
)");
  expect_only_input_errors(read_space_off, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_only_input_errors(read_space_obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -1\n");
}

}  // namespace
}  // namespace tents
