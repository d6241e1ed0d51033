// tents.SpaceMesh: a space mesh from NumPy arrays or from a file read by the project's
// readers, validated exactly by the kernel (SpaceMesh::build).

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <tuple>

#include "bindings.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/meshes/space_writer.hpp"
#include "tents/number/error.hpp"
#include "tents/number/rational.hpp"

namespace tents::python {

PySpaceMesh::PySpaceMesh(SpaceMeshData data)
    : data_(std::move(data)),
      mesh_(std::make_shared<const SpaceMesh>(SpaceMesh::build(data_, MeshOptions{false}))) {}

void PySpaceMesh::decide_acute() const {
  if (acute_) return;
  try {
    (void)SpaceMesh::build(data_, MeshOptions{true});
    acute_ = true;
  } catch (const NonAcuteError& e) {
    non_acute_ = std::make_shared<NonAcuteError>(e);
    acute_ = false;
  }
}

bool PySpaceMesh::acute() const {
  decide_acute();
  return *acute_;
}

const NonAcuteError& PySpaceMesh::non_acute_error() const {
  decide_acute();
  if (!non_acute_) throw std::logic_error("non_acute_error() on an acute mesh");
  return *non_acute_;
}

namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

std::vector<Rational> exact_values(const DoubleArray& values, const std::string& name,
                                   const char* what) {
  std::vector<Rational> out;
  out.reserve(static_cast<std::size_t>(values.size()));
  const double* p = values.data();
  for (py::ssize_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(p[i])) {
      throw InputError(name, 0, std::string(what) + " " + std::to_string(i) + " is not finite");
    }
    out.push_back(to_rational(p[i]));
  }
  return out;
}

// points: (vertices, n) or, in 1D, (vertices,); cells: (simplices, n + 1), 0-based.
std::shared_ptr<PySpaceMesh> from_arrays(const DoubleArray& points, const IndexArray& cells,
                                         const std::string& name, const py::object& times,
                                         const py::object& slopes) {
  if (points.ndim() != 1 && points.ndim() != 2) {
    throw InputError(name, 0, "points must be an array of shape (vertices, dimension)");
  }
  const int dimension = points.ndim() == 1 ? 1 : static_cast<int>(points.shape(1));
  if (dimension < 1 || dimension > 3) {
    throw InputError(name, 0,
                     "points have " + std::to_string(dimension) +
                         " coordinates each; a space mesh has 1, 2 or 3");
  }
  if (cells.ndim() != 2 || cells.shape(1) != dimension + 1) {
    throw InputError(name, 0,
                     "cells must be an array of shape (simplices, " +
                         std::to_string(dimension + 1) + ") for " + std::to_string(dimension) +
                         "D points");
  }
  SpaceMeshData data;
  data.file = name;
  data.dimension = dimension;
  data.coordinates = exact_values(points, name, "coordinate");
  const auto vertex_count = static_cast<std::size_t>(points.shape(0));
  data.vertex_lines.assign(vertex_count, 0);
  data.simplex_lines.assign(static_cast<std::size_t>(cells.shape(0)), 0);
  data.simplices.reserve(static_cast<std::size_t>(cells.size()));
  const std::int64_t* c = cells.data();
  for (py::ssize_t i = 0; i < cells.size(); ++i) {
    if (c[i] < 0 || static_cast<std::size_t>(c[i]) >= vertex_count) {
      throw InputError(name, 0,
                       "simplex " + std::to_string(i / (dimension + 1)) + " names vertex " +
                           std::to_string(c[i]) + " of " + std::to_string(vertex_count));
    }
    data.simplices.push_back(static_cast<int>(c[i]));
  }
  for (const auto& [object, target, what] :
       {std::tuple{&times, &data.times, "time"}, std::tuple{&slopes, &data.slopes, "slope"}}) {
    if (object->is_none()) continue;
    const auto values = object->cast<DoubleArray>();
    if (static_cast<std::size_t>(values.size()) != vertex_count) {
      throw InputError(name, 0,
                       std::string("one ") + what + " per vertex expected, got " +
                           std::to_string(values.size()));
    }
    *target = exact_values(values, name, what);
  }
  return std::make_shared<PySpaceMesh>(std::move(data));
}

