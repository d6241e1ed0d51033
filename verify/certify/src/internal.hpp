#pragma once
// The certifier's private pieces. Every decision step is a function template over the space
// dimension N (1..3; simplices live in R^(N+1), time last) and the input number type
// (double on the fast path, when every number read is exactly a double; Rational
// otherwise). Each .cpp instantiates its templates for the six combinations.

#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "tents/number/rational.hpp"
#include "tents/predicates/cone.hpp"
#include "tents/verify/certify.hpp"

namespace tents::verify::detail {

// The mesh as the certifier decides on it: numbers of one type, cones resolved, welded.
template <class Input>
struct Work {
  int n = 0;                       // space dimension
  std::vector<Input> coordinates;  // (n + 1) per vertex, time last
  // (n + 2) ids per simplex: the input's own list (a copy would cost 4 (n + 2) bytes per
  // simplex), or `welded` when welding merged vertices and so renamed some ids (chosen on
  // each call, not by a pointer into this struct, so that moving a Work stays safe).
  const std::vector<int>* input_simplices = nullptr;
  std::vector<int> welded;
  std::vector<BasicCone<Input>> cones;  // one for every vertex, or one per vertex
  // The double path: the coordinates as integers x * 2^fixed_exponent (fixed_point.hpp),
  // empty when they do not fit (or on the rational path).
  std::vector<std::int64_t> fixed;
  long fixed_exponent = 0;
  // Cones (cone_test.hpp, prepare.cpp, weld.cpp): the mesh the numbers came from (file
  // name and vertex lines for messages), and --lipschitz.
  const SpaceTimeMeshData* source = nullptr;
  std::optional<Rational> lipschitz;

