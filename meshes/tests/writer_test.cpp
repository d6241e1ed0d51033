#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "tents/meshes/readers.hpp"
#include "tents/meshes/spacetime_writer.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::expect_input_error;
using testing::ScratchDir;

// A small space-time mesh as the pitcher would hand it over.
struct Slab {
  int n;
  std::vector<std::vector<double>> vertices;
  std::vector<double> slopes;
  std::vector<std::vector<long>> simplices;
  std::vector<long> tents;
  std::vector<long> levels;
};

// 1D x TIME: two triangles; 0.1 and 1/3 are not decimals, so the writer must print them
// exactly.
Slab slab_1d() {
  return {1,
          {{0.0, 0.0}, {0.1, 0.0}, {0.05, 1.0 / 3.0}, {0.1, 0.2}},
          {1.0, 0.5, 0.1, 3.0},
          {{0, 1, 2}, {1, 3, 2}},
          {0, 1},
          {0, 1}};
}

// 2D x TIME: two tetrahedra over one triangle.
Slab slab_2d() {
  return {2,
          {{0.0, 0.0, 0.0}, {0.1, 0.0, 0.0}, {0.0, 0.1, 0.0}, {0.0, 0.0, 0.3}, {0.1, 0.1, 0.7}},
          {1.0, 1.0, 0.25, 1e-300, 5e300},
          {{0, 1, 2, 3}, {1, 2, 3, 4}},
          {4, 4},
          {2, 3}};
}

Slab slab_3d() {
  return {3,
          {{0.0, 0.0, 0.0, 0.0},
           {0.1, 0.0, 0.0, 0.0},
           {0.0, 0.1, 0.0, 0.0},
           {0.0, 0.0, 0.1, 0.0},
           {0.0, 0.0, 0.0, 0.3}},
          {1.0, 1.0, 1.0, 1.0, 0.5},
          {{0, 1, 2, 3, 4}},
          {0},
          {0}};
}

// Doubles at the edges of the format: subnormals, the largest, negative zero, and values
// whose shortest decimal is not the double (0.1, 1/3), so every writer must spell them
// exactly.
Slab slab_edges() {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double big = std::numeric_limits<double>::max();
  return {1,
          {{tiny, 0.0},
           {big, -0.0},
           {-0.0, 1.0 / 3.0},
           {0.1, std::numeric_limits<double>::min()},
           {-big, 0x0.fffffffffffffp-1022},
           {-0.1, 1e23}},
          {1.0 / 3.0, 0.1, big, tiny, 1e-300, 3.0},
          {{0, 1, 2}, {3, 4, 5}},
          {0, 1},
          {0, 0}};
}

// "stm", "stm_decimal", "vtu_ascii_hex", ...: the extension, then the options.
struct Variant {
  std::string extension;
  WriterOptions options;
};
Variant variant(const std::string& name) {
  Variant v{"." + name.substr(0, 3), {}};
  if (name.find("decimal") != std::string::npos) v.options.numbers = NumberStyle::decimal;
  if (name.find("hex") != std::string::npos) v.options.numbers = NumberStyle::hex;
  if (name.find("ascii") != std::string::npos) v.options.vtu_encoding = VtuEncoding::ascii;
  return v;
}

// `fresh`: the path does not exist yet, and must not until finish().
void write(const Slab& slab, const std::string& path, bool fresh = true,
           const WriterOptions& options = {}) {
  auto writer = make_spacetime_writer(path, slab.n, options);
  for (std::size_t i = 0; i < slab.vertices.size(); ++i) {
    EXPECT_EQ(writer->add_vertex(slab.vertices[i], slab.slopes[i]), static_cast<long>(i));
  }
  for (std::size_t i = 0; i < slab.simplices.size(); ++i) {
    writer->add_simplex(slab.simplices[i], slab.tents[i], slab.levels[i]);
  }
  if (fresh) {
    EXPECT_FALSE(std::filesystem::exists(path)) << "the output appeared before finish()";
  }
  writer->finish();
  EXPECT_TRUE(std::filesystem::exists(path));
}

