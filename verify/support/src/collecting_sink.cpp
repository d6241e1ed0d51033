#include "tents/support/collecting_sink.hpp"

#include "tents/mesh/dimension.hpp"
#include "tents/number/rational.hpp"
#include "tents/predicates/causal_face.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents::support {

long CollectingSink::add_vertex(std::span<const double> x, double t, const Cone& cone) {
  if (dimension == 0) dimension = static_cast<int>(x.size());
  std::vector<double> p(x.begin(), x.end());
  p.push_back(t);
  vertices.push_back(std::move(p));
  cones.push_back(cone);
  return static_cast<long>(vertices.size()) - 1;
}

void CollectingSink::add_tent(const TentView& tent) {
  for (std::size_t i = 0; i < tent.simplices.size(); i += tent.simplex_size) {
    simplices.emplace_back(tent.simplices.begin() + static_cast<long>(i),
                           tent.simplices.begin() + static_cast<long>(i) + tent.simplex_size);
    simplex_tent.push_back(tent.id);
  }
  tent_elements.emplace_back(tent.elements.begin(), tent.elements.end());
  tent_dependencies.emplace_back(tent.dependencies.begin(), tent.dependencies.end());
  tent_level.push_back(tent.level);
  tent_size.push_back(static_cast<int>(tent.simplices.size()) / tent.simplex_size);
  TentView copy = tent;
  copy.elements = {};
  copy.dependencies = {};
  copy.simplices = {};
  tents.push_back(copy);
}

int CollectingSink::orientation(std::size_t s) const {
  return with_dimension(dimension, [&](auto d) {
    constexpr int Dim = decltype(d)::value;
    SimplexPoints<Dim + 1, double> p{};
    for (int i = 0; i <= Dim + 1; ++i) {
      for (int j = 0; j <= Dim; ++j) p[i][j] = vertices[simplices[s][i]][j];
    }
    return orientation_sign<Dim + 1>(p);
  });
}

bool CollectingSink::causal(const std::vector<long>& face) const {
  return with_dimension(dimension, [&](auto d) {
    constexpr int Dim = decltype(d)::value;
    FaceCoordinates<Dim, double> f{};
    std::vector<Cone> c;
    for (int i = 0; i <= Dim; ++i) {
      for (int j = 0; j < Dim; ++j) f.space[i][j] = vertices[face[i]][j];
      f.time[i] = vertices[face[i]][Dim];
      c.push_back(cones[face[i]]);
    }
    return face_is_causal<Dim, double, double>(f, c);
  });
}

bool CollectingSink::vertical(const std::vector<long>& face) const {
  for (std::size_t a = 0; a < face.size(); ++a) {
    for (std::size_t b = a + 1; b < face.size(); ++b) {
      bool same = true;
      for (int j = 0; j < dimension; ++j)
        same = same && vertices[face[a]][j] == vertices[face[b]][j];
      if (same) return true;
    }
  }
  return false;
}

SpaceTimeMeshData to_spacetime_data(const CollectingSink& sink, const std::string& file) {
  SpaceTimeMeshData out;
  out.file = file;
  out.space_dimension = sink.dimension;
  const int n = sink.dimension;
  for (const auto& v : sink.vertices) {
    for (double x : v) out.coordinates.push_back(to_rational(x));
  }
  out.vertex_lines.assign(sink.vertices.size(), 0);
  for (const auto& s : sink.simplices) {
    for (long id : s) out.simplices.push_back(static_cast<int>(id));
  }
  out.simplex_lines.assign(sink.simplices.size(), 0);

  bool anisotropic = false;
  std::vector<Rational> slopes;
  for (const Cone& c : sink.cones) {
    // speed^2 g^T M g <= slope^2 is g^T M g <= (slope / speed)^2: one exact rational.
    slopes.push_back(to_rational(c.slope) / to_rational(c.speed));
    anisotropic = anisotropic || !c.isotropic;
  }
  out.slopes = std::move(slopes);
  if (anisotropic) {
    // The first n(n+1)/2 packed entries of the 3x3 metric are the n x n metric.
    const std::size_t packed = static_cast<std::size_t>(n * (n + 1) / 2);
    std::vector<Rational> metrics;
    for (const Cone& c : sink.cones) {
      for (std::size_t i = 0; i < packed; ++i) {
        const Cone identity;
        metrics.push_back(to_rational(c.isotropic ? identity.metric[i] : c.metric[i]));
      }
    }
    out.metrics = std::move(metrics);
  }
  std::vector<long> tents(sink.simplex_tent.begin(), sink.simplex_tent.end());
  out.tents = std::move(tents);
  return out;
}

}  // namespace tents::support
