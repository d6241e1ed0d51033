#pragma once
// Shared machinery of the property tests: pitching a scenario into memory, certifying the
// result, the exact quantities the lemmas speak about, and the failure hook that writes
// every failing case (RapidCheck's last failing run is the shrunk one) as files that
// `tents pitch` / `tents certify` reproduce.

#include <rapidcheck.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tents/field/cone_field.hpp"
#include "tents/mesh/space_mesh.hpp"
#include "tents/number/rational.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "tents/support/collecting_sink.hpp"
#include "tents/support/counterexample.hpp"
#include "tents/support/generators.hpp"
#include "tents/support/scenario.hpp"
#include "tents/verify/certify.hpp"

namespace tents::properties {

using support::CollectingSink;
using support::Scenario;

// "Suite.Name" of the running GoogleTest test.
std::string current_test_name();

// Writes the counterexample files, logs where, and fails the RapidCheck case.
[[noreturn]] void fail_case(const Scenario& scenario, const std::string& what);

// Runs `body`; a std::exception escaping it (kernel, certifier, field) becomes a failure
// with a counterexample too, instead of a bare exception message.
void run_case(const Scenario& scenario, const std::function<void()>& body);

// Fails the case (with counterexample files) unless `condition` holds.
#define TENTS_PROP_CHECK(scenario, condition, what)                                        \
  do {                                                                                     \
    if (!(condition))                                                                      \
      ::tents::properties::fail_case((scenario), std::string(what) + " [" #condition "]"); \
  } while (false)

// Tags for RC_CLASSIFY-style statistics: dimension, family traits, field, front.
void classify(const Scenario& scenario);

struct Pitched {
  SpaceMesh mesh;
  std::unique_ptr<ConeField> field;
  CollectingSink sink;
  SlabResult result;
};

// The mesh (acute, exact) and the whole slab pitched by tents::pitch_slab into memory.
std::unique_ptr<Pitched> pitch_scenario(const Scenario& scenario);

// Certifies the sink's mesh with its own per-vertex cones (the conversion under test).
verify::Certificate certify_sink(const CollectingSink& sink, std::optional<long> max_group = {},
                                 std::optional<Rational> domain_volume = {});

// Certifies a pitched scenario; a completed slab also against its domain (the space mesh as
// the kernel used it, the initial front, the top T): coverage is then part of the verdict.
verify::Certificate certify_pitched(const Pitched& run, const Scenario& scenario,
                                    std::optional<long> max_group = {});

// The exact space-time volume of the slab between the initial front and T:
// sum over elements K of |K| * (T - mean of the initial times on K).
Rational expected_slab_volume(const SpaceMesh& mesh, const std::vector<double>& initial_times,
                              double end_time);

// The smallest barycentric weight a_i of the foot F of any vertex p on the hyperplane of the
// opposite facet e, over all elements (1 in 1D: e is one point). Acute elements have every
// a_i > 0 (Lemma 1). Doubles.
double smallest_foot_weight(const SpaceMesh& mesh);

// Lemma 1's height bound in the form proved here: min(a_i) * delta * s_min, delta the
// smallest element height, s_min the smallest vertex slope (tan(alpha_0)); the paper's
// sin(alpha_0) < tan(alpha_0) gives a weaker bound, implied by this one.
double lemma1_height_bound(const SpaceMesh& mesh, double smallest_slope);

// True when the tent at base p with apex time t has every new face (e, p') causal at the
// cones of e's vertices (the front given by `times` and `cones`) and, when given, at
// `apex_cone`. An independent re-statement of the pitcher's check, exact.
bool tent_faces_causal(const SpaceMesh& mesh, const std::vector<double>& times,
                       const std::vector<Cone>& cones, int p, double t, const Cone* apex_cone);

// All faces (n + 1 vertex ids, sorted) of the sink's simplices, with the simplices that
// contain them (one or two in a conforming mesh).
struct FaceUse {
  std::vector<long> face;
  std::vector<long> simplices;
};
std::vector<FaceUse> faces_of(const CollectingSink& sink);

// +1 when the simplex's vertex opposite the face lies strictly above the face (in time),
// -1 strictly below, 0 on it or the face's projection is degenerate. Exact.
int side_in_time(const CollectingSink& sink, const std::vector<long>& face, long simplex);

}  // namespace tents::properties
