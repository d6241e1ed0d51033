#pragma once
// The space mesh: vertices in R^n (n = 1, 2, 3), simplices, vertex stars, neighbours and
// boundary vertices. Built from reader output and validated exactly; every simplex is
// stored positively oriented (tents/predicates/orientation.hpp).

#include <span>
#include <string>
#include <vector>

#include "tents/mesh/mesh_data.hpp"
#include "tents/number/error.hpp"
#include "tents/number/rational.hpp"

namespace tents {

// SpaceMesh::build with require_acute on a mesh with non-acute simplices: the facts, so that
// a caller can say what to do about it (the kernel does not know how it is being driven).
class NonAcuteError : public InputError {
 public:
  struct Simplex {
    int index = -1;
    long line = 0;  // 0 when the reader gave none
    double largest_angle_degrees = 0.0;
  };
  // examples: the first few of the `count` non-acute simplices (at least one).
  NonAcuteError(std::string file, std::size_t count, std::vector<Simplex> examples);
  std::size_t count() const { return count_; }
  const std::vector<Simplex>& examples() const { return examples_; }
  // The message with `advice` after the requirement and before the list, so that a bounded
  // message (printable_message) keeps it and cuts the list instead: "N simplices are not
  // acute (the paper's algorithm needs every dihedral angle < 90 degrees; ADVICE): ...".
  std::string message(const std::string& advice) const;

 private:
  static std::string describe(std::size_t count, const std::vector<Simplex>& examples,
                              const std::string& advice);
  std::size_t count_;
  std::vector<Simplex> examples_;
};

struct MeshOptions {
  // The paper's mode: every element must be acute (all dihedral angles < 90 degrees).
  bool require_acute = true;
};

class SpaceMesh {
 public:
  // Validates and builds; throws tents::InputError naming the file and the line of the
  // offending vertex or simplex for: a dimension other than 1-3, indices out of range,
  // coordinates outside the double range, duplicate vertices, degenerate simplices, a facet
  // in more than two simplices or two simplices on the same side of a facet
  // (non-conforming), a vertex whose star is not connected through facets (non-manifold),
  // a mesh that is not embedded (simplices winding other than once around an interior
  // vertex in 2D or edge in 3D, two simplices overlapping without sharing a facet), and,
  // with require_acute, non-acute simplices (NonAcuteError: how many, and the first few
  // with their largest angles). The checks are src/mesh/space_mesh_validation.hpp.
  static SpaceMesh build(const SpaceMeshData& data, const MeshOptions& options);

  int dimension() const { return dimension_; }
  int vertex_count() const { return static_cast<int>(coordinates_.size()) / dimension_; }
  int simplex_count() const { return static_cast<int>(simplices_.size()) / (dimension_ + 1); }
  std::span<const double> point(int v) const {
    return {coordinates_.data() + static_cast<std::size_t>(v) * dimension_,
            static_cast<std::size_t>(dimension_)};
  }
  std::span<const int> simplex(int s) const {
    return {simplices_.data() + static_cast<std::size_t>(s) * (dimension_ + 1),
            static_cast<std::size_t>(dimension_ + 1)};
  }
  // Simplices that contain v.
  std::span<const int> star(int v) const { return slice(star_offsets_, star_, v); }
  // Vertices that share an edge with v.
  std::span<const int> neighbours(int v) const { return slice(neighbour_offsets_, neighbours_, v); }
  bool on_boundary(int v) const { return boundary_[v] != 0; }
  // A vertex in no simplex (allowed in Gmsh files): it gets no tent.
  bool active(int v) const { return !star(v).empty(); }
  int local_index(int s, int v) const;
  // Exact measure (length, area, volume) of the whole mesh.
  const Rational& measure() const { return measure_; }
  // Smallest height of a simplex over its facets, largest edge length (doubles, for bounds).
  double smallest_height() const { return smallest_height_; }
  double largest_edge() const { return largest_edge_; }
  int largest_star() const { return largest_star_; }
  const std::string& file() const { return file_; }
  // The file's line of vertex v / simplex s (for messages), 0 when the reader gave none.
  long vertex_line(int v) const { return line_at(vertex_lines_, v); }
  long simplex_line(int s) const { return line_at(simplex_lines_, s); }

 private:
  static std::span<const int> slice(const std::vector<int>& offsets, const std::vector<int>& items,
                                    int v) {
    return {items.data() + offsets[v], static_cast<std::size_t>(offsets[v + 1] - offsets[v])};
  }
  static long line_at(const std::vector<long>& lines, int i) {
    return i >= 0 && static_cast<std::size_t>(i) < lines.size() ? lines[i] : 0;
  }
  void build_adjacency();
  // Boundary vertices: those of facets in one simplex (`across`: the neighbour across each
  // facet, from the validation).
  void mark_boundary(const std::vector<int>& across);
  void compute_sizes();

  std::string file_;
  std::vector<long> vertex_lines_, simplex_lines_;
  int dimension_ = 0;
  std::vector<double> coordinates_;
  std::vector<int> simplices_;
  std::vector<int> star_offsets_, star_;
  std::vector<int> neighbour_offsets_, neighbours_;
  std::vector<char> boundary_;
  Rational measure_;
  double smallest_height_ = 0.0;
  double largest_edge_ = 0.0;
  int largest_star_ = 0;
};

// The largest dihedral angle of simplex s, in degrees (doubles; for messages and reports).
double largest_dihedral_angle_degrees(const SpaceMesh& mesh, int s);

}  // namespace tents
