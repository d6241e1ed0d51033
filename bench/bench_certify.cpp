// Throughput of the certifier on large tent meshes built directly in memory (no pitcher,
// no reader), so that only certify() is timed.
//
//  - 2D x TIME: the square lattice of m x m vertices with every cell split along its (1,1)
//    diagonal. Colour (i + j) mod 3 is a proper colouring (no edge joins two vertices of one
//    colour, and no triangle holds two), so all vertices of one colour can be pitched at
//    once: in round r the vertices of colour r mod 3 rise to (r + 1) / 8 over their stars.
//    Every front triangle then has times at most 3/8 apart along unit edges, gradient at
//    most 3 sqrt(2) / 8 < 1: all tent tops causal under slope 1, k = 6.
//  - 1D x TIME: leapfrog tents (even vertices, then odd) on a line, each rising 3/4 of the
//    allowed height, k = 2.
// Counters: simplices per second, and the share of predicate decisions that needed the
// exact fallback.

#include <benchmark/benchmark.h>

#include <vector>

#include "tents/verify/certify.hpp"

namespace {

using tents::Rational;
using tents::SpaceTimeMeshData;

struct Builder {
  SpaceTimeMeshData mesh;
  int add_vertex(const std::vector<Rational>& point) {
    mesh.coordinates.insert(mesh.coordinates.end(), point.begin(), point.end());
    mesh.vertex_lines.push_back(0);
    return static_cast<int>(mesh.vertex_lines.size()) - 1;
  }
  void add_simplex(const std::vector<int>& ids) {
    mesh.simplices.insert(mesh.simplices.end(), ids.begin(), ids.end());
    mesh.simplex_lines.push_back(0);
  }
};

SpaceTimeMeshData lattice_tents(long target_simplices) {
  const int m = target_simplices < 100'000 ? 40 : 100;
  Builder b;
  b.mesh.space_dimension = 2;
  std::vector<int> current(m * m);  // the front vertex above each lattice point
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) current[i * m + j] = b.add_vertex({i, j, 0});
  }
  // The six triangles around (i, j) as offsets of their two other corners, counterclockwise.
  const int star[6][4] = {{1, 0, 1, 1},    {1, 1, 0, 1},    {0, 1, -1, 0},
                          {-1, 0, -1, -1}, {-1, -1, 0, -1}, {0, -1, 1, 0}};
  for (int round = 0; static_cast<long>(b.mesh.simplex_lines.size()) < target_simplices; ++round) {
    const Rational time(round + 1, 8);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j) {
        if ((i + j) % 3 != round % 3) continue;
        const int base = current[i * m + j];
        const int apex = b.add_vertex({i, j, time});
        for (const auto& t : star) {
          const int i1 = i + t[0], j1 = j + t[1], i2 = i + t[2], j2 = j + t[3];
          if (i1 < 0 || j1 < 0 || i2 < 0 || j2 < 0 || i1 >= m || j1 >= m || i2 >= m || j2 >= m) {
            continue;
          }
          b.add_simplex({base, apex, current[i1 * m + j1], current[i2 * m + j2]});
        }
        current[i * m + j] = apex;
      }
    }
  }
  return b.mesh;
}

SpaceTimeMeshData leapfrog_tents(long target_simplices) {
  const int n = 1000;  // vertices x = 0..n-1 with spacing 1; slope 1
  Builder b;
  b.mesh.space_dimension = 1;
  std::vector<int> current(n);
  std::vector<Rational> time(n, Rational(0));
  for (int i = 0; i < n; ++i) current[i] = b.add_vertex({i, 0});
  for (int round = 0; static_cast<long>(b.mesh.simplex_lines.size()) < target_simplices; ++round) {
    for (int i = round % 2; i < n; i += 2) {
      // Neighbours are one higher than this vertex (or level, in round 0); rise to 3/4 of
      // the causal height above the lower neighbour: the faces have slope below 1.
      Rational lowest = i > 0 ? time[i - 1] : time[i + 1];
      if (i + 1 < n && time[i + 1] < lowest) lowest = time[i + 1];
      const Rational apex_time = lowest + Rational(3, 4);
      const int apex = b.add_vertex({i, apex_time});
      if (i > 0) b.add_simplex({current[i - 1], current[i], apex});
      if (i + 1 < n) b.add_simplex({current[i], current[i + 1], apex});
      current[i] = apex;
      time[i] = apex_time;
    }
  }
  return b.mesh;
}

void run(benchmark::State& state, const SpaceTimeMeshData& mesh) {
  tents::verify::CertifyOptions options;
  options.cones = {tents::verify::ExactCone::from_slope(Rational(1))};
  tents::verify::Certificate certificate;
  for (auto _ : state) {
    certificate = tents::verify::certify(mesh, options);
    benchmark::DoNotOptimize(certificate.certified);
  }
  if (!certificate.certified) state.SkipWithError("the benchmark mesh did not certify");
  const double decisions =
      static_cast<double>(certificate.filter_decisions + certificate.exact_decisions);
  state.counters["simplices"] = static_cast<double>(mesh.simplex_count());
  state.counters["simplices_per_second"] = benchmark::Counter(
      static_cast<double>(mesh.simplex_count()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  state.counters["exact_share"] =
      decisions > 0 ? static_cast<double>(certificate.exact_decisions) / decisions : 0.0;
  state.counters["k"] = static_cast<double>(certificate.k);
  state.counters["levels"] = static_cast<double>(certificate.levels);
}

void BM_CertifyLattice2D(benchmark::State& state) {
  const SpaceTimeMeshData mesh = lattice_tents(state.range(0));
  run(state, mesh);
}

void BM_CertifyLeapfrog1D(benchmark::State& state) {
  const SpaceTimeMeshData mesh = leapfrog_tents(state.range(0));
  run(state, mesh);
}

BENCHMARK(BM_CertifyLattice2D)->Arg(10'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CertifyLeapfrog1D)->Arg(10'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
