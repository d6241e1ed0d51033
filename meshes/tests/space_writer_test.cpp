// write_space_mesh: what it writes reads back exactly, through the readers of `tents pitch`;
// what a format cannot hold is an InputError and leaves no file.

#include "tents/meshes/space_writer.hpp"

#include <gtest/gtest.h>

#include "tents/meshes/a15.hpp"
#include "tents/meshes/readers.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

SpaceMeshData jittered_block() {
  A15Options options;
  options.cells = {2, 1, 1};
  options.jitter_seed = 3;
  options.scale_exponent = -7;
  return generate_a15(options).data;
}

TEST(SpaceWriter, NativeAndGmshReadBackExactly) {
  const testing::ScratchDir dir;
  const SpaceMeshData mesh = jittered_block();
  for (const char* name : {"block.sm", "block.msh", "BLOCK.SM"}) {
    write_space_mesh(mesh, dir.file(name));
    const SpaceMeshData back = read_space_mesh(dir.file(name));
    EXPECT_EQ(back.dimension, 3) << name;
    EXPECT_EQ(back.coordinates, mesh.coordinates) << name;
    EXPECT_EQ(back.simplices, mesh.simplices) << name;
  }
  EXPECT_EQ(dir.listing().size(), 3u);  // no temporary file left
}

TEST(SpaceWriter, NativeKeepsRationalsTimesAndSlopes) {
  const testing::ScratchDir dir;
  SpaceMeshData mesh;
  mesh.dimension = 1;
  mesh.coordinates = {Rational(0), Rational(1, 3), Rational(1)};
  mesh.simplices = {0, 1, 1, 2};
  mesh.vertex_lines.assign(3, 0);
  mesh.simplex_lines.assign(2, 0);
  mesh.times = std::vector<Rational>{Rational(0), Rational(1, 10), Rational(0)};
  mesh.slopes = std::vector<Rational>{Rational(1), Rational(2), Rational(1, 7)};
  write_space_mesh(mesh, dir.file("line.sm"));
  const SpaceMeshData back = read_space_mesh(dir.file("line.sm"));
  EXPECT_EQ(back.coordinates, mesh.coordinates);
  EXPECT_EQ(back.simplices, mesh.simplices);
  EXPECT_EQ(back.times, mesh.times);
  EXPECT_EQ(back.slopes, mesh.slopes);
  // Gmsh holds neither the third nor the times.
  EXPECT_THROW(write_space_mesh(mesh, dir.file("line.msh")), InputError);
  mesh.times.reset();
  mesh.slopes.reset();
  EXPECT_THROW(write_space_mesh(mesh, dir.file("line.msh")), InputError);
  EXPECT_EQ(dir.listing().size(), 1u);
}

TEST(SpaceWriter, UnknownExtensionAndMissingDirectoryAreInputErrors) {
  const testing::ScratchDir dir;
  const SpaceMeshData mesh = jittered_block();
  EXPECT_THROW(write_space_mesh(mesh, dir.file("block.vtu")), InputError);
  EXPECT_THROW(write_space_mesh(mesh, dir.file("no/such/dir/block.sm")), InputError);
  EXPECT_TRUE(dir.listing().empty());
}

}  // namespace
}  // namespace tents
