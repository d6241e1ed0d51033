#include "tents/mesh/space_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "tents/mesh/dimension.hpp"
#include "tents/number/error.hpp"
#include "tents/predicates/acute.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents {
namespace {

long line_of(const std::vector<long>& lines, std::size_t i) {
  return i < lines.size() ? lines[i] : 0;
}

template <int Dim>
SimplexPoints<Dim, double> points_of(const SpaceMesh& mesh, int s) {
  SimplexPoints<Dim, double> p{};
  const auto ids = mesh.simplex(s);
  for (int i = 0; i <= Dim; ++i) {
    const auto x = mesh.point(ids[i]);
    for (int j = 0; j < Dim; ++j) p[i][j] = x[j];
  }
  return p;
}

// A facet as its sorted vertex ids, packed into a key.
struct FacetKey {
  std::array<int, 3> ids{-1, -1, -1};
  bool operator==(const FacetKey&) const = default;
};
struct FacetHash {
  std::size_t operator()(const FacetKey& k) const {
    std::size_t h = 1469598103934665603ull;
    for (int id : k.ids) h = (h ^ static_cast<std::size_t>(id + 1)) * 1099511628211ull;
    return h;
  }
};

FacetKey facet_key(std::span<const int> simplex, int omitted) {
  FacetKey key;
  int n = 0;
  for (int i = 0; i < static_cast<int>(simplex.size()); ++i) {
    if (i != omitted) key.ids[n++] = simplex[i];
  }
  // At most three ids: a sorting network (std::sort here trips -Warray-bounds in GCC 12).
  auto order = [&](int i, int j) {
    if (j < n && key.ids[j] < key.ids[i]) std::swap(key.ids[i], key.ids[j]);
  };
  order(0, 1);
  order(1, 2);
  order(0, 1);
  return key;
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

  // Orientation: degenerate simplices are errors, negative ones are flipped.
  with_dimension(dim, [&](auto d) {
    constexpr int Dim = decltype(d)::value;
    for (std::size_t s = 0; s < ns; ++s) {
      const int sign = orientation_sign<Dim>(points_of<Dim>(mesh, static_cast<int>(s)));
      if (sign == 0) {
        throw InputError(data.file, line_of(data.simplex_lines, s),
                         "simplex " + std::to_string(s) + " is degenerate (zero " +
                             (Dim == 1   ? "length"
                              : Dim == 2 ? "area"
                                         : "volume") +
                             ")");
      }
      if (sign < 0) std::swap(mesh.simplices_[s * (dim + 1)], mesh.simplices_[s * (dim + 1) + 1]);
    }
  });

  // Duplicate vertices: equal coordinates, both used.
  {
    std::vector<char> used(nv, 0);
    for (int id : mesh.simplices_) used[id] = 1;
    std::vector<int> order;
    for (std::size_t v = 0; v < nv; ++v) {
      if (used[v]) order.push_back(static_cast<int>(v));
    }
    auto coords = [&](int v) { return mesh.point(v); };
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      const auto pa = coords(a), pb = coords(b);
      return std::lexicographical_compare(pa.begin(), pa.end(), pb.begin(), pb.end());
    });
    for (std::size_t i = 1; i < order.size(); ++i) {
      const auto pa = coords(order[i - 1]), pb = coords(order[i]);
      if (std::equal(pa.begin(), pa.end(), pb.begin())) {
        const int first = std::min(order[i - 1], order[i]);
        const int second = std::max(order[i - 1], order[i]);
        throw InputError(data.file, line_of(data.vertex_lines, second),
                         "vertex " + std::to_string(second) + " duplicates vertex " +
                             std::to_string(first) + " (same coordinates)");
      }
    }
  }

  mesh.build_adjacency();
  mesh.check_facets(data);
  mesh.check_stars(data);

  if (options.require_acute && dim > 1) {
    std::vector<int> bad;
    with_dimension(dim, [&](auto d) {
      constexpr int Dim = decltype(d)::value;
      for (std::size_t s = 0; s < ns; ++s) {
        if (!is_acute<Dim>(points_of<Dim>(mesh, static_cast<int>(s))))
          bad.push_back(static_cast<int>(s));
      }
    });
    if (!bad.empty()) {
      constexpr std::size_t kExamples = 5;
      std::vector<NonAcuteError::Simplex> examples;
      for (std::size_t i = 0; i < std::min(bad.size(), kExamples); ++i) {
        examples.push_back({bad[i], line_of(data.simplex_lines, bad[i]),
                            largest_dihedral_angle_degrees(mesh, bad[i])});
      }
      throw NonAcuteError(data.file, bad.size(), std::move(examples));
    }
  }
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
  boundary_.assign(nv, 0);
}

