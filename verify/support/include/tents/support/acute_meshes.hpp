#pragma once
// Deterministic acute space meshes for tests and benchmarks (the randomized generators of
// the property tests build on these).

#include <vector>

#include "tents/mesh/mesh_data.hpp"

namespace tents::support {

// Reader-like data from double coordinates (exact) and 0-based simplices.
SpaceMeshData mesh_data(int dimension, const std::vector<double>& coordinates,
                        const std::vector<int>& simplices);

// `cells` segments on [0, length], uniform.
SpaceMeshData interval(int cells, double length = 1.0);

// A parallelogram patch of the equilateral lattice, nx by ny rhombi of side h, each cut into
// two equilateral triangles: every angle is 60 degrees.
SpaceMeshData equilateral_patch(int nx, int ny, double h = 1.0);

// A closed fan of `count` thin acute triangles around vertex id[0] on the unit circle, with
// vertex ids and simplex order shuffled by `seed` (the order that made a quadratic-per-star
// check cubic).
SpaceMeshData shuffled_fan(int count, unsigned seed);

// The 20 tetrahedra joining the centre of a regular icosahedron to its faces (all acute).
SpaceMeshData icosahedral_star();

}  // namespace tents::support
