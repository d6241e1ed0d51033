// Pitching throughput (tents per second, one core) and the cost of exact decisions against
// plain doubles. Run: build/bench/bench_pitch --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "tents/field/cone_field.hpp"
#include "tents/number/sign.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "tents/predicates/causal_face.hpp"
#include "tents/support/acute_meshes.hpp"

namespace {

using namespace tents;

// Counts what it is given and keeps nothing: measures the pitcher alone.
struct CountingSink final : TentSink {
  long vertices = 0;
  long simplices = 0;
  long add_vertex(std::span<const double>, double, const Cone&) override { return vertices++; }
  void add_tent(const TentView& tent) override {
    simplices += static_cast<long>(tent.simplices.size()) / tent.simplex_size;
  }
};

void pitch_benchmark(benchmark::State& state, const SpaceMeshData& data, double until,
                     Heuristic heuristic) {
  const SpaceMesh mesh = SpaceMesh::build(data, {});
  const auto field = constant_slope_field(1.0);
  PitchOptions options;
  options.end_time = until;
  options.heuristic = heuristic;
  long tents = 0;
  filter_stats() = {};
  for (auto _ : state) {
    CountingSink sink;
    const SlabResult r = pitch_slab(mesh, *field, {}, 0.0, options, sink);
    if (!r.completed) state.SkipWithError("front stuck");
    tents += r.stats.tents;
  }
  const FilterStats f = filter_stats();
  state.counters["tents/s"] =
      benchmark::Counter(static_cast<double>(tents), benchmark::Counter::kIsRate);
  state.counters["tents"] = static_cast<double>(tents) / static_cast<double>(state.iterations());
  const double per_tent = 1.0 / static_cast<double>(tents);
  state.counters["decisions/tent"] =
      static_cast<double>(f.needed_exact + f.decided_by_filter) * per_tent;
  state.counters["exact/tent"] = static_cast<double>(f.needed_exact) * per_tent;
  state.counters["exact_share"] = static_cast<double>(f.needed_exact) /
                                  static_cast<double>(f.needed_exact + f.decided_by_filter + 1);
}

void BM_Pitch1D(benchmark::State& state) {
  pitch_benchmark(state, support::interval(10000), 20.0 / 10000, Heuristic::lowest_node);
}
void BM_Pitch2D_LowestNode(benchmark::State& state) {
  pitch_benchmark(state, support::equilateral_patch(100, 100), 10.0, Heuristic::lowest_node);
}
void BM_Pitch2D_LowestApex(benchmark::State& state) {
  pitch_benchmark(state, support::equilateral_patch(100, 100), 10.0, Heuristic::lowest_apex);
}
void BM_Pitch3D_IcosahedralStar(benchmark::State& state) {
  pitch_benchmark(state, support::icosahedral_star(), 100.0, Heuristic::lowest_node);
}
// The same meshes scaled by 2^k in space and time (the same geometry: the slope is a ratio,
// so the tents are the same): the filters must decide as often at any scale. Compare the
// time per tent and exact_share between k = 0 and the scaled runs.
SpaceMeshData scaled(SpaceMeshData data, int k) {
  const Rational factor = to_rational(std::ldexp(1.0, k));
  for (Rational& x : data.coordinates) x *= factor;
  return data;
}
void pitch_scaled_benchmark(benchmark::State& state, const SpaceMeshData& data, double until,
                            Heuristic heuristic) {
  const int k = static_cast<int>(state.range(0));
  state.SetLabel("scale 2^" + std::to_string(k));
  pitch_benchmark(state, scaled(data, k), std::ldexp(until, k), heuristic);
  state.counters["us/tent"] =
      benchmark::Counter(state.counters["tents"] * static_cast<double>(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
void BM_Pitch2D_LowestApex_Scaled(benchmark::State& state) {
  pitch_scaled_benchmark(state, support::equilateral_patch(20, 20), 10.0, Heuristic::lowest_apex);
}
void BM_Pitch3D_IcosahedralStar_Scaled(benchmark::State& state) {
  pitch_scaled_benchmark(state, support::icosahedral_star(), 100.0, Heuristic::lowest_apex);
}
// 2^997 is about 1.3e300.
BENCHMARK(BM_Pitch2D_LowestApex_Scaled)->Arg(0)->Arg(997)->Arg(-997)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Pitch3D_IcosahedralStar_Scaled)
    ->Arg(0)
    ->Arg(500)
    ->Arg(-500)
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_Pitch1D)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Pitch2D_LowestNode)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Pitch2D_LowestApex)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Pitch3D_IcosahedralStar)->Unit(benchmark::kMillisecond);

// One causality decision of a 2D x TIME face at three cones: filtered-exact vs plain doubles.
FaceCoordinates<2, double> sample_face(int i) {
  const double shift = 1e-3 * (i % 97);
  return {{{{0.1 + shift, 0.3}, {0.8 + shift, 0.35}, {0.4 + shift, -0.5}}},
          {0.3, 0.5, 0.9 + shift}};
}
const Cone kCones[3] = {Cone::from_slope(0.9), Cone::from_slope(0.9), Cone::from_slope(0.9)};

void BM_FaceCausal_Exact(benchmark::State& state) {
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(face_is_causal<2, double, double>(sample_face(i++), kCones));
  }
}
void BM_FaceCausal_PlainDouble(benchmark::State& state) {
  int i = 0;
  for (auto _ : state) {
    const auto g = face_gradient<double, 2>(sample_face(i++));
    bool causal = g.det != 0.0;
    for (const Cone& c : kCones) causal = causal && cone_margin(g, c) >= 0.0;
    benchmark::DoNotOptimize(causal);
  }
}
BENCHMARK(BM_FaceCausal_Exact);
BENCHMARK(BM_FaceCausal_PlainDouble);

}  // namespace

BENCHMARK_MAIN();
