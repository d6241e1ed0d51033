// A solver's use of tents (docs/api.md): build a space mesh from arrays, pitch tent by tent
// through the advancing-front interface with the solver supplying the cone at each apex,
// read each tent, and certify the space-time mesh. Built in the tree (example.api) and
// against the installed package (package.consumer). Exit 0 and "CERTIFIED" on success.

#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include "tents/mesh/space_mesh.hpp"
#include "tents/number/error.hpp"
#include "tents/number/rational.hpp"
#include "tents/pitch/pitcher.hpp"
#include "tents/verify/certify.hpp"

namespace {

// What the solver keeps of each committed tent: enough to solve on it in order.
struct SolverTent {
  int base = -1;
  double bottom = 0.0, top = 0.0;
  long level = 0;
  std::vector<int> elements;
  std::vector<long> dependencies;
};

// The space-time mesh as the pitcher hands it over (the sink's spans are valid during the
// call only, so it copies what it needs).
class Collector final : public tents::TentSink {
 public:
  explicit Collector(int dimension) : dimension_(dimension) {}

  long add_vertex(std::span<const double> x, double t, const tents::Cone& cone) override {
    for (const double xi : x) coordinates.push_back(xi);
    coordinates.push_back(t);
    cones.push_back(cone);
    return static_cast<long>(cones.size()) - 1;
  }

  void add_tent(const tents::TentView& tent) override {
    tents.push_back({tent.base,
                     tent.bottom,
                     tent.top,
                     tent.level,
                     {tent.elements.begin(), tent.elements.end()},
                     {tent.dependencies.begin(), tent.dependencies.end()}});
    simplices.insert(simplices.end(), tent.simplices.begin(), tent.simplices.end());
    for (std::size_t i = 0; i < tent.simplices.size(); i += tent.simplex_size) {
      simplex_tent.push_back(tent.id);
    }
  }

  // The certifier's input: every number is the double the pitcher made, exactly.
  tents::SpaceTimeMeshData mesh_data() const {
    tents::SpaceTimeMeshData data;
    data.file = "solver slab";
    data.space_dimension = dimension_;
    for (const double c : coordinates) data.coordinates.push_back(tents::to_rational(c));
    data.simplices.assign(simplices.begin(), simplices.end());
    data.vertex_lines.assign(cones.size(), 0);
    data.simplex_lines.assign(simplex_tent.size(), 0);
    data.slopes.emplace();
    for (const tents::Cone& c : cones) {
      data.slopes->push_back(tents::to_rational(c.slope) / tents::to_rational(c.speed));
    }
    data.tents = simplex_tent;
    return data;
  }

  std::vector<double> coordinates;  // n + 1 per vertex, time last
  std::vector<tents::Cone> cones;
  std::vector<long> simplices;  // n + 2 per simplex
  std::vector<long> simplex_tent;
  std::vector<SolverTent> tents;

 private:
  int dimension_;
};

// The solver's physics: the slope of the cone at x (a wave that slows away from the centre).
tents::Cone cone_at(std::span<const double> x) {
  const double r2 = x[0] * x[0] + x[1] * x[1];
  return tents::Cone::from_slope(0.5 + 0.25 * r2);
}

int run() {
  // 1. A space mesh from arrays: a hexagon of six (nearly) equilateral triangles.
  const double h = std::sqrt(3.0) / 2.0;
  const std::vector<double> points = {0, 0, 1, 0, 0.5, h, -0.5, h, -1, 0, -0.5, -h, 0.5, -h};
  const std::vector<int> triangles = {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 6, 0, 6, 1};
  tents::SpaceMeshData data;
  data.file = "hexagon";
  data.dimension = 2;
  for (const double p : points) data.coordinates.push_back(tents::to_rational(p));
  data.simplices = triangles;
  data.vertex_lines.assign(points.size() / 2, 0);
  data.simplex_lines.assign(triangles.size() / 3, 0);
  const tents::SpaceMesh mesh = tents::SpaceMesh::build(data, tents::MeshOptions{true});

  // 2. The initial front (flat at t = 0) and the cone every vertex carries there.
  const double end_time = 1.0;
  std::vector<double> times(mesh.vertex_count(), 0.0);
  std::vector<tents::Cone> cones;
  for (int v = 0; v < mesh.vertex_count(); ++v) cones.push_back(cone_at(mesh.point(v)));

  // 3. Tent by tent (Fig. 5): the pitcher proposes a tent from its neighbours' cones; the
  //    solver gives the cone at the apex; the pitcher lowers the apex until the tent is
  //    causal at it too, and commits.
  tents::PitchOptions options;
  options.end_time = end_time;
  Collector sink(mesh.dimension());
  auto pitcher = tents::make_pitcher(mesh, times, cones, options, sink);
  while (auto tent = pitcher->propose()) {
    const tents::Cone cone = cone_at(mesh.point(tent->base));
    if (!pitcher->satisfies(*tent, cone) && !pitcher->adjust(*tent, cone)) {
      pitcher->set_aside(tent->base);
      continue;
    }
    pitcher->commit(*tent, cone);
  }
  if (!pitcher->finished()) {
    std::fprintf(stderr, "the front did not reach t = %g\n", end_time);
    return 1;
  }

  // 4. Each tent: its base vertex, elements, bottom and top times, level, dependencies.
  const tents::PitchStats& stats = pitcher->stats();
  std::printf("%ld tents, %ld simplices, k = %d, %ld levels\n", stats.tents, stats.simplices,
              stats.largest_group, stats.levels);
  const SolverTent& first = sink.tents.front();
  std::printf("tent 0: base %d, t %g -> %g, level %ld, %zu elements, %zu dependencies\n",
              first.base, first.bottom, first.top, first.level, first.elements.size(),
              first.dependencies.size());

  // 5. Certify, independently of the pitcher: coverage of the hexagon from 0 to T, and
  //    k at most the largest star (Lemma 3).
  tents::verify::CertifyOptions certify_options;
  certify_options.domain = data;
  certify_options.t0 = tents::Rational(0);
  certify_options.t1 = tents::to_rational(end_time);
  certify_options.max_group = mesh.largest_star();
  const tents::verify::Certificate certificate =
      tents::verify::certify(sink.mesh_data(), certify_options);
  std::printf("%s: k = %ld, %ld levels, total volume %s\n",
              certificate.certified ? "CERTIFIED" : "NOT CERTIFIED", certificate.k,
              certificate.levels, tents::exact_text(certificate.total_volume).c_str());
  return certificate.certified ? 0 : 1;
}

}  // namespace

int main() {
  try {
    return run();
  } catch (const tents::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.located().c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: internal: %s\n", e.what());
    return 3;
  }
}
