#include "tents/mesh/space_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "space_mesh_measure.hpp"
#include "space_mesh_validation.hpp"
#include "tents/mesh/dimension.hpp"
#include "tents/number/error.hpp"
#include "tents/predicates/acute.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents {
namespace {

long line_of(const std::vector<long>& lines, std::size_t i) {
  return i < lines.size() ? lines[i] : 0;
}

}  // namespace

NonAcuteError::NonAcuteError(std::string file, std::size_t count, std::vector<Simplex> examples)
    : InputError(std::move(file), examples.empty() ? 0 : examples.front().line,
                 describe(count, examples, "")),
      count_(count),
      examples_(std::move(examples)) {}

std::string NonAcuteError::message(const std::string& advice) const {
  return describe(count_, examples_, advice);
}

std::string NonAcuteError::describe(std::size_t count, const std::vector<Simplex>& examples,
                                    const std::string& advice) {
  std::ostringstream out;
  out.precision(10);
  out << count << (count == 1 ? " simplex is" : " simplices are")
      << " not acute (the paper's algorithm needs every dihedral angle < 90 degrees"
      << (advice.empty() ? "" : "; ") << advice << "):";
  for (std::size_t i = 0; i < examples.size(); ++i) {
    const Simplex& s = examples[i];
    out << " simplex " << s.index << " (line " << s.line << ", largest angle "
        << s.largest_angle_degrees << " deg)" << (i + 1 < examples.size() ? "," : "");
  }
  if (count > examples.size()) out << ", ...";
  return out.str();
}

int SpaceMesh::local_index(int s, int v) const {
  const auto ids = simplex(s);
  for (int i = 0; i < static_cast<int>(ids.size()); ++i) {
    if (ids[i] == v) return i;
  }
  return -1;
}

SpaceMesh SpaceMesh::build(const SpaceMeshData& data, const MeshOptions& options) {
  SpaceMesh mesh;
  mesh.file_ = data.file;
  mesh.vertex_lines_ = data.vertex_lines;
  mesh.simplex_lines_ = data.simplex_lines;
  const int dim = data.dimension;
  if (dim < 1 || dim > 3) {
    throw InputError(data.file, 0, "space dimension must be 1, 2 or 3, not " + std::to_string(dim));
  }
  mesh.dimension_ = dim;
  const std::size_t nv = data.vertex_count();
  const std::size_t ns = data.simplex_count();
  if (data.coordinates.size() != nv * dim || data.simplices.size() != ns * (dim + 1)) {
    throw InputError(data.file, 0, "internal: reader produced inconsistent array sizes");
  }
  if (ns == 0)
    throw InputError(data.file, 0,
                     "the mesh has no " + std::string(dim == 1   ? "segments"
                                                      : dim == 2 ? "triangles"
                                                                 : "tetrahedra"));

  mesh.coordinates_.resize(nv * dim);
  for (std::size_t i = 0; i < nv * dim; ++i) {
    const double x = nearest_double(data.coordinates[i]);
    if (!std::isfinite(x)) {
      throw InputError(data.file, line_of(data.vertex_lines, i / dim),
                       "coordinate outside the range of doubles");
    }
    mesh.coordinates_[i] = x;
  }
  mesh.simplices_.assign(data.simplices.begin(), data.simplices.end());
  for (std::size_t s = 0; s < ns; ++s) {
    for (int i = 0; i <= dim; ++i) {
      const int id = mesh.simplices_[s * (dim + 1) + i];
      if (id < 0 || static_cast<std::size_t>(id) >= nv) {
        throw InputError(data.file, line_of(data.simplex_lines, s),
                         "vertex index " + std::to_string(id) + " out of range (the mesh has " +
                             std::to_string(nv) + " vertices)");
      }
    }
  }

  // The checks, in this order: each relies on those before it (space_mesh_validation.hpp).
  for (const int s : mesh_validation::check_orientation(mesh)) {
    std::swap(mesh.simplices_[s * (dim + 1)], mesh.simplices_[s * (dim + 1) + 1]);
  }
  mesh_validation::check_duplicate_vertices(mesh);
  mesh.build_adjacency();
  const std::vector<int> across = mesh_validation::check_conforming_facets(mesh);
  mesh.mark_boundary(across);
  mesh_validation::check_manifold_stars(mesh, across);
  mesh_validation::check_embedding(mesh, across);
  if (options.require_acute) mesh_validation::check_acute(mesh);
  mesh.compute_sizes();
  return mesh;
}

