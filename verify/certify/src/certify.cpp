// The driver: checks the shape of the input, resolves the cones, chooses the number type,
// welds, and runs the six decisions (formats.md, "What certify decides") in order.

#include "tents/verify/certify.hpp"

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#ifdef TENTS_CERTIFY_TBB
#include <tbb/global_control.h>
#endif

#include "internal.hpp"
#include "tents/number/error.hpp"
#include "tents/number/sign.hpp"

namespace tents::verify {
namespace {

using namespace detail;

std::string shortest(double x) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
}

double process_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Appends the time since the last mark to out.stages under `name`.
class StageClock {
 public:
  explicit StageClock(Certificate& out) : out_(out) {}
  void mark(const char* name) {
    const auto now = std::chrono::steady_clock::now();
    const double cpu = process_cpu_seconds();
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);  // ru_maxrss: KiB on Linux
    out_.stages.push_back({name, std::chrono::duration<double>(now - wall_).count(), cpu - cpu_,
                           static_cast<long>(usage.ru_maxrss) * 1024});
    wall_ = now;
    cpu_ = cpu;
  }

 private:
  Certificate& out_;
  std::chrono::steady_clock::time_point wall_ = std::chrono::steady_clock::now();
  double cpu_ = process_cpu_seconds();
};

long reported(const Certificate& out, const std::string& kind) {
  return std::count_if(out.violations.begin(), out.violations.end(),
                       [&](const Violation& v) { return v.kind == kind; });
}

// The readers check all this; the certifier is the trusted base and checks it again.
void check_shape(const SpaceTimeMeshData& mesh) {
  const int n = mesh.space_dimension;
  if (n < 1 || n > 3) {
    throw InputError(mesh.file, 0, "space dimension " + std::to_string(n) + " is not 1, 2 or 3");
  }
  const std::size_t vertices = mesh.vertex_count(), simplices = mesh.simplex_count();
  if (mesh.coordinate_count() != vertices * (n + 1) ||
      mesh.simplices.size() != simplices * (n + 2)) {
    throw InputError(mesh.file, 0, "the coordinate or simplex arrays do not match the counts");
  }
  for (std::size_t i = 0; i < mesh.simplices.size(); ++i) {
    if (mesh.simplices[i] < 0 || static_cast<std::size_t>(mesh.simplices[i]) >= vertices) {
      throw InputError(mesh.file, mesh.simplex_line(i / (n + 2)),
                       "vertex id " + std::to_string(mesh.simplices[i]) + " out of range");
    }
  }
}

// The domain and slab numbers take the same path as the mesh's: the double path only when
// each of them is exactly a double.
bool domain_is_doubles(const CertifyOptions& options) {
  double d = 0.0;
  for (const auto& x : {options.t0, options.t1}) {
    if (x && !exactly_double(*x, &d)) return false;
  }
  if (!options.domain) return true;
  for (const Rational& x : options.domain->coordinates) {
    if (!exactly_double(x, &d)) return false;
  }
  if (options.domain->times) {
    for (const Rational& x : *options.domain->times) {
      if (!exactly_double(x, &d)) return false;
    }
  }
  return true;
}

template <int N, class Input>
void decide(const Work<Input>& work, const CertifyOptions& options, Certificate& out,
            StageClock& clock) {
  std::vector<signed char> orientation;
  decide_volumes<N>(work, options, out, orientation);  // 1
  clock.mark("volumes");
  const FaceTable table = build_face_table(work.simplices(), N, work.vertex_count(), options, out);
  clock.mark("face_table");
  check_coverage<N>(work, table, orientation, options, out);  // 6, cracks, winding
  clock.mark("coverage");
  out.nonconforming_faces += out.cracked_faces;
  const FaceDecisions decided = decide_faces<N>(work, table, orientation);  // 2 and 3
  clock.mark("faces");
  const std::vector<FaceDecision>& decisions = decided.face;
  for (std::size_t f = 0; f < decisions.size(); ++f) {
    const FaceDecision& d = decisions[f];
    const SharedFace& face = table.interior[f];
    if (!d.conforming) {
      const FaceKey key = table.key(f);
      ++out.nonconforming_faces;
      if (reported(out, "non-conforming") < options.max_reported) {
        out.violations.push_back({"non-conforming", face.simplex[0], face.simplex[1],
                                  std::vector<long>(key.begin(), key.begin() + N + 1),
                                  "the opposite vertices are not strictly on opposite sides"});
      }
    }
    ++(d.causal ? out.causal_faces : out.noncausal_faces);
  }
  // Tent poles are vertical (ratio infinite): the figure is about faces that miss the cone.
  out.largest_slope_ratio = std::max(out.largest_slope_ratio, decided.largest_ratio);
  std::vector<long> root = group_simplices(work.simplex_count(), table, decisions, out);  // 4
  clock.mark("groups");
  order_groups(std::move(root), table, decisions, options, out);  // 5
  clock.mark("order");
  // The non-causal faces that built the largest group: what to fix when k is too large.
  // (Otherwise they are the normal tent poles and are not listed.)
  const bool too_large = options.max_group && out.k > *options.max_group;
  for (std::size_t f = 0; too_large && f < decisions.size(); ++f) {
    const SharedFace& face = table.interior[f];
    if (decisions[f].causal || out.group_of[face.simplex[0]] != out.largest_group) continue;
    if (reported(out, "non-causal") >= options.max_reported) break;
    const FaceKey key = table.key(f);
    const double ratio = face_ratio<N>(work, table, decided, f);
    out.violations.push_back({"non-causal", face.simplex[0], face.simplex[1],
                              std::vector<long>(key.begin(), key.begin() + N + 1),
                              std::isfinite(ratio) ? "slope ratio " + shortest(ratio)
                                                   : "vertical (degenerate projection)"});
  }
}

