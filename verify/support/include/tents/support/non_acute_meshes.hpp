#pragma once
// Deterministic NON-acute space meshes for the progress-rule property tests (issue 11): the
// meshes on which the paper's rule can stall and the box rule must still reach T. Every
// builder takes a handful of small integers (the RapidCheck generators of
// non_acute_generators.hpp draw them, so shrinking an integer shrinks the mesh) and returns
// a mesh that SpaceMesh::build accepts with MeshOptions{false}, checked exactly before it is
// returned. Every coordinate is an integer times a power of two (exact doubles, exact
// orientation), and every simplex is positively oriented.
//
// The Delaunay families use CGAL (a test-only dependency); they exist only when the library
// was built with it (TENTS_HAVE_CGAL, see verify/support/CMakeLists.txt).

#include <cstdint>
#include <vector>

#include "tents/field/cone_field.hpp"
#include "tents/mesh/mesh_data.hpp"
#include "tents/mesh/space_mesh.hpp"
#include "tents/support/scenario.hpp"

namespace tents::support {

// True when SpaceMesh::build accepts the data with MeshOptions{false} (acute or not).
bool is_valid_mesh(const SpaceMeshData& data);

// True when every simplex has a strictly positive orientation determinant (exact).
bool positively_oriented(const SpaceMeshData& data);

// How the squares of a 2D grid are cut into two right triangles.
enum class Diagonals {
  parallel,     // every square by the same diagonal
  alternating,  // the diagonal flips from square to square (criss-cross pattern)
  random,       // each square's diagonal from the seed
};

// 1D: `cells` segments whose lengths run geometrically from 1 to 2^ratio_exponent (graded;
// ratio_exponent up to 10), or, with `shuffled`, take those lengths in a random order (a
// non-uniform interval whose neighbouring cells can differ by the whole ratio); rounded to
// integers of a 2^6 base so every coordinate is exact.
MeshCase graded_interval_case(int cells, int ratio_exponent, bool shuffled, std::uint32_t seed,
                              int scale_exponent);

// 2D: nx x ny unit squares each cut by a diagonal into two right triangles, every vertex
// moved by up to jitter/1000 of the spacing in dyadic steps (2^-8); a jitter that breaks
// positive orientation or the mesh checks is halved until it does not.
MeshCase right_grid_case(int nx, int ny, Diagonals diagonals, int jitter_permille,
                         std::uint32_t seed, int scale_exponent);

// 2D: the same grid with spacings graded geometrically toward the corner (0, 0): along x the
// cell widths run from 1 to 2^rx, along y from 1 to 2^ry (rx, ry up to 10), so that the
// corner opposite the origin holds squares 2^max(rx,ry) times larger than at the origin and
// the two other corners hold rectangles of aspect ratio up to 2^10.
MeshCase graded_grid_case(int nx, int ny, int rx, int ry, Diagonals diagonals, std::uint32_t seed,
                          int scale_exponent);

// 3D: nx x ny x nz unit cubes each cut into the six Kuhn (Freudenthal) tetrahedra around its
// main diagonal (a conforming mesh: every cube is cut the same way), jittered like the 2D
// grid.
MeshCase kuhn_grid_case(int nx, int ny, int nz, int jitter_permille, std::uint32_t seed,
                        int scale_exponent);

// 3D: the Kuhn grid with spacings graded geometrically toward the corner (0, 0, 0), ratios
// 2^rx, 2^ry, 2^rz (up to 10 each).
MeshCase graded_kuhn_case(int nx, int ny, int nz, int rx, int ry, int rz, int scale_exponent);

// True when the CGAL families below were built.
bool have_delaunay();

// 2D / 3D: the Delaunay triangulation (CGAL, exact predicates) of `points` random points with
// integer coordinates in [0, 2^bits) (duplicates merged; when all are collinear / coplanar,
// the corners of the box are added). Simplices of zero area / volume (exactly) are dropped.
// Throws std::logic_error when built without CGAL (have_delaunay() is false).
MeshCase delaunay_2d_case(int points, int bits, std::uint32_t seed, int scale_exponent);
MeshCase delaunay_3d_case(int points, int bits, std::uint32_t seed, int scale_exponent);

// A non-flat initial front for the box rule: unit * k_v with k_v in [0, amplitude] from the
// seed, the unit a power of two at most delta * s_min / (2 n amplitude) (delta the smallest
// element height, s_min the smallest vertex slope at t = 0, n the dimension), so that every
// two vertices of an element differ by at most delta * s_min / (2n). That keeps the box
// rule's invariant I (docs/progress-rules.md): kappa_{x,T} = theta_T r_x with r_x about the
// cone height of x over its facet (>= delta * s_min) and theta_T >= 1/n (the load of a sum
// of at most n gradients of load 1 is at most n^2), with room for the roundings. Causal
// then by Lemma B1; pitch_slab checks that exactly (an InputError fails the property).
// Empty (flat) when amplitude is 0 or every k_v is 0.
std::vector<double> box_front(const SpaceMesh& mesh, const ConeField& field, int amplitude,
                              std::uint32_t seed);

// The slab end for a progress-rule case: highest initial time + quarters/4 * s_min * L with
// L = min(Delta, 16 delta) (Delta the largest edge, delta the smallest element height). On a
// graded mesh or one with slivers, Delta alone would ask each small element for Delta /
// delta (up to 2^10 and more) tents and the certifier for minutes; with L the small
// elements still take many tents each while the large ones reach T in one or two.
double progress_slab_end(const SpaceMesh& mesh, const ConeField& field,
                         const std::vector<double>& times, int quarters);

}  // namespace tents::support