  long vertex_count() const { return static_cast<long>(coordinates.size()) / (n + 1); }
  const std::vector<int>& simplices() const { return welded.empty() ? *input_simplices : welded; }
  long simplex_count() const { return static_cast<long>(simplices().size()) / (n + 2); }
  const Input& coordinate(int vertex, int j) const { return coordinates[vertex * (n + 1) + j]; }
  const BasicCone<Input>& cone(int vertex) const {
    return cones.size() == 1 ? cones[0] : cones[vertex];
  }
};

// A face (N + 1 vertex ids, sorted ascending; unused entries -1).
using FaceKey = std::array<int, 4>;

// Simplices listed under some of their vertices (CSR: the list of v is
// simplex[begin[v] .. begin[v + 1]), in no particular order: it is built in parallel).
struct VertexLists {
  std::vector<long> begin;
  std::vector<int> simplex;
};
// Every simplex with n + 2 distinct vertices (and, when `orientation` is given, a non-zero
// one) under its `depth` smallest vertex ids: the vertices that can start the sorted key of
// one of its faces of n + 2 - depth vertices.
VertexLists lowest_vertex_lists(const std::vector<int>& simplices, int n, long vertex_count,
                                int depth, const std::vector<signed char>* orientation);

// A face shared by exactly two simplices; local[i] is the index in simplex[i] of the vertex
// opposite the face. The key is not stored (it is the simplex's other vertices, sorted):
// 12 bytes per face keep the table within the certifier's memory budget.
struct SharedFace {
  std::array<int, 2> simplex;
  std::array<unsigned char, 2> local;
};

// A face in one simplex only: on the slab's boundary, or a crack (coverage.cpp decides).
struct BoundaryFace {
  FaceKey key;
  int simplex;
  int local;
};

struct FaceTable {
  std::vector<SharedFace> interior;  // faces in exactly two simplices, in key order
  std::vector<BoundaryFace> boundary_faces;
  long boundary = 0;                            // faces in one simplex
  const std::vector<int>* simplices = nullptr;  // the mesh the faces index
  int n = 0;
  FaceKey key(std::size_t f) const;  // interior face f's sorted vertex ids
};

// What is decided about one interior face (3 bytes: one per face is kept).
struct FaceDecision {
  bool conforming = false;  // the opposite vertices lie strictly on opposite sides
  bool causal = false;
  signed char below = -1;  // 0 or 1: the side whose simplex lies below the face
};

// Every interior face's decision, and the face slope / cone bound ratios (the largest over
// a face's vertices, cone_test.hpp) that the report needs: the largest over the non-vertical
// faces, rounded correctly, and those of the faces compared for it (others are recomputed
// on demand by face_ratio).
struct FaceDecisions {
  std::vector<FaceDecision> face;
  double largest_ratio = 0.0;                           // 0 when every face is vertical
  std::vector<std::pair<std::size_t, double>> refined;  // by face index
};

// An edge of the group graph: from the group below a causal face to the group above it.
// (8 bytes: the witness face for messages is looked up again only on a cycle.)
struct GroupEdge {
  int from = 0;  // group ids fit: they are simplex ids
  int to = 0;
};

// Rounds every exact number to its nearest double (--numbers double), or keeps them. With
// `take` (the compact mesh's own doubles, from certify(SpaceTimeMeshData&&)), the
// coordinates are moved from it instead of copied.
Work<double> prepare_doubles(const SpaceTimeMeshData& mesh, const std::vector<ExactCone>& cones,
                             std::vector<double>* take = nullptr);
Work<Rational> prepare_exact(const SpaceTimeMeshData& mesh, const std::vector<ExactCone>& cones);
// True when every coordinate and every cone entry is exactly a double.
bool all_exact_doubles(const SpaceTimeMeshData& mesh, const std::vector<ExactCone>& cones);
// The cones the run decides with: options.cones, or the file's slopes and metrics; throws
// InputError for a cone that is not positive or a metric that is not positive definite.
// certify.cpp passes the options to this call only, so it also hands options.lipschitz to
// the next prepare_* on this thread (into Work::lipschitz).
std::vector<ExactCone> resolve_cones(const SpaceTimeMeshData& mesh, const CertifyOptions& options);

// Merges vertices with exactly equal coordinates; returns how many points were merged.
// Throws InputError when two merged points carry different cones.
template <class Input>
long weld(Work<Input>& work);

// Per-simplex volume sign (orientation[s]: the sign of the determinant in the file's vertex
// order), smallest and total volume, slab height, zero-volume violations.
template <int N, class Input>
void decide_volumes(const Work<Input>& work, const CertifyOptions& options, Certificate& out,
                    std::vector<signed char>& orientation);

// Decision 6 and the checks behind it (coverage.cpp, docs/certificate.md): cracks, winding
// around interior codimension-2 faces, and coverage of the domain or slab when asked.
// Runs after decide_volumes (it compares out.total_volume).
template <int N, class Input>
void check_coverage(const Work<Input>& work, const FaceTable& table,
                    const std::vector<signed char>& orientation, const CertifyOptions& options,
                    Certificate& out);

// Faces as sorted vertex-id tuples, gathered around their smallest vertex: sort and scan.
// Faces in more than two simplices are non-conforming violations here; simplices listing a
// vertex twice (welded) are skipped. The table keeps a pointer to `simplices`.
FaceTable build_face_table(const std::vector<int>& simplices, int n, long vertex_count,
                           const CertifyOptions& options, Certificate& out);

// Conformity and causality of every interior face; `orientation` is decide_volumes'.
template <int N, class Input>
FaceDecisions decide_faces(const Work<Input>& work, const FaceTable& table,
                           const std::vector<signed char>& orientation);
// Face f's ratio as decide_faces rounded it (infinite for a vertical face).
template <int N, class Input>
double face_ratio(const Work<Input>& work, const FaceTable& table, const FaceDecisions& decisions,
                  std::size_t f);

// Union-find over non-causal faces: root per simplex and the group count / largest size.
std::vector<long> group_simplices(long simplex_count, const FaceTable& table,
                                  const std::vector<FaceDecision>& decisions, Certificate& out);

// The group graph, Kahn's algorithm, levels, renumbering in solve order, cycle report.
void order_groups(std::vector<long> root, const FaceTable& table,
                  const std::vector<FaceDecision>& decisions, const CertifyOptions& options,
                  Certificate& out);

}  // namespace tents::verify::detail
