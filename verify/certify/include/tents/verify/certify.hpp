#pragma once
// The certifier: decides, exactly, what a DG solver needs to know about a space-time mesh
// before it solves element by element (formats.md, "What certify decides"):
//   1. every simplex has non-zero volume, and the smallest volume;
//   2. conformity: every n-face lies in at most two simplices, and the two opposite
//      vertices of a shared face lie strictly on opposite sides of it;
//   3. every interior face: causal or not (causal: its space projection is non-degenerate
//      and its gradient satisfies the cone of EVERY one of its vertices);
//   4. groups: simplices joined across non-causal interior faces; k = largest group;
//   5. the order: the graph between groups across causal faces, from the group below to
//      the group above, must be acyclic; levels = longest path + 1;
//   6. coverage: the exact total volume, compared with domain volume x slab height.
// CERTIFIED = 1, 2 and 5 hold, and k <= K and the volume matches where those were asked.
//
// It shares only the number layer, the exact predicates and the readers with the kernel;
// it never calls the pitcher.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "tents/mesh/mesh_data.hpp"
#include "tents/number/rational.hpp"
#include "tents/predicates/cone.hpp"

namespace tents::verify {

using ExactCone = BasicCone<Rational>;

struct CertifyOptions {
  std::optional<long> max_group;  // --k K
  // Coverage (docs/certificate.md). --domain: the space mesh the slab covers; its `times`
  // section, when present, is the bottom of the slab (the initial front). --domain-volume:
  // only the domain's measure, a weaker statement. --t0 / --t1: the slab's bottom (flat) and
  // top; without them the extreme times of the mesh.
  std::optional<SpaceMeshData> domain;
  std::optional<Rational> domain_volume;  // --domain-volume V
  std::optional<Rational> t0, t1;
  // The cone at every vertex when the file carries none (or to override it); empty: use
  // the file's per-vertex slopes/metrics. One entry: the same cone everywhere.
  std::vector<ExactCone> cones;
  bool numbers_as_doubles = false;  // --numbers double: round every number first
  bool weld = true;       // merge points with exactly equal coordinates (a crack otherwise)
  int max_reported = 10;  // violations listed per kind
  // --lipschitz L (cones): a Lipschitz constant of the slope in space. Each interior face is
  // then decided against min over its vertices of slope / speed, minus L times the face's
  // space diameter (exactly; a face where that is <= 0 is not causal).
  std::optional<Rational> lipschitz;
  // Threads for the parallel stages (oneTBB builds): 0 = every core. The verdict and the
  // report are the same for any count.
  int threads = 0;
};

struct Violation {
  // "zero-volume", "non-conforming", "non-causal" (a face joining simplices of the largest
  // group: informative, only k decides), "cycle" (a face on a cycle of the group graph,
  // simplex below, other_simplex above), "group-too-large", "volume-mismatch".
  std::string kind;
  long simplex = -1;           // 0-based simplex id
  long other_simplex = -1;     // the neighbour across the face, when there is one
  std::vector<long> vertices;  // the face's vertex ids (0-based)
  std::string value;           // the offending value as a decimal (slope ratio, volume, ...)
};

struct Certificate {
  bool certified = false;
  std::string numbers;  // "exact" or "double"
  // "filtered doubles" (every number read is a double: filter, exact fallback) or
  // "rationals" (every predicate evaluated exactly; the filter counters stay at 0).
  std::string arithmetic;
  long vertices = 0;
  long simplices = 0;
  long welded_points = 0;

  long zero_volume = 0;
  Rational smallest_volume;  // smallest |volume| over the simplices
  long interior_faces = 0;
  long boundary_faces = 0;
  long nonconforming_faces = 0;  // in > 2 simplices, both opposite vertices on one side, cracks
  long cracked_faces = 0;        // boundary faces overlapping another in one hyperplane (cracks)
  long winding_faces = 0;        // interior codimension-2 faces not wound around exactly once
  long causal_faces = 0;
  long noncausal_faces = 0;
  // The largest (face slope / cone bound) over interior faces, as a double: > 1 means the
  // face is outside the cone; how far ngstents-style 6-digit files miss it.
  double largest_slope_ratio = 0.0;

  long groups = 0;
  long k = 0;
  long largest_group = -1;        // a group of size k (its id in solve order)
  std::optional<long> max_group;  // K, when asked
  bool acyclic = false;
  long levels = 0;  // 0 when the graph has a cycle
  // k <= K; absent when no K was asked (nothing was checked, so nothing passed).
  std::optional<bool> k_ok;

  Rational total_volume;
  Rational slab_height;                   // max t - min t
  std::optional<Rational> domain_volume;  // when --domain-volume was given
  // total volume == domain volume x slab height; absent when no domain volume was asked.
  std::optional<bool> volume_ok;

  // Coverage: "domain" (--domain: the theorem of docs/certificate.md), "domain-volume" (the
  // weaker statement), or "not asked".
  std::string coverage = "not asked";
  std::optional<bool> coverage_ok;  // set when asked
  Rational t0, t1;                  // the slab's extent used (bottom: flat, or the front)
  long domain_components = 0;       // facet-connected components of the --domain mesh
  long bottom_faces = 0, top_faces = 0, lateral_faces = 0;
  long open_boundary_faces = 0;  // boundary faces on none of them: holes, cracks
  long outside_domain = 0;       // simplices not inside the region

  // ints, as simplex ids are (there are no more groups or levels than simplices): 4 bytes
  // per simplex each, held at the certifier's peak.
  std::vector<int> group_of;  // per simplex, groups numbered 0.. in solve order
  std::vector<int> level_of;  // per simplex, the level of its group (-1: on or after a cycle)
  std::vector<Violation> violations;

  unsigned long long filter_decisions = 0;  // predicate calls decided by the filter
  unsigned long long exact_decisions = 0;   // ... that needed the exact fallback

  // Each stage's wall-clock and process CPU seconds, in order (for `tents bench certify`;
  // not part of the report, which must not depend on the machine).
  struct Stage {
    std::string name;
    double seconds = 0.0;
    double cpu_seconds = 0.0;
    long peak_bytes = 0;  // the process's peak resident memory at the stage's end
  };
  std::vector<Stage> stages;
};

// Throws tents::InputError when the cones do not fit the mesh (wrong count, non-positive).
Certificate certify(const SpaceTimeMeshData& mesh, const CertifyOptions& options);
// The same, for a mesh the caller is done with: a compact mesh's coordinates are moved into
// the run instead of copied (8 bytes per number less at the peak) and its slopes and
// metrics dropped once the cones are resolved; the mesh is left without them.
Certificate certify(SpaceTimeMeshData&& mesh, const CertifyOptions& options);

// The human summary (several lines) and the JSON report (one object).
void write_summary(const Certificate& certificate, std::ostream& out);
void write_json_report(const Certificate& certificate, std::ostream& out);
// The schedule: one line per simplex "simplex group level", with a header comment.
void write_order(const Certificate& certificate, std::ostream& out);

}  // namespace tents::verify