py::array_t<double> doubles(const std::vector<Rational>& values, py::ssize_t columns) {
  py::array_t<double> out({static_cast<py::ssize_t>(values.size()) / columns, columns});
  double* p = out.mutable_data();
  for (const Rational& v : values) *p++ = nearest_double(v);
  return out;
}

}  // namespace

void bind_space_mesh(py::module_& m) {
  py::class_<PySpaceMesh, std::shared_ptr<PySpaceMesh>>(m, "SpaceMesh",
                                                        R"(A space mesh in 1, 2 or 3 dimensions.

SpaceMesh(points, cells, name="<arrays>", times=None, slopes=None)
  points: (vertices, n) floats (or (vertices,) in 1D); cells: (simplices, n + 1) vertex ids,
  0-based; times: the initial front, one per vertex; slopes: one slope per vertex. Every
  double is the number it is, exactly. Validated by the kernel: raises tents.InputError.)")
      .def(py::init(&from_arrays), py::arg("points"), py::arg("cells"),
           py::arg("name") = "<arrays>", py::arg("times") = py::none(),
           py::arg("slopes") = py::none())
      .def_property_readonly("dimension", [](const PySpaceMesh& s) { return s.mesh().dimension(); })
      .def_property_readonly("vertex_count",
                             [](const PySpaceMesh& s) { return s.mesh().vertex_count(); })
      .def_property_readonly("simplex_count",
                             [](const PySpaceMesh& s) { return s.mesh().simplex_count(); })
      .def_property_readonly(
          "points",
          [](const PySpaceMesh& s) { return doubles(s.data().coordinates, s.data().dimension); })
      .def_property_readonly(
          "cells",
          [](const PySpaceMesh& s) {
            const auto& d = s.data();
            py::array_t<std::int64_t> out({static_cast<py::ssize_t>(d.simplex_count()),
                                           static_cast<py::ssize_t>(d.dimension + 1)});
            std::int64_t* p = out.mutable_data();
            for (const int v : d.simplices) *p++ = v;
            return out;
          })
      .def_property_readonly("times",
                             [](const PySpaceMesh& s) -> py::object {
                               if (!s.data().times) return py::none();
                               return doubles(*s.data().times, 1).attr("ravel")();
                             })
      .def_property_readonly("slopes",
                             [](const PySpaceMesh& s) -> py::object {
                               if (!s.data().slopes) return py::none();
                               return doubles(*s.data().slopes, 1).attr("ravel")();
                             })
      .def_property_readonly("name", [](const PySpaceMesh& s) { return s.data().file; })
      .def_property_readonly(
          "measure", [](const PySpaceMesh& s) { return exact_text(s.mesh().measure()); },
          "The exact measure (length, area, volume) as a decimal or p/q string")
      .def_property_readonly("largest_star",
                             [](const PySpaceMesh& s) { return s.mesh().largest_star(); })
      .def_property_readonly("acute", &PySpaceMesh::acute,
                             "Every simplex acute (all dihedral angles < 90 degrees, exactly)")
      .def(
          "write",
          [](const PySpaceMesh& s, const std::filesystem::path& path) {
            write_space_mesh(s.data(), path.string());
          },
          py::arg("path"), "Through the project's writer: .sm (native) or .msh (Gmsh 4.1)")
      .def("__repr__", [](const PySpaceMesh& s) {
        return "<tents.SpaceMesh " + std::to_string(s.mesh().dimension()) + "D, " +
               std::to_string(s.mesh().vertex_count()) + " vertices, " +
               std::to_string(s.mesh().simplex_count()) + " simplices>";
      });
  m.def(
      "_read_space_mesh",
      [](const std::string& path) { return std::make_shared<PySpaceMesh>(read_space_mesh(path)); },
      py::arg("path"));
}

}  // namespace tents::python