// Every coordinate and slope must come back as exactly the double that was written.
void expect_same(const Slab& slab, const SpaceTimeMeshData& mesh) {
  ASSERT_EQ(mesh.space_dimension, slab.n);
  ASSERT_EQ(mesh.vertex_count(), slab.vertices.size());
  const std::size_t per_vertex = static_cast<std::size_t>(slab.n) + 1;
  for (std::size_t i = 0; i < slab.vertices.size(); ++i) {
    for (std::size_t k = 0; k < per_vertex; ++k) {
      EXPECT_EQ(mesh.coordinates[i * per_vertex + k], to_rational(slab.vertices[i][k]))
          << "vertex " << i << " coordinate " << k;
    }
  }
  ASSERT_TRUE(mesh.slopes.has_value());
  for (std::size_t i = 0; i < slab.slopes.size(); ++i) {
    EXPECT_EQ((*mesh.slopes)[i], to_rational(slab.slopes[i])) << "slope " << i;
  }
  std::vector<int> ids;
  for (const auto& simplex : slab.simplices) {
    for (const long id : simplex) ids.push_back(static_cast<int>(id));
  }
  EXPECT_EQ(mesh.simplices, ids);
  ASSERT_TRUE(mesh.tents.has_value());
  EXPECT_EQ(*mesh.tents, slab.tents);
}

class WriterRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(WriterRoundTrip, OneAndTwoDimensionsTimesTime) {
  ScratchDir dir;
  const Variant v = variant(GetParam());
  for (const Slab& slab : {slab_1d(), slab_2d()}) {
    const std::string path = dir.file("slab" + std::to_string(slab.n) + v.extension);
    write(slab, path, true, v.options);
    expect_same(slab, read_spacetime_mesh(path));
  }
  // Only the outputs are left: the temporary parts are gone.
  EXPECT_EQ(dir.listing().size(), 2u);
}

// Every writer and its reader, in every number style, give back edge doubles exactly
// (compared as rationals by expect_same).
TEST_P(WriterRoundTrip, EdgeDoublesAreExact) {
  ScratchDir dir;
  const Variant v = variant(GetParam());
  const std::string path = dir.file("edges" + v.extension);
  write(slab_edges(), path, true, v.options);
  expect_same(slab_edges(), read_spacetime_mesh(path));
}

// Cones a slope alone cannot hold: a wave speed whose slope 1/C is not a double (speed 3),
// one whose slope is (speed 2), and anisotropic metrics next to isotropic vertices. Every
// format must give back slope / speed and the metric exactly, so that certifying the file
// decides on the kernel's cones.
struct VertexCone {
  double slope;
  double speed;
  std::vector<double> metric;  // empty: isotropic
};

