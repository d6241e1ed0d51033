// SpaceMesh::build (reading aside: validation, adjacency, exact measure) on large meshes,
// and on the shuffled 4,000-triangle fan whose star check used to be cubic (issue 17).
// Run: build/release/bench/bench_space_mesh

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "tents/mesh/space_mesh.hpp"
#include "tents/support/acute_meshes.hpp"

namespace {

using namespace tents;

// The unit cube lattice, each cube cut into six tetrahedra around its main diagonal (not
// acute: built with require_acute off).
SpaceMeshData kuhn_cubes(int m) {
  std::vector<double> x;
  for (int k = 0; k <= m; ++k) {
    for (int j = 0; j <= m; ++j) {
      for (int i = 0; i <= m; ++i) x.insert(x.end(), {1.0 * i, 1.0 * j, 1.0 * k});
    }
  }
  const auto id = [&](int i, int j, int k) { return (k * (m + 1) + j) * (m + 1) + i; };
  std::vector<int> s;
  const int paths[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < m; ++k) {
    for (int j = 0; j < m; ++j) {
      for (int i = 0; i < m; ++i) {
        for (const auto& path : paths) {
          int c[3] = {i, j, k};
          s.push_back(id(c[0], c[1], c[2]));
          for (const int axis : path) {
            ++c[axis];
            s.push_back(id(c[0], c[1], c[2]));
          }
        }
      }
    }
  }
  return support::mesh_data(3, x, s);
}

void build(benchmark::State& state, const SpaceMeshData& data, bool acute) {
  for (auto _ : state) benchmark::DoNotOptimize(SpaceMesh::build(data, MeshOptions{acute}));
  state.counters["simplices"] = static_cast<double>(data.simplex_count());
}

void BM_Build1D_Interval(benchmark::State& state) {
  build(state, support::interval(200000), true);
}
void BM_Build2D_Lattice(benchmark::State& state) {
  build(state, support::equilateral_patch(300, 300), true);
}
void BM_Build3D_Cubes(benchmark::State& state) {
  build(state, kuhn_cubes(30), false);
}
void BM_Build2D_ShuffledFan(benchmark::State& state) {
  build(state, support::shuffled_fan(static_cast<int>(state.range(0)), 17), true);
}

}  // namespace

BENCHMARK(BM_Build1D_Interval)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Build2D_Lattice)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Build3D_Cubes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Build2D_ShuffledFan)->Arg(1000)->Arg(2000)->Arg(4000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
