#pragma once
// The checks SpaceMesh::build runs, one named function each, in the order build calls them.
// Each throws tents::InputError naming the file, the line of the offending vertex or simplex
// and the simplices involved. Later checks rely on what earlier ones established (stated on
// each), so the order is part of their contract.

#include <vector>

#include "tents/mesh/space_mesh.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents::mesh_validation {

// The points of simplex s, in its stored order.
template <int Dim>
SimplexPoints<Dim, double> simplex_points(const SpaceMesh& mesh, int s) {
  SimplexPoints<Dim, double> p{};
  const auto ids = mesh.simplex(s);
  for (int i = 0; i <= Dim; ++i) {
    const auto x = mesh.point(ids[i]);
    for (int j = 0; j < Dim; ++j) p[i][j] = x[j];
  }
  return p;
}

// No degenerate simplex (zero length, area or volume). Returns the negatively oriented
// simplices, which the caller flips; every later check expects positive orientation.
std::vector<int> check_orientation(const SpaceMesh& mesh);

// No two used vertices at the same point.
void check_duplicate_vertices(const SpaceMesh& mesh);

// Every facet in one simplex (boundary) or two on opposite sides of it (conforming).
// Returns, for simplex s and local vertex i, the simplex across the facet opposite i
// (index s * (dimension + 1) + i), or -1 on the boundary.
std::vector<int> check_conforming_facets(const SpaceMesh& mesh);

// The star of every vertex connected through facets that contain the vertex (otherwise two
// pieces of the domain touch at one vertex and the tent is not a ball). Linear in the star
// sizes: a walk over `across` (from check_conforming_facets).
void check_manifold_stars(const SpaceMesh& mesh, const std::vector<int>& across);

// The mesh is embedded: the simplices around every interior codimension-2 face (a vertex in
// 2D, an edge in 3D) wind exactly once around it, and no two simplices have overlapping
// interiors. Needs positive orientation, conforming facets and mesh.on_boundary.
void check_embedding(const SpaceMesh& mesh, const std::vector<int>& across);

// Every simplex acute (NonAcuteError: how many, the first few with their largest angles).
void check_acute(const SpaceMesh& mesh);

}  // namespace tents::mesh_validation