TEST_P(WriterRoundTrip, WaveSpeedAndAnisotropicConesAreExact) {
  ScratchDir dir;
  for (const Slab& slab : {slab_1d(), slab_2d()}) {
    const int n = slab.n;
    const std::vector<double> metric =
        n == 1 ? std::vector<double>{0.3} : std::vector<double>{2.0, 0.1, 1.0 / 3.0};
    std::vector<VertexCone> cones;
    for (std::size_t i = 0; i < slab.vertices.size(); ++i) {
      switch (i % 4) {
        case 0:
          cones.push_back({1.0, 3.0, {}});
          break;
        case 1:
          cones.push_back({0.1, 1.0, metric});
          break;
        case 2:
          cones.push_back({1.0, 2.0, {}});
          break;
        default:
          cones.push_back({0.7, 3.0, metric});
      }
    }
    const Variant v = variant(GetParam());
    const std::string path = dir.file("cones" + std::to_string(n) + v.extension);
    auto writer = make_spacetime_writer(path, n, v.options);
    for (std::size_t i = 0; i < slab.vertices.size(); ++i) {
      writer->add_vertex(slab.vertices[i], cones[i].slope, cones[i].speed, cones[i].metric);
    }
    for (std::size_t i = 0; i < slab.simplices.size(); ++i) {
      writer->add_simplex(slab.simplices[i], slab.tents[i], slab.levels[i]);
    }
    writer->finish();
    const SpaceTimeMeshData mesh = read_spacetime_mesh(path);
    ASSERT_TRUE(mesh.slopes.has_value());
    ASSERT_TRUE(mesh.metrics.has_value());
    const auto packed = static_cast<std::size_t>(n * (n + 1) / 2);
    ASSERT_EQ(mesh.metrics->size(), packed * cones.size());
    for (std::size_t i = 0; i < cones.size(); ++i) {
      EXPECT_EQ((*mesh.slopes)[i], to_rational(cones[i].slope) / to_rational(cones[i].speed))
          << path << " vertex " << i;
      for (std::size_t k = 0; k < packed; ++k) {
        const bool diagonal = k == 0 || k == 2 || k == 5;
        const Rational expected =
            cones[i].metric.empty() ? Rational(diagonal ? 1 : 0) : to_rational(cones[i].metric[k]);
        EXPECT_EQ((*mesh.metrics)[i * packed + k], expected) << path << " vertex " << i;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, WriterRoundTrip,
                         ::testing::Values("msh", "msh_hex", "msh_decimal", "vtu", "vtu_ascii",
                                           "vtu_ascii_hex", "stm", "stm_hex", "stm_decimal"),
                         [](const auto& info) { return info.param; });

TEST(Writer, NativeHoldsThreeDimensionsTimesTime) {
  ScratchDir dir;
  const std::string path = dir.file("slab3.stm");
  write(slab_3d(), path);
  expect_same(slab_3d(), read_spacetime_mesh(path));
}

TEST(Writer, CoordinatesAreExactDecimals) {
  ScratchDir dir;
  const std::string path = dir.file("slab.stm");
  write(slab_1d(), path, true, {NumberStyle::decimal, VtuEncoding::ascii});
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("0.1000000000000000055511151231257827021181583404541015625 0\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\n0.5\n"), std::string::npos) << text;  // shortest when exact
}

// The default .stm style: hex floats where the shortest decimal is not the double.
TEST(Writer, NativeDefaultIsHexWhereDecimalsAreNotExact) {
  ScratchDir dir;
  const std::string path = dir.file("slab.stm");
  write(slab_1d(), path);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\n0x1.999999999999ap-4 0\n"), std::string::npos) << text;  // 0.1
  EXPECT_NE(text.find("\n0.5\n"), std::string::npos) << text;  // shortest when exact
  EXPECT_EQ(text.find("0.1000000000000000055511151231257827021181583404541015625"),
            std::string::npos);
}

TEST(Writer, VtuDefaultIsInlineBase64WithUInt64Counts) {
  ScratchDir dir;
  const std::string path = dir.file("slab.vtu");
  write(slab_1d(), path);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(R"(version="1.0" byte_order="LittleEndian" header_type="UInt64")"),
            std::string::npos);
  EXPECT_EQ(text.find(R"(format="ascii")"), std::string::npos);
  // The slopes of slab_1d (1, 0.5, 0.1, 3) after their byte count 32, as Python's
  // base64.b64encode(struct.pack("<Q4d", 32, 1.0, 0.5, 0.1, 3.0)) spells them.
  EXPECT_NE(text.find(R"(Name="slope" format="binary">
IAAAAAAAAAAAAAAAAADwPwAAAAAAAOA/mpmZmZmZuT8AAAAAAAAIQA==
)"),
            std::string::npos)
      << text;
}

TEST(Writer, GmshFileHasLevelsView) {
  ScratchDir dir;
  const std::string path = dir.file("slab.msh");
  write(slab_2d(), path);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("$MeshFormat\n4.1 0 8\n", 0), 0u);
  EXPECT_NE(text.find("\"level\"\n1\n0\n3\n0\n1\n2\n1 2\n2 3\n$EndElementData"), std::string::npos)
      << text;
}

// Slope cones need no more than the slope column: no "speed" or "metric" data.
TEST(Writer, SpeedAndMetricOnlyWhenNeeded) {
  ScratchDir dir;
  for (const char* name : {"slab.msh", "slab.vtu", "slab.stm"}) {
    const std::string path = dir.file(name);
    write(slab_2d(), path);
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.find("speed"), std::string::npos) << name;
    EXPECT_EQ(text.find("metric"), std::string::npos) << name;
  }
}

