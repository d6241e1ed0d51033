// Cost per tent as the mesh grows (issue 14: "nanoseconds per tent grow by at most 1.2 times
// from 10^3 to 10^6 vertices"), in 1D, 2D and 3D, on acute meshes (paper mode) and on
// non-acute ones (box mode). Every mesh has unit spacing and every case the same T for its
// family, so each pitches about the same number of tents per vertex at every size; the
// counter ns_per_tent is the thread's CPU time per tent (the machine is shared: wall time
// would count the other processes), in memory the process has used before: each case first
// pitches once untimed (its CPU per tent is the counter first_ns_per_tent), and the
// allocator keeps freed memory (M_MMAP_MAX 0, no trimming), so that every size pitches into
// pages already faulted in, as the small sizes' many iterations always did. Without that the
// cases above the allocator's mmap threshold paid the kernel's first touch of every page on
// each pitch and the small ones did not: 1D, 10^5 vertices, about 70 of its ~1070 ns per
// tent were page faults in the pitcher's constructor (perf, issue 14).
//
// Run: build/release/bench/bench_scaling --benchmark_counters_tabular=true
// The benchmark argument is the target vertex count (the mesh has about that many):
//   --benchmark_filter='/1D_interval/'   one family;  --benchmark_filter='/10000$'  one size.
// The default run (10^3 to 10^5 vertices; 3D Kuhn to 10^4) takes about 45 s of CPU time.
// The larger cases take 6 to 150 s of CPU each (the untimed pitch included) and up to
// 1.7 GB (A15 at 10^6), so they are registered only when asked for, timed once each: put "Large" in
// the filter (their names start with ScalingLarge/, e.g. --benchmark_filter=ScalingLarge/2D) or set
// TENTS_BENCH_LARGE=1.

#include <benchmark/benchmark.h>
#include <time.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "tents/field/cone_field.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "tents/support/acute_meshes.hpp"
#ifdef TENTS_BENCH_HAVE_A15
#include "tents/meshes/a15.hpp"
#endif

namespace {

using namespace tents;

struct CountingSink final : TentSink {
  long vertices = 0;
  long add_vertex(std::span<const double>, double, const Cone&) override { return vertices++; }
  void add_tent(const TentView&) override {}
};

// The Kuhn (Freudenthal) triangulation of n^d unit cubes, d = 2 or 3: each cube cut into d!
// simplices along its main diagonal, one per order of the axes. In 2D these are right
// triangles, in 3D tetrahedra with right dihedral angles: not acute, so box mode.
SpaceMeshData kuhn_grid(int d, int n) {
  const int side = n + 1;
  const int count = d == 2 ? side * side : side * side * side;
  std::vector<double> x;
  x.reserve(static_cast<std::size_t>(count) * d);
  for (int v = 0; v < count; ++v) {
    for (int k = 0, rest = v; k < d; ++k, rest /= side) x.push_back(rest % side);
  }
  const int stride[3] = {1, side, side * side};
  std::array<int, 3> axes = {0, 1, 2};
  std::vector<std::array<int, 3>> orders;
  do {
    orders.push_back(axes);
  } while (std::next_permutation(axes.begin(), axes.begin() + d));
  std::vector<int> s;
  const int cubes = d == 2 ? n * n : n * n * n;
  s.reserve(static_cast<std::size_t>(cubes) * orders.size() * (d + 1));
  for (int c = 0; c < cubes; ++c) {
    int corner = 0;
    for (int k = 0, rest = c; k < d; ++k, rest /= n) corner += (rest % n) * stride[k];
    for (const auto& order : orders) {
      const std::size_t first = s.size();
      int v = corner;
      s.push_back(v);
      for (int k = 0; k < d; ++k) s.push_back(v += stride[order[k]]);
      // The edge vectors are the axes in this order: the orientation is the order's sign.
      int inversions = 0;
      for (int i = 0; i < d; ++i) {
        for (int j = i + 1; j < d; ++j) inversions += order[i] > order[j];
      }
      if (inversions % 2 == 1) std::swap(s[first], s[first + 1]);
    }
  }
  return support::mesh_data(d, x, s);
}

// The side count m for which the family's vertex count (per_side * m + 1)^d is nearest
// `vertices` (in ratio).
int side_for(long vertices, int d, int per_side = 1) {
  auto error = [&](int m) {
    return std::fabs(d * std::log(per_side * m + 1.0) - std::log(static_cast<double>(vertices)));
  };
  int m =
      std::max(1, static_cast<int>(std::pow(static_cast<double>(vertices), 1.0 / d) / per_side));
  while (m > 1 && error(m - 1) < error(m)) --m;
  while (error(m + 1) < error(m)) ++m;
  return m;
}

struct Family {
  const char* name;
  ProgressMode mode;
  double until;      // chosen for about 3 tents per vertex (the tents/vertex counter shows it)
  long default_max;  // the largest size of the default run (Scaling/...)
  long large_max;    // the largest size registered at all (ScalingLarge/... above default_max)
  std::function<SpaceMeshData(long vertices)> make;
};

const std::vector<Family>& families() {
  static const std::vector<Family> all = {
      {"1D_interval", ProgressMode::paper, 3.0, 100000, 1000000,
       [](long v) {
         return support::interval(static_cast<int>(v) - 1, static_cast<double>(v - 1));
       }},
      {"2D_lattice", ProgressMode::paper, 2.5, 100000, 1000000,
       [](long v) {
         const int n = side_for(v, 2);
         return support::equilateral_patch(n, n);
       }},
      {"2D_right_grid_box", ProgressMode::box, 1.5, 100000, 1000000,
       [](long v) { return kuhn_grid(2, side_for(v, 2)); }},
      // Box mode in 3D costs about 100 us of CPU per tent here: 10^6 vertices (4 M tents)
      // would take some 8 minutes, so this family stops at 10^5.
      {"3D_kuhn_box", ProgressMode::box, 1.5, 10000, 100000,
       [](long v) { return kuhn_grid(3, side_for(v, 3)); }},
#ifdef TENTS_BENCH_HAVE_A15
      // (2n + 1)^3 vertices for n^3 cells of edge 1 (spacing about 1/2).
      {"3D_a15", ProgressMode::paper, 1.25, 100000, 1000000,
       [](long v) {
         A15Options options;
         const int n = side_for(v, 3, 2);
         options.cells = {n, n, n};
         options.jitter_steps = 0;
         return generate_a15(options).data;
       }},
#endif
  };
  return all;
}

// The process's peak resident memory since the last reset, in bytes (Linux: VmHWM, reset by
// writing 5 to clear_refs); 0 where that is not available.
void reset_peak_memory() {
  std::ofstream("/proc/self/clear_refs") << "5";
}
double peak_memory_bytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kib = 0;
      status >> kib;
      return kib * 1024.0;
    }
    status.ignore(1 << 12, '\n');
  }
  return 0.0;
}

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Google Benchmark calls a case several times (to find the iteration count): the mesh is
// built once per case and kept until the next case. The peak memory is reset when the
// previous case's mesh is gone and its memory handed back, so it counts this case alone.
const SpaceMesh& cached_mesh(const Family& family, long vertices) {
  static std::string key;
  static std::unique_ptr<SpaceMesh> mesh;
  const std::string want = std::string(family.name) + "/" + std::to_string(vertices);
  if (key != want) {
    mesh.reset();
    key.clear();
#ifdef __GLIBC__
    malloc_trim(0);
#endif
    reset_peak_memory();
    mesh = std::make_unique<SpaceMesh>(
        SpaceMesh::build(family.make(vertices), MeshOptions{family.mode == ProgressMode::paper}));
    key = want;
  }
  return *mesh;
}

