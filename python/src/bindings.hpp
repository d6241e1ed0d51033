#pragma once
// The compiled part of the Python module (python/README.md): the types the binding files
// share. Everything here is plain C++ over the kernel, the readers/writers and the
// certifier; the pybind11 glue is in the *.cpp files.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tents/mesh/mesh_data.hpp"
#include "tents/mesh/space_mesh.hpp"
#include "tents/pitch/pitcher.hpp"

namespace tents::python {

namespace py = pybind11;

// A space mesh: the exact arrays it was made from (the certifier's domain) and the mesh
// validated by SpaceMesh::build, every check but acuteness (asked on demand).
class PySpaceMesh {
 public:
  explicit PySpaceMesh(SpaceMeshData data);
  const SpaceMeshData& data() const { return data_; }
  const SpaceMesh& mesh() const { return *mesh_; }
  // Whether every simplex is acute (decided exactly, once); when not, the kernel's error.
  bool acute() const;
  const NonAcuteError& non_acute_error() const;

 private:
  void decide_acute() const;
  SpaceMeshData data_;
  std::shared_ptr<const SpaceMesh> mesh_;
  mutable std::optional<bool> acute_;
  mutable std::shared_ptr<NonAcuteError> non_acute_;
};

// A pitched slab, filled by the pitcher through the TentSink interface; the Python arrays
// are views of these vectors (they keep the slab alive). Frozen once pitching is done.
class SlabData final : public TentSink {
 public:
  explicit SlabData(int dimension) : dimension(dimension) {}
  long add_vertex(std::span<const double> x, double t, const Cone& cone) override;
  void add_tent(const TentView& tent) override;

  int dimension;
  // Per space-time vertex.
  std::vector<double> vertices;  // n + 1 each, time last
  std::vector<double> slope, speed;
  std::vector<double> metric;  // n(n+1)/2 each (identity for isotropic cones)
  bool anisotropic = false;
  // Per space-time simplex.
  std::vector<std::int64_t> simplices;  // n + 2 each, positively oriented
  std::vector<std::int64_t> simplex_tent, simplex_level;
  // Per tent.
  std::vector<std::int64_t> tent_base, tent_level, tent_bottom_vertex, tent_top_vertex;
  std::vector<std::int64_t> tent_first_simplex, tent_simplex_count, tent_groups;
  std::vector<double> tent_bottom, tent_top;
  std::vector<std::int64_t> element_offsets{0}, elements;         // CSR
  std::vector<std::int64_t> dependency_offsets{0}, dependencies;  // CSR
  // Largest |gradient of t| over the tents' top faces (doubles, informative; ngstents'
  // MaxSlope).
  double max_slope = 0.0;

  // Set when pitching ends.
  bool completed = false;
  PitchStats stats;
  std::string mode, heuristic, field;
  double start = 0.0, until = 0.0;
  std::vector<double> initial_times;  // empty: flat at start
  std::optional<double> tent_bound;
  long set_aside = 0;
  long apexes_not_proved_largest = 0;
  std::shared_ptr<PySpaceMesh> space;  // the domain
  bool frozen = false;

  long vertex_count() const { return static_cast<long>(slope.size()); }
  long simplex_count() const { return static_cast<long>(simplex_tent.size()); }
  long tent_count() const { return static_cast<long>(tent_base.size()); }
  // The certifier's / writers' input: every number exactly the double it is.
  SpaceTimeMeshData spacetime_data() const;
};

// A Python cone: a number (the slope) or a tents.Cone.
Cone cone_from_python(const py::handle& value, int dimension);

void bind_errors(py::module_& m);
void bind_space_mesh(py::module_& m);
void bind_slab(py::module_& m);
void bind_pitch(py::module_& m);
void bind_certify(py::module_& m);

}  // namespace tents::python
