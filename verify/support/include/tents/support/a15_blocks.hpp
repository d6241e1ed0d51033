#pragma once
// A15 blocks (tents/meshes/a15.hpp) as test meshes: acute tetrahedral meshes of boxes of
// 46 tetrahedra per cell, optionally jittered where every tetrahedron stays acute. They
// live in the library tents_support_a15, which links the meshes layer: tents_support itself
// links the kernel only (the kernel-only build has it, and the certifier never needs it).

#include <cstdint>

#include "tents/mesh/mesh_data.hpp"
#include "tents/support/scenario.hpp"

namespace tents::support {

// nx x ny x nz cells of edge 1, with (2nx+1)(2ny+1)(2nz+1) vertices; jitter_steps > 0
// moves interior vertices by up to jitter_steps * 2^-10 cell edges per coordinate (seeded),
// keeping each move only where every tetrahedron of its star stays acute (exact).
SpaceMeshData a15_block(int nx, int ny, int nz, int jitter_steps = 0, std::uint32_t seed = 0);

// The same as a property-test case, coordinates times 2^scale_exponent. Counts are clamped
// to 1..8 and the jitter to 0..256.
MeshCase a15_case(int nx, int ny, int nz, int jitter_steps, std::uint32_t seed, int scale_exponent);

}  // namespace tents::support