void run(benchmark::State& state, const Family& family) {
  const SpaceMesh& mesh = cached_mesh(family, state.range(0));
  const auto field = constant_slope_field(1.0);
  PitchOptions options;
  options.end_time = family.until;
  options.mode = family.mode;
  options.heuristic = Heuristic::lowest_node;
  long tents = 0;
  double cpu = 0.0;
  double first_cpu = 0.0;
  long first_tents = 0;
  {
    CountingSink sink;
    const double start = thread_cpu_seconds();
    const SlabResult r = pitch_slab(mesh, *field, {}, 0.0, options, sink);
    first_cpu = thread_cpu_seconds() - start;
    first_tents = r.stats.tents;
  }
  for (auto _ : state) {
    CountingSink sink;
    const double start = thread_cpu_seconds();
    const SlabResult r = pitch_slab(mesh, *field, {}, 0.0, options, sink);
    cpu += thread_cpu_seconds() - start;
    if (!r.completed) state.SkipWithError("front stuck");
    tents += r.stats.tents;
  }
  const double iterations = static_cast<double>(state.iterations());
  const double per_iteration = static_cast<double>(tents) / iterations;
  state.counters["ns_per_tent"] = 1e9 * cpu / static_cast<double>(std::max(tents, 1L));
  state.counters["first_ns_per_tent"] =
      1e9 * first_cpu / static_cast<double>(std::max(first_tents, 1L));
  state.counters["tents"] = per_iteration;
  state.counters["vertices"] = mesh.vertex_count();
  state.counters["simplices"] = mesh.simplex_count();
  state.counters["tents/vertex"] = per_iteration / mesh.vertex_count();
  state.counters["peak_MB"] = peak_memory_bytes() / (1024.0 * 1024.0);
  state.SetLabel(progress_mode_name(family.mode));
}

bool want_large(int argc, char** argv) {
  if (const char* env = std::getenv("TENTS_BENCH_LARGE"); env && std::string_view(env) == "1")
    return true;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg.starts_with("--benchmark_filter=") && arg.find("Large") != std::string_view::npos)
      return true;
  }
  return false;
}

void register_cases(bool large) {
  for (const Family& family : families()) {
    for (const long vertices : {1000L, 10000L, 100000L, 1000000L}) {
      const bool is_large = vertices > family.default_max;
      if (vertices > family.large_max || (is_large && !large)) continue;
      const std::string name = std::string(is_large ? "ScalingLarge/" : "Scaling/") + family.name;
      auto* b = benchmark::RegisterBenchmark(name.c_str(),
                                             [&family](benchmark::State& s) { run(s, family); });
      b->Arg(vertices)->Unit(benchmark::kMillisecond);
      // One pitch of a large case is seconds: more would only repeat it.
      if (is_large) b->Iterations(1);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
#ifdef __GLIBC__
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, -1);
#endif
  register_cases(want_large(argc, argv));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
