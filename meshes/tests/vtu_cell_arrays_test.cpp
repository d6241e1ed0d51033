// Issue 16: the .vtu writer's cell data for ParaView (tent, level, group, slope_ratio), and
// the reader, which takes the files back unchanged and skips the arrays it does not know.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tents/meshes/readers.hpp"
#include "tents/meshes/spacetime_writer.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::ScratchDir;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The text of the ASCII array `name`, its values blank-separated.
std::string ascii_array(const std::string& text, const std::string& name) {
  const std::size_t at = text.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return "<missing>";
  const std::size_t begin = text.find('>', at) + 1;
  std::string values = text.substr(begin, text.find("</DataArray>", begin) - begin);
  for (char& c : values) c = c == '\n' ? ' ' : c;
  while (!values.empty() && values.back() == ' ') values.pop_back();
  while (!values.empty() && values.front() == ' ') values.erase(0, 1);
  return values;
}

// Two 1D x TIME triangles over [0, 1]: a tent pole (vertical edge 1-3) and front edges of
// time gradient 1/2 and 1/4 at slope 1 and 1/2.
void write_two_triangles(const std::string& path, VtuEncoding encoding) {
  WriterOptions options;
  options.vtu_encoding = encoding;
  auto writer = make_spacetime_writer(path, 1, options);
  writer->add_vertex(std::vector<double>{0.0, 0.0}, 1.0);
  writer->add_vertex(std::vector<double>{1.0, 0.0}, 1.0);
  writer->add_vertex(std::vector<double>{2.0, 0.0}, 0.5);
  writer->add_vertex(std::vector<double>{1.0, 0.5}, 1.0);
  writer->add_simplex(std::vector<long>{0, 1, 3}, 0, 0, 7);
  writer->add_simplex(std::vector<long>{1, 2, 3}, 0, 0, 7);
  writer->finish();
}

TEST(VtuCellArrays, TentLevelGroupAndSlopeRatioAsCellData) {
  ScratchDir dir;
  const std::string path = dir.file("two.vtu");
  write_two_triangles(path, VtuEncoding::ascii);
  const std::string text = slurp(path);
  EXPECT_EQ(ascii_array(text, "tent"), "0 0");
  EXPECT_EQ(ascii_array(text, "level"), "0 0");
  EXPECT_EQ(ascii_array(text, "group"), "7 7");
  // Left: faces 0-1 (flat, 0) and 0-3 (gradient 1/2 at slopes 1 and 1); the pole 1-3 is
  // vertical and left out. Right: 2-3 has gradient 1/2 at slope 1/2 (ratio 1) and 1.
  EXPECT_EQ(ascii_array(text, "slope_ratio"), "0.5 1");
  EXPECT_NE(text.find("<DataArray type=\"Float64\" Name=\"slope_ratio\""), std::string::npos);
}

TEST(VtuCellArrays, ThreeArgumentSimplexHasItsTentAsGroup) {
  ScratchDir dir;
  const std::string path = dir.file("g.vtu");
  WriterOptions options;
  options.vtu_encoding = VtuEncoding::ascii;
  auto writer = make_spacetime_writer(path, 1, options);
  writer->add_vertex(std::vector<double>{0.0, 0.0}, 1.0);
  writer->add_vertex(std::vector<double>{1.0, 0.0}, 1.0);
  writer->add_vertex(std::vector<double>{0.0, 0.5}, 1.0);
  writer->add_simplex(std::vector<long>{0, 1, 2}, 5, 2);
  writer->finish();
  EXPECT_EQ(ascii_array(slurp(path), "group"), "5");
}

TEST(VtuCellArrays, ReadBackUnchangedInBothEncodings) {
  ScratchDir dir;
  for (const VtuEncoding encoding : {VtuEncoding::ascii, VtuEncoding::base64}) {
    const std::string path = dir.file(encoding == VtuEncoding::ascii ? "a.vtu" : "b.vtu");
    write_two_triangles(path, encoding);
    const SpaceTimeMeshData mesh = read_spacetime_mesh(path);
    EXPECT_EQ(mesh.vertex_count(), 4u);
    EXPECT_EQ(mesh.simplices, (std::vector<int>{0, 1, 3, 1, 2, 3}));
    ASSERT_TRUE(mesh.tents.has_value());
    EXPECT_EQ(*mesh.tents, (std::vector<long>{0, 0}));
    ASSERT_TRUE(mesh.slopes.has_value());
    EXPECT_EQ((*mesh.slopes)[2], Rational(1, 2));
  }
}

// ParaView adds arrays of its own (vtkOriginalCellIds, normals, ...): skipped, in either
// format, in CellData and PointData.
TEST(VtuCellArrays, ReaderSkipsArraysItDoesNotKnow) {
  ScratchDir dir;
  const std::string path = dir.file("plain.vtu");
  write_two_triangles(path, VtuEncoding::ascii);
  std::string text = slurp(path);
  const std::string extra_cells =
      "<DataArray type=\"Float32\" Name=\"vtkOriginalCellIds\" format=\"ascii\">\n1.5 2.5\n"
      "</DataArray>\n<DataArray type=\"Int64\" Name=\"other\" format=\"binary\">"
      "EAAAAAAAAAABAAAAAAAAAAIAAAAAAAAA\n</DataArray>\n";
  const std::string extra_points =
      "<DataArray type=\"Float64\" Name=\"Normals\" NumberOfComponents=\"3\" "
      "format=\"ascii\">\n1 2 3 4 5 6 7 8 9 10 11 12\n</DataArray>\n";
  text.insert(text.find("<CellData Scalars=\"tent\">\n") + 26, extra_cells);
  text.insert(text.find("<PointData Scalars=\"slope\">\n") + 28, extra_points);
  const std::string edited = dir.write("edited.vtu", text);
  const SpaceTimeMeshData original = read_spacetime_mesh(path);
  const SpaceTimeMeshData mesh = read_spacetime_mesh(edited);
  EXPECT_EQ(mesh.coordinates, original.coordinates);
  EXPECT_EQ(mesh.simplices, original.simplices);
  EXPECT_EQ(mesh.tents, original.tents);
  EXPECT_EQ(mesh.slopes, original.slopes);
}

}  // namespace
}  // namespace tents
