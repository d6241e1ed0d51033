#pragma once
// Deterministic test cases for the property tests: acute space meshes, cone fields with a
// known Lipschitz constant, causal initial fronts and slab ends, each built from a handful
// of small integers. The RapidCheck generators (generators.hpp) only draw those integers,
// so shrinking an integer shrinks the case: fewer cells, less jitter, a flatter front.
// Nothing here depends on RapidCheck (this library is linked into non-test code too).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tents/field/cone_field.hpp"
#include "tents/mesh/mesh_data.hpp"
#include "tents/mesh/space_mesh.hpp"
#include "tents/pitch/pitcher.hpp"

namespace tents::support {

// ---- meshes --------------------------------------------------------------------------

struct MeshCase {
  SpaceMeshData data;  // acute (checked exactly by SpaceMesh::build with require_acute)
  std::string family;  // e.g. "1D graded", "2D hexagon with holes"
  int dimension = 0;
  bool graded = false;      // element size varies on purpose (not just jitter)
  bool jittered = false;    // vertices moved off the lattice
  bool near_right = false;  // some angle is within a tiny margin of 90 degrees
  int scale_exponent = 0;   // coordinates multiplied by 2^scale_exponent
  int holes = 0;            // 2D: holes cut into the region (Euler characteristic 1 - holes)
};

// True when SpaceMesh::build accepts the data with require_acute (exact).
bool is_acute_mesh(const SpaceMeshData& data);

// Multiplies every coordinate by 2^exponent (exact).
SpaceMeshData scaled(const SpaceMeshData& data, int exponent);

// 1D: `cells` segments; cell i has length 1024 * g^i (g = 1 + grading/1000) times
// (1 + jitter/1000 * u_i), u_i in [-1, 1) from `seed`; rounded to integers (exact doubles).
MeshCase interval_case(int cells, int grading_permille, int jitter_permille, std::uint32_t seed,
                       int scale_exponent);

enum class LatticeShape { parallelogram, hexagon };

// 2D: a region of the unit equilateral lattice: a parallelogram of a x b rhombi or a hexagon
// of radius a, with up to `holes` holes (the six triangles around an interior vertex
// removed, centres at least three lattice steps apart), every vertex moved by up to
// jitter/1000 of the spacing. A jitter that breaks acuteness is halved until it does not.
MeshCase lattice_case(LatticeShape shape, int a, int b, int holes, int jitter_permille,
                      std::uint32_t seed, int scale_exponent);

// 2D: isosceles triangles of base 2 and height 1 + 2^-m: every apex angle is acute by a
// margin of about 2^-m radians (a near-right angle that is still acute, exactly).
MeshCase near_right_case(int nx, int ny, int margin_exponent, int scale_exponent);

// 2D graded: an n x n patch of the equilateral lattice of spacing 1/n mapped by the conformal
// map z -> (exp(c z) - 1) / c (c = grading/1000), so that the element size grows like
// exp(c x) while the angles stay close to 60 degrees. A c that breaks acuteness is halved.
MeshCase conformal_case(int n, int grading_permille, int scale_exponent);

// 3D: the icosahedral star (20 acute tetrahedra around a centre) keeping the first `kept`
// faces of the icosahedron in breadth-first order (1..20), jittered by up to jitter/1000 of
// the edge length; a selection or a jitter the mesh checker rejects is widened / halved.
MeshCase icosahedral_case(int kept, int jitter_permille, std::uint32_t seed, int scale_exponent);

// 3D: one regular tetrahedron, jittered.
MeshCase tetrahedron_case(int jitter_permille, std::uint32_t seed, int scale_exponent);

// ---- cone fields ---------------------------------------------------------------------

enum class FieldKind { slope, wave_speed, ramp, layered, sine, pulse, aniso, per_vertex };
const char* field_kind_name(FieldKind kind);

struct FieldCase {
  FieldKind kind = FieldKind::slope;
  std::vector<double> parameters = {1.0};  // as in the named spec
  std::vector<double> vertex_slopes;       // per_vertex only
  // A Lipschitz constant of tan(alpha) = slope over the space-time domain (space for all
  // fields; time for pulse), computed here from the parameters, not asked of the kernel.
  double lipschitz = 0.0;
  bool steep = false;  // generated to violate the paper's Delta * Lipschitz < 1 on purpose

  bool time_dependent() const { return kind == FieldKind::pulse; }
  bool anisotropic() const { return kind == FieldKind::aniso; }
  // The named spec (named_field), "slope S" / "wave-speed C", or "per-vertex".
  std::string spec() const;
  // The `tents pitch` arguments that select this field (empty for per_vertex: the slopes go
  // into the .sm file's slopes section).
  std::vector<std::string> cli_arguments() const;
  std::unique_ptr<ConeField> make() const;
};

// The integers a field is built from (each shrinks toward the plainest field).
struct FieldKnobs {
  int slope_exponent = 0;   // base slope s_b = (1 + mantissa / 8) * 2^slope_exponent
  int mantissa = 0;         // 0..7
  int a = 0, b = 0, c = 0;  // shape parameters (ratio, position, width, frequency...)
  std::uint32_t seed = 0;   // per-vertex slopes
  bool steep = false;       // aim for Delta * Lipschitz >= 1 (the paper's assumption broken)
};

// A field of the given kind fitted to the mesh (a ramp rises across the mesh's x-range, a
// pulse oscillates on the time scale Delta * s_b, ...), with its Lipschitz constant; slopes
// stay positive on every vertex. `steep` is recomputed: Lipschitz * Delta >= 1.
FieldCase field_case(FieldKind kind, const MeshCase& mesh, const FieldKnobs& knobs);

// ---- whole scenarios -----------------------------------------------------------------

struct Scenario {
  MeshCase mesh;
  FieldCase field;
  std::vector<double> initial_times;  // empty: flat front at 0
  double end_time = 1.0;
  Heuristic heuristic = Heuristic::lowest_apex;
  bool split_1d = false;

  bool flat() const { return initial_times.empty(); }
  PitchOptions options() const;
};

// Smallest slope/speed over the cones the field gives the mesh vertices at `times` (empty:
// 0). For an anisotropic cone, the slope of its strictest direction.
double smallest_vertex_slope(const SpaceMesh& mesh, const ConeField& field,
                             const std::vector<double>& times);

// A causal initial front: time unit * k_v with k_v in [0, amplitude] from `seed`, the unit a
// power of two below Delta * s_min / amplitude; halved until every element is causal at its
// vertices' cones (exact, as the kernel checks it); empty (flat) when amplitude is 0.
std::vector<double> causal_front(const SpaceMesh& mesh, const ConeField& field, int amplitude,
                                 std::uint32_t seed);

// The slab end: highest initial time + quarters * Delta * s_min / 4.
double slab_end(const SpaceMesh& mesh, const ConeField& field, const std::vector<double>& times,
                int quarters);

// A readable one-paragraph description (for RapidCheck's counterexample output).
std::string describe(const Scenario& scenario);

// A small deterministic pseudo-random stream (splitmix64), for jitter and per-vertex values.
double unit_random(std::uint32_t seed, std::uint64_t index);  // in [0, 1)

}  // namespace tents::support
