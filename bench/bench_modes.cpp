// The progress modes (docs/progress-rules.md) on one non-acute mesh: tents per second of
// the pitcher alone, and the one-off cost of the exact per-element boxes. Also the queue:
// the cost per tent of the paper's mode as the mesh grows (it must stay flat: the base is
// taken from an indexed heap, O(log n), not found by a scan).
// Run: build/release/bench/bench_modes --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "tents/field/cone_field.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "tents/support/acute_meshes.hpp"

namespace {

using namespace tents;

struct CountingSink final : TentSink {
  long vertices = 0;
  long add_vertex(std::span<const double>, double, const Cone&) override { return vertices++; }
  void add_tent(const TentView&) override {}
};

// n x n unit squares on [0, 1]^2, each cut along one diagonal: right triangles, not acute.
SpaceMeshData right_triangle_grid(int n) {
  std::vector<double> xy;
  std::vector<int> tri;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      xy.push_back(static_cast<double>(i) / n);
      xy.push_back(static_cast<double>(j) / n);
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      tri.insert(tri.end(), {a, b, d, a, d, c});
    }
  }
  return support::mesh_data(2, xy, tri);
}

void run(benchmark::State& state, const SpaceMeshData& data, ProgressMode mode, double until) {
  const SpaceMesh mesh = SpaceMesh::build(data, MeshOptions{false});
  const auto field = constant_slope_field(1.0);
  PitchOptions options;
  options.end_time = until;
  options.mode = mode;
  long tents = 0;
  for (auto _ : state) {
    CountingSink sink;
    const SlabResult r = pitch_slab(mesh, *field, {}, 0.0, options, sink);
    if (!r.completed) state.SkipWithError("front stuck");
    tents += r.stats.tents;
  }
  state.SetLabel(progress_mode_name(mode));
  state.counters["tents/s"] =
      benchmark::Counter(static_cast<double>(tents), benchmark::Counter::kIsRate);
  state.counters["us/tent"] = benchmark::Counter(
      static_cast<double>(tents) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["tents"] = static_cast<double>(tents) / static_cast<double>(state.iterations());
}

// 100 x 100 squares (20000 triangles), T = 0.2 (about 20 tents per vertex in box mode).
void BM_Modes_RightGrid(benchmark::State& state) {
  const auto mode = static_cast<ProgressMode>(state.range(0));
  run(state, right_triangle_grid(100), mode, 0.2);
}
BENCHMARK(BM_Modes_RightGrid)
    ->Arg(static_cast<int>(ProgressMode::box))
    ->Arg(static_cast<int>(ProgressMode::hybrid))
    ->Arg(static_cast<int>(ProgressMode::erickson))
    ->Arg(static_cast<int>(ProgressMode::ngstents_edge))
    ->Arg(static_cast<int>(ProgressMode::ngstents_vol))
    ->Unit(benchmark::kMillisecond);

// The setup alone: T so close to 0 that every vertex takes one tent.
void BM_Modes_RightGridSetup(benchmark::State& state) {
  const auto mode = static_cast<ProgressMode>(state.range(0));
  run(state, right_triangle_grid(100), mode, 1e-9);
}
BENCHMARK(BM_Modes_RightGridSetup)
    ->Arg(static_cast<int>(ProgressMode::paper))
    ->Arg(static_cast<int>(ProgressMode::box))
    ->Arg(static_cast<int>(ProgressMode::erickson))
    ->Unit(benchmark::kMillisecond);

// The queue: the paper's mode on equilateral patches of n x n rhombi; us/tent should not grow
// with n beyond the heap's log n.
void BM_Queue_PaperPatch(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  run(state, support::equilateral_patch(n, n), ProgressMode::paper, 400.0 / n);
}
BENCHMARK(BM_Queue_PaperPatch)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
