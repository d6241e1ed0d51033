#pragma once
// Acute tetrahedral meshes of boxes from the A15 lattice: per unit cell the 8 points of
// a15_points(), whose Delaunay triangulation has 46 tetrahedra per cell, every one acute
// (largest dihedral angle about 78.5 degrees). The triangulation is unique (no five points
// cospherical), so it is periodic: a15_template() lists the 46 tetrahedra of one cell, each
// corner a point of the cell lattice given by its index in the cell and a cell offset. It
// was derived once with CGAL (scripts/a15_template.cpp) and is checked by the tests (every
// tetrahedron acute exactly, the volumes summing to one cell, and, where CGAL is installed,
// equality with CGAL's Delaunay triangulation).
//
// A block of NX x NY x NZ cells is the union of every template tetrahedron of every cell of
// the block: a jagged box (corners poke out of the box by up to one cell and the box's faces
// are not flat) whose volume is exactly NX * NY * NZ cells, every element a translate of a
// template tetrahedron and so acute. Every coordinate is dyadic, so exact as a double.

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "tents/mesh/mesh_data.hpp"

namespace tents {

struct A15Corner {
  int point = 0;              // index into a15_points()
  std::array<int, 3> cell{};  // cell offset from the tetrahedron's cell
};
using A15Tetrahedron = std::array<A15Corner, 4>;  // positively oriented

// The 8 points of a unit cell, in [0, 1)^3.
std::span<const std::array<double, 3>> a15_points();
// The 46 tetrahedra of a cell (their centroids lie in the cell).
std::span<const A15Tetrahedron> a15_template();

struct A15Options {
  std::array<int, 3> cells{1, 1, 1};  // NX, NY, NZ >= 1
  // Coordinates times 2^scale_exponent (the cell's edge length), |scale_exponent| <= 900.
  int scale_exponent = 0;
  // Moves interior vertices, one at a time in vertex order, by k * 2^-10 cell edges per
  // coordinate with k drawn uniformly from [-jitter_steps, jitter_steps] (a fixed generator
  // seeded with *jitter_seed: the same seed gives the same mesh everywhere); a move is kept
  // only if every tetrahedron of the vertex's star stays positively oriented and acute,
  // decided exactly. Boundary vertices stay, so the domain stays the same jagged box.
  std::optional<std::uint64_t> jitter_seed;
  int jitter_steps = 16;  // 0..256
};

struct A15Mesh {
  SpaceMeshData data;          // dimension 3, positively oriented tetrahedra, no source lines
  long jittered_vertices = 0;  // moves kept
  long rejected_moves = 0;     // moves undone (a tetrahedron would have lost acuteness)
  long interior_vertices = 0;
};

// Limits on the block: each count 1..kA15MaxCellsPerSide and their product at most
// kA15MaxCells (2^17 cells: 6 million tetrahedra, about a million vertices, some hundreds of
// megabytes). Throws tents::InputError (file "a15", line 0) for options out of range.
inline constexpr int kA15MaxCellsPerSide = 1000;
inline constexpr long kA15MaxCells = 1L << 17;
A15Mesh generate_a15(const A15Options& options);

}  // namespace tents
