#include "tents/support/a15_blocks.hpp"

#include <algorithm>
#include <string>

#include "tents/meshes/a15.hpp"

namespace tents::support {
namespace {

A15Mesh block(int nx, int ny, int nz, int jitter_steps, std::uint32_t seed, int scale_exponent) {
  A15Options options;
  options.cells = {std::clamp(nx, 1, 8), std::clamp(ny, 1, 8), std::clamp(nz, 1, 8)};
  options.scale_exponent = scale_exponent;
  options.jitter_steps = std::clamp(jitter_steps, 0, 256);
  if (options.jitter_steps > 0) options.jitter_seed = seed;
  return generate_a15(options);
}

}  // namespace

SpaceMeshData a15_block(int nx, int ny, int nz, int jitter_steps, std::uint32_t seed) {
  return block(nx, ny, nz, jitter_steps, seed, 0).data;
}

MeshCase a15_case(int nx, int ny, int nz, int jitter_steps, std::uint32_t seed,
                  int scale_exponent) {
  A15Mesh mesh = block(nx, ny, nz, jitter_steps, seed, scale_exponent);
  MeshCase c;
  c.data = std::move(mesh.data);
  c.dimension = 3;
  c.scale_exponent = scale_exponent;
  c.jittered = mesh.jittered_vertices > 0;
  c.family = "3D A15 block " + std::to_string(std::clamp(nx, 1, 8)) + "x" +
             std::to_string(std::clamp(ny, 1, 8)) + "x" + std::to_string(std::clamp(nz, 1, 8)) +
             (c.jittered ? " jittered" : "");
  return c;
}

}  // namespace tents::support