template <class Input>
void run(Work<Input>& work, const CertifyOptions& options, Certificate& out, StageClock& clock) {
  if (options.weld) out.welded_points = weld(work);
  clock.mark("weld");
  switch (work.n) {
    case 1:
      return decide<1>(work, options, out, clock);
    case 2:
      return decide<2>(work, options, out, clock);
    default:
      return decide<3>(work, options, out, clock);
  }
}

}  // namespace

namespace {

// `owned`: the same mesh when the caller is done with it (certify(mesh&&)): the run moves
// its compact doubles and drops its slopes once the cones are resolved.
Certificate certify_mesh(const SpaceTimeMeshData& mesh, const CertifyOptions& options,
                         SpaceTimeMeshData* owned) {
#ifdef TENTS_CERTIFY_TBB
  std::optional<tbb::global_control> threads;
  if (options.threads > 0)
    threads.emplace(tbb::global_control::max_allowed_parallelism,
                    static_cast<std::size_t>(options.threads));
#endif
  Certificate out;
  StageClock clock(out);
  check_shape(mesh);
  if (options.domain && options.domain_volume) {
    throw InputError("--domain", 0, "give --domain or --domain-volume, not both");
  }
  if (options.domain && options.domain->times && options.t0) {
    throw InputError("--t0", 0, "the domain has a times section (the initial front): no --t0");
  }
  if ((options.t0 || options.t1) && !options.domain && !options.domain_volume) {
    throw InputError("--t0", 0, "--t0 / --t1 describe the slab for --domain or --domain-volume");
  }
  const std::vector<ExactCone> cones = resolve_cones(mesh, options);
  if (owned != nullptr) {
    owned->compact_slopes.reset();
    owned->compact_metrics.reset();
  }
  out.vertices = static_cast<long>(mesh.vertex_count());
  out.simplices = static_cast<long>(mesh.simplex_count());
  out.max_group = options.max_group;
  out.domain_volume = options.domain_volume;
  out.numbers = options.numbers_as_doubles ? "double" : "exact";
  const FilterStats before = filter_stats();
  // Fast path: exact doubles in, filtered predicates with exact fallback. Either path
  // decides exactly the same; only the cost differs.
  if (options.numbers_as_doubles ||
      (all_exact_doubles(mesh, cones) && domain_is_doubles(options))) {
    out.arithmetic = "filtered doubles";
    Work<double> work = prepare_doubles(
        mesh, cones, owned && owned->compact ? &owned->compact_coordinates.values : nullptr);
    clock.mark("prepare");
    run(work, options, out, clock);
  } else {
    out.arithmetic = "rationals";
    Work<Rational> work = prepare_exact(mesh, cones);
    clock.mark("prepare");
    run(work, options, out, clock);
  }
  const FilterStats& after = filter_stats();
  out.filter_decisions = after.decided_by_filter - before.decided_by_filter;
  out.exact_decisions = after.needed_exact - before.needed_exact;
  if (options.max_group) out.k_ok = out.k <= *options.max_group;
  if (out.k_ok == false) {
    out.violations.push_back(
        {"group-too-large",
         -1,
         -1,
         {},
         "k = " + std::to_string(out.k) + " > K = " + std::to_string(*options.max_group)});
  }
  // The coverage theorem assumes checks 1-3 (docs/certificate.md): coverage holds only with
  // them, so that the report never says "covered exactly once" of a mesh that fails them.
  if (out.coverage_ok &&
      (out.zero_volume > 0 || out.nonconforming_faces > 0 || out.winding_faces > 0)) {
    out.coverage_ok = false;
  }
  if (out.simplices == 0) {
    out.violations.push_back({"empty", -1, -1, {}, "the mesh has no simplices"});
  }
  out.certified = out.simplices > 0 && out.zero_volume == 0 && out.nonconforming_faces == 0 &&
                  out.winding_faces == 0 && out.acyclic && out.k_ok.value_or(true) &&
                  out.coverage_ok.value_or(true);
  return out;
}

}  // namespace

Certificate certify(const SpaceTimeMeshData& mesh, const CertifyOptions& options) {
  return certify_mesh(mesh, options, nullptr);
}

Certificate certify(SpaceTimeMeshData&& mesh, const CertifyOptions& options) {
  return certify_mesh(mesh, options, &mesh);
}

}  // namespace tents::verify