// An output that is a symbolic link is written through: the file it names gets the mesh
// (whether it existed or not), the link stays a link, and no temporary file is left.
TEST(Writer, WritesThroughASymbolicLink) {
  namespace fs = std::filesystem;
  ScratchDir dir;
  fs::create_directory(dir.file("real"));
  for (const std::string extension : {".msh", ".vtu", ".stm"}) {
    const std::string existing = dir.write("real/old" + extension, "previous content\n");
    fs::create_symlink("real/old" + extension, dir.file("link" + extension));
    write(slab_1d(), dir.file("link" + extension), false);
    EXPECT_TRUE(fs::is_symlink(dir.file("link" + extension))) << extension;
    expect_same(slab_1d(), read_spacetime_mesh(existing));
    // A dangling link, through a second link: the chain is followed to its end.
    fs::create_symlink("real/new" + extension, dir.file("dangling" + extension));
    fs::create_symlink("dangling" + extension, dir.file("chain" + extension));
    write(slab_2d(), dir.file("chain" + extension));
    EXPECT_TRUE(fs::is_symlink(dir.file("chain" + extension))) << extension;
    EXPECT_TRUE(fs::is_symlink(dir.file("dangling" + extension))) << extension;
    expect_same(slab_2d(), read_spacetime_mesh(dir.file("real/new" + extension)));
  }
  EXPECT_EQ(dir.listing().size(), 10u);  // real/ and three links per format
  std::size_t real_files = 0;
  for (const auto& entry : fs::directory_iterator(dir.file("real"))) {
    EXPECT_EQ(entry.path().string().find("tents-tmp"), std::string::npos) << entry.path();
    ++real_files;
  }
  EXPECT_EQ(real_files, 6u);
}

TEST(Writer, SymbolicLinkLoopIsAnInputError) {
  namespace fs = std::filesystem;
  ScratchDir dir;
  fs::create_symlink("b.stm", dir.file("a.stm"));
  fs::create_symlink("a.stm", dir.file("b.stm"));
  expect_input_error([&] { make_spacetime_writer(dir.file("a.stm"), 1); }, 0,
                     "too many levels of symbolic links");
}

TEST(Writer, AbortLeavesNothing) {
  ScratchDir dir;
  for (const char* name : {"a.msh", "a.vtu", "a.stm"}) {
    const std::string path = dir.file(name);
    auto writer = make_spacetime_writer(path, 1);
    writer->add_vertex(std::vector<double>{0.0, 0.0}, 1.0);
    writer->abort();
    EXPECT_FALSE(std::filesystem::exists(path));
  }
  EXPECT_TRUE(dir.listing().empty());
}

TEST(Writer, DestructorWithoutFinishLeavesNothingAndKeepsAnOldOutput) {
  ScratchDir dir;
  const std::string path = dir.write("old.stm", "previous content\n");
  {
    auto writer = make_spacetime_writer(path, 1);
    writer->add_vertex(std::vector<double>{0.0, 0.0}, 1.0);
  }
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"old.stm"});
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "previous content");
}

TEST(Writer, EmptyMeshIsReadableAsAnEmptyFile) {
  ScratchDir dir;
  const std::string path = dir.file("empty.stm");
  make_spacetime_writer(path, 2)->finish();
  const SpaceTimeMeshData mesh = read_spacetime_mesh(path);
  EXPECT_EQ(mesh.vertex_count(), 0u);
  EXPECT_EQ(mesh.simplex_count(), 0u);
}

TEST(WriterErrors, FormatsThatCannotHoldTheDimension) {
  expect_input_error([] { make_spacetime_writer("out.msh", 3); }, 0,
                     "format .msh holds at most 2D x TIME; use .stm");
  expect_input_error([] { make_spacetime_writer("out.vtu", 3); }, 0,
                     "format .vtu holds at most 2D x TIME; use .stm");
  expect_input_error([] { make_spacetime_writer("out.stm", 4); }, 0,
                     "space dimension must be 1, 2 or 3");
}

TEST(WriterErrors, UnknownExtension) {
  expect_input_error([] { make_spacetime_writer("out.vtk", 2); }, 0,
                     "unknown space-time mesh format '.vtk' (expected .msh, .vtu, .stm)");
}

TEST(WriterErrors, DirectoryThatDoesNotExist) {
  ScratchDir dir;
  expect_input_error([&] { make_spacetime_writer(dir.file("no/such/dir/out.stm"), 1); }, 0,
                     "cannot create the temporary file");
}

TEST(WriterErrors, MisuseIsAProgrammingError) {
  ScratchDir dir;
  auto writer = make_spacetime_writer(dir.file("x.stm"), 1);
  EXPECT_THROW(writer->add_vertex(std::vector<double>{0.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(writer->add_vertex(std::vector<double>{0.0, NAN}, 1.0), std::invalid_argument);
  writer->add_vertex(std::vector<double>{0.0, 0.0}, 1.0);
  EXPECT_THROW(writer->add_simplex(std::vector<long>{0, 0, 1}, 0, 0), std::invalid_argument);
  writer->finish();
  EXPECT_THROW(writer->finish(), std::logic_error);
}

}  // namespace
}  // namespace tents