void SpaceMesh::check_facets(const SpaceMeshData& data) {
  const int dim = dimension_;
  struct Incidence {
    int first_simplex = -1;
    int first_omitted = -1;
    int count = 0;
  };
  std::unordered_map<FacetKey, Incidence, FacetHash> facets;
  facets.reserve(simplices_.size());
  for (int s = 0; s < simplex_count(); ++s) {
    for (int i = 0; i <= dim; ++i) {
      Incidence& inc = facets[facet_key(simplex(s), i)];
      ++inc.count;
      if (inc.count == 1) {
        inc.first_simplex = s;
        inc.first_omitted = i;
        continue;
      }
      if (inc.count > 2) {
        throw InputError(data.file, line_of(data.simplex_lines, s),
                         "non-manifold: a facet of simplex " + std::to_string(s) +
                             " lies in more than two simplices");
      }
      // Two simplices on one facet must lie on opposite sides of it. Both are positively
      // oriented; replacing the omitted vertex of one by the omitted vertex of the other
      // gives a simplex whose orientation is negative iff they are on opposite sides.
      const int other = inc.first_simplex;
      const int apex = simplex(s)[i];
      bool same_side = false;
      with_dimension(dim, [&](auto d) {
        constexpr int Dim = decltype(d)::value;
        SimplexPoints<Dim, double> p = points_of<Dim>(*this, other);
        const auto x = point(apex);
        for (int j = 0; j < Dim; ++j) p[inc.first_omitted][j] = x[j];
        same_side = orientation_sign<Dim>(p) >= 0;
      });
      if (same_side) {
        throw InputError(data.file, line_of(data.simplex_lines, s),
                         "non-conforming: simplices " + std::to_string(other) + " and " +
                             std::to_string(s) + " overlap across a shared facet");
      }
    }
  }
  for (const auto& [key, inc] : facets) {
    if (inc.count == 1) {
      for (int id : key.ids) {
        if (id >= 0) boundary_[id] = 1;
      }
    }
  }
}

void SpaceMesh::check_stars(const SpaceMeshData& data) {
  // The star of every vertex must be connected through facets that contain the vertex;
  // otherwise two pieces of the domain touch at one vertex and the tent is not a ball.
  std::vector<int> component;
  for (int v = 0; v < vertex_count(); ++v) {
    const auto elements = star(v);
    if (elements.size() <= 1) continue;
    component.assign(elements.size(), -1);
    component[0] = 0;
    bool grew = true;
    while (grew) {
      grew = false;
      for (std::size_t a = 0; a < elements.size(); ++a) {
        if (component[a] < 0) continue;
        for (std::size_t b = 0; b < elements.size(); ++b) {
          if (component[b] >= 0) continue;
          int shared = 0;
          for (int x : simplex(elements[a])) {
            for (int y : simplex(elements[b])) shared += (x == y);
          }
          if (shared == dimension_) {
            component[b] = 0;
            grew = true;
          }
        }
      }
    }
    if (std::find(component.begin(), component.end(), -1) != component.end()) {
      throw InputError(data.file, line_of(data.vertex_lines, v),
                       "non-manifold: the simplices around vertex " + std::to_string(v) +
                           " are not connected through facets");
    }
  }
}

void SpaceMesh::compute_sizes() {
  const int dim = dimension_;
  measure_ = 0;
  smallest_height_ = HUGE_VAL;
  largest_edge_ = 0.0;
  largest_star_ = 0;
  for (int v = 0; v < vertex_count(); ++v) {
    largest_star_ = std::max(largest_star_, static_cast<int>(star(v).size()));
  }
  Rational factorial = dim == 1 ? 1 : dim == 2 ? 2 : 6;
  with_dimension(dim, [&](auto d) {
    constexpr int Dim = decltype(d)::value;
    for (int s = 0; s < simplex_count(); ++s) {
      const auto p = points_of<Dim>(*this, s);
      measure_ += orientation_determinant<Rational, Dim>(p) / factorial;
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
      const auto g = scaled_barycentric_gradients<double, Dim>(points_of<Dim>(mesh, s));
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