void SpaceMesh::build_adjacency() {
  const int nv = vertex_count();
  const int ns = simplex_count();
  star_offsets_.assign(nv + 1, 0);
  for (int id : simplices_) ++star_offsets_[id + 1];
  std::partial_sum(star_offsets_.begin(), star_offsets_.end(), star_offsets_.begin());
  star_.resize(simplices_.size());
  std::vector<int> fill(star_offsets_.begin(), star_offsets_.end() - 1);
  for (int s = 0; s < ns; ++s) {
    for (int id : simplex(s)) star_[fill[id]++] = s;
  }
  neighbour_offsets_.assign(nv + 1, 0);
  neighbours_.clear();
  std::vector<int> scratch;
  for (int v = 0; v < nv; ++v) {
    scratch.clear();
    for (int s : star(v)) {
      for (int id : simplex(s)) {
        if (id != v) scratch.push_back(id);
      }
    }
    std::sort(scratch.begin(), scratch.end());
    scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
    neighbours_.insert(neighbours_.end(), scratch.begin(), scratch.end());
    neighbour_offsets_[v + 1] = static_cast<int>(neighbours_.size());
  }
}

void SpaceMesh::mark_boundary(const std::vector<int>& across) {
  const int dim = dimension_;
  boundary_.assign(vertex_count(), 0);
  for (int s = 0; s < simplex_count(); ++s) {
    for (int i = 0; i <= dim; ++i) {
      if (across[static_cast<std::size_t>(s) * (dim + 1) + i] >= 0) continue;
      for (int j = 0; j <= dim; ++j) {
        if (j != i) boundary_[simplex(s)[j]] = 1;
      }
    }
  }
}

void SpaceMesh::compute_sizes() {
  const int dim = dimension_;
  smallest_height_ = HUGE_VAL;
  largest_edge_ = 0.0;
  largest_star_ = 0;
  for (int v = 0; v < vertex_count(); ++v) {
    largest_star_ = std::max(largest_star_, static_cast<int>(star(v).size()));
  }
  measure_ = mesh_measure::exact_measure(*this);
  with_dimension(dim, [&](auto d) {
    constexpr int Dim = decltype(d)::value;
    for (int s = 0; s < simplex_count(); ++s) {
      const auto p = mesh_validation::simplex_points<Dim>(*this, s);
      const auto g = scaled_barycentric_gradients<double, Dim>(p);
      const double det = orientation_determinant<double, Dim>(p);
      for (int i = 0; i <= Dim; ++i) {
        double norm2 = 0.0;
        for (int j = 0; j < Dim; ++j) norm2 += g[i][j] * g[i][j];
        // height over the facet opposite i = 1 / |grad lambda_i| = det / |adj column|
        smallest_height_ = std::min(smallest_height_, std::fabs(det) / std::sqrt(norm2));
        for (int k = i + 1; k <= Dim; ++k) {
          double len2 = 0.0;
          for (int j = 0; j < Dim; ++j) len2 += (p[i][j] - p[k][j]) * (p[i][j] - p[k][j]);
          largest_edge_ = std::max(largest_edge_, std::sqrt(len2));
        }
      }
    }
  });
}

double largest_dihedral_angle_degrees(const SpaceMesh& mesh, int s) {
  return with_dimension(mesh.dimension(), [&](auto d) -> double {
    constexpr int Dim = decltype(d)::value;
    if constexpr (Dim == 1) {
      return 0.0;
    } else {
      const auto g =
          scaled_barycentric_gradients<double, Dim>(mesh_validation::simplex_points<Dim>(mesh, s));
      double largest = 0.0;
      for (int i = 0; i <= Dim; ++i) {
        for (int j = i + 1; j <= Dim; ++j) {
          double dot = 0, ni = 0, nj = 0;
          for (int k = 0; k < Dim; ++k) {
            dot += g[i][k] * g[j][k];
            ni += g[i][k] * g[i][k];
            nj += g[j][k] * g[j][k];
          }
          const double cosine = std::clamp(-dot / std::sqrt(ni * nj), -1.0, 1.0);
          largest = std::max(largest, std::acos(cosine) * 180.0 / M_PI);
        }
      }
      return largest;
    }
  });
}

}  // namespace tents
