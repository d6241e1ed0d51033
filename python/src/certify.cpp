// tents.certify: the certifier's verdict and report, as `tents certify --report` writes it
// (the same JSON, as a dict), on a pitched slab or a space-time mesh read from a file.

#include "tents/verify/certify.hpp"

#include <cmath>
#include <sstream>

#include "bindings.hpp"
#include "field_options.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "tents/number/parse.hpp"
#include "tents/number/rational.hpp"

namespace tents::python {

namespace {

using SpaceTimeMesh = std::shared_ptr<SpaceTimeMeshData>;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

Rational number(const std::string& text, const char* name) {
  const auto value = parse_rational(text);
  if (!value) throw InputError(name, 0, "'" + text + "' is not a number (decimal or p/q)");
  return *value;
}

struct CertifyArguments {
  std::shared_ptr<PySpaceMesh> domain;
  std::optional<long> k;
  std::string t0, t1, domain_volume, slope, wave_speed, field, numbers, lipschitz;
  bool weld = true;
};

std::string certify_json(const SpaceTimeMeshData& mesh, const CertifyArguments& args,
                         verify::CertifyOptions options) {
  cli::FieldOptions field;
  field.slope = args.slope;
  field.wave_speed = args.wave_speed;
  field.named = args.field;
  if (field.given()) options.cones = cli::certify_cones(field, mesh);
  if (args.k) {
    if (*args.k < 0) throw InputError("k", 0, "K must be >= 0 (the largest group allowed)");
    options.max_group = *args.k;
  }
  if (args.domain) options.domain = args.domain->data();
  if (!args.t0.empty()) options.t0 = number(args.t0, "t0");
  if (!args.t1.empty()) options.t1 = number(args.t1, "t1");
  if (!args.domain_volume.empty()) {
    const Rational v = number(args.domain_volume, "domain_volume");
    if (v <= 0) throw InputError("domain_volume", 0, "the domain volume must be positive");
    options.domain_volume = v;
  }
  if (!args.lipschitz.empty()) {
    const Rational l = number(args.lipschitz, "lipschitz");
    if (l < 0) throw InputError("lipschitz", 0, "the Lipschitz constant must be >= 0");
    options.lipschitz = l;
  }
  if (args.numbers != "exact" && args.numbers != "double") {
    throw InputError("numbers", 0, "expected 'exact' or 'double', got '" + args.numbers + "'");
  }
  options.numbers_as_doubles = args.numbers == "double";
  options.weld = args.weld;
  verify::Certificate certificate;
  {
    py::gil_scoped_release release;
    certificate = verify::certify(mesh, options);
  }
  std::ostringstream out;
  verify::write_json_report(certificate, out);
  return out.str();
}

CertifyArguments arguments(const py::object& domain, const py::object& k, const std::string& t0,
                           const std::string& t1, const std::string& domain_volume,
                           const std::string& slope, const std::string& wave_speed,
                           const std::string& field, const std::string& numbers, bool weld,
                           const std::string& lipschitz) {
  CertifyArguments a;
  if (!domain.is_none()) a.domain = domain.cast<std::shared_ptr<PySpaceMesh>>();
  if (!k.is_none()) a.k = k.cast<long>();
  a.t0 = t0;
  a.t1 = t1;
  a.domain_volume = domain_volume;
  a.slope = slope;
  a.wave_speed = wave_speed;
  a.field = field;
  a.numbers = numbers;
  a.weld = weld;
  a.lipschitz = lipschitz;
  return a;
}

SpaceTimeMesh from_arrays(const DoubleArray& points, const IndexArray& cells,
                          const py::object& slopes, const py::object& tent_ids,
                          const std::string& name) {
  if (points.ndim() != 2 || points.shape(1) < 2 || points.shape(1) > 4) {
    throw InputError(name, 0, "points must be an array of shape (vertices, n + 1), n = 1-3");
  }
  const int n = static_cast<int>(points.shape(1)) - 1;
  if (cells.ndim() != 2 || cells.shape(1) != n + 2) {
    throw InputError(name, 0,
                     "cells must be an array of shape (simplices, " + std::to_string(n + 2) + ")");
  }
  auto data = std::make_shared<SpaceTimeMeshData>();
  data->file = name;
  data->space_dimension = n;
  const auto nv = static_cast<std::size_t>(points.shape(0));
  for (py::ssize_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points.data()[i])) {
      throw InputError(name, 0, "coordinate " + std::to_string(i) + " is not finite");
    }
    data->coordinates.push_back(to_rational(points.data()[i]));
  }
  for (py::ssize_t i = 0; i < cells.size(); ++i) {
    const std::int64_t v = cells.data()[i];
    if (v < 0 || static_cast<std::size_t>(v) >= nv) {
      throw InputError(name, 0,
                       "simplex " + std::to_string(i / (n + 2)) + " names vertex " +
                           std::to_string(v) + " of " + std::to_string(nv));
    }
    data->simplices.push_back(static_cast<int>(v));
  }
  data->vertex_lines.assign(nv, 0);
  data->simplex_lines.assign(static_cast<std::size_t>(cells.shape(0)), 0);
  if (!slopes.is_none()) {
    const auto s = slopes.cast<DoubleArray>();
    if (static_cast<std::size_t>(s.size()) != nv) {
      throw InputError(name, 0, "one slope per vertex expected, got " + std::to_string(s.size()));
    }
    data->slopes.emplace();
    for (py::ssize_t i = 0; i < s.size(); ++i) {
      if (!std::isfinite(s.data()[i])) throw InputError(name, 0, "a slope is not finite");
      data->slopes->push_back(to_rational(s.data()[i]));
    }
  }
  if (!tent_ids.is_none()) {
    const auto t = tent_ids.cast<IndexArray>();
    if (t.size() != cells.shape(0)) throw InputError(name, 0, "one tent id per simplex expected");
    data->tents = std::vector<long>(t.data(), t.data() + t.size());
  }
  return data;
}

}  // namespace

void bind_certify(py::module_& m) {
  py::class_<SpaceTimeMeshData, SpaceTimeMesh>(
      m, "SpaceTimeMesh",
      R"(A space-time mesh to certify: read by tents.read_spacetime_mesh or made from arrays.

SpaceTimeMesh(points, cells, slopes=None, tent_ids=None, name="<arrays>")
  points: (vertices, n + 1), time last; cells: (simplices, n + 2); slopes: per vertex.)")
      .def(py::init(&from_arrays), py::arg("points"), py::arg("cells"),
           py::arg("slopes") = py::none(), py::arg("tent_ids") = py::none(),
           py::arg("name") = "<arrays>")
      .def_property_readonly("dimension",
                             [](const SpaceTimeMeshData& d) { return d.space_dimension; })
      .def_property_readonly("name", [](const SpaceTimeMeshData& d) { return d.file; })
      .def_property_readonly(
          "vertices",
          [](const SpaceTimeMeshData& d) {
            const py::ssize_t cols = d.space_dimension + 1;
            py::array_t<double> out({static_cast<py::ssize_t>(d.vertex_count()), cols});
            double* p = out.mutable_data();
            for (const Rational& c : d.coordinates) *p++ = nearest_double(c);
            return out;
          })
      .def_property_readonly(
          "simplices",
          [](const SpaceTimeMeshData& d) {
            py::array_t<std::int64_t> out({static_cast<py::ssize_t>(d.simplex_count()),
                                           static_cast<py::ssize_t>(d.space_dimension + 2)});
            std::int64_t* p = out.mutable_data();
            for (const int v : d.simplices) *p++ = v;
            return out;
          })
      .def_property_readonly("slopes",
                             [](const SpaceTimeMeshData& d) -> py::object {
                               if (!d.slopes) return py::none();
                               py::array_t<double> out(static_cast<py::ssize_t>(d.slopes->size()));
                               double* p = out.mutable_data();
                               for (const Rational& s : *d.slopes) *p++ = nearest_double(s);
                               return out;
                             })
      .def_property_readonly("tent_ids", [](const SpaceTimeMeshData& d) -> py::object {
        if (!d.tents) return py::none();
        return py::array_t<std::int64_t>(static_cast<py::ssize_t>(d.tents->size()),
                                         reinterpret_cast<const std::int64_t*>(d.tents->data()));
      });

  m.def("_read_spacetime_mesh", [](const std::string& path) {
    return std::make_shared<SpaceTimeMeshData>(read_spacetime_mesh(path));
  });

  m.def(
      "_certify_mesh",
      [](const SpaceTimeMesh& mesh, const py::object& domain, const py::object& k,
         const std::string& t0, const std::string& t1, const std::string& domain_volume,
         const std::string& slope, const std::string& wave_speed, const std::string& field,
         const std::string& numbers, bool weld, const std::string& lipschitz) {
        return certify_json(*mesh,
                            arguments(domain, k, t0, t1, domain_volume, slope, wave_speed, field,
                                      numbers, weld, lipschitz),
                            {});
      },
      py::arg("mesh"), py::arg("domain"), py::arg("k"), py::arg("t0"), py::arg("t1"),
      py::arg("domain_volume"), py::arg("slope"), py::arg("wave_speed"), py::arg("field"),
      py::arg("numbers"), py::arg("weld"), py::arg("lipschitz"));

  // A slab as `tents pitch --certify` certifies it: with the cones it carries, K = the
  // largest star (Lemma 3) and coverage of the domain it was pitched on, from its initial
  // front to its end.
  m.def(
      "_certify_slab",
      [](const std::shared_ptr<SlabData>& slab, const py::object& k, bool coverage,
         const std::string& numbers) {
        CertifyArguments args;
        args.numbers = numbers;
        args.k = k.is_none() ? std::optional<long>(slab->space->mesh().largest_star())
                             : std::optional<long>(k.cast<long>());
        verify::CertifyOptions options;
        if (coverage) {
          const SpaceMesh& mesh = slab->space->mesh();
          SpaceMeshData domain = slab->space->data();
          domain.coordinates.clear();
          for (int v = 0; v < mesh.vertex_count(); ++v) {
            for (const double x : mesh.point(v)) domain.coordinates.push_back(to_rational(x));
          }
          if (!slab->initial_times.empty()) {
            domain.times = std::vector<Rational>();
            for (const double t : slab->initial_times) domain.times->push_back(to_rational(t));
          } else {
            domain.times.reset();
            options.t0 = to_rational(slab->start);
          }
          options.t1 = to_rational(slab->until);
          options.domain = std::move(domain);
        }
        return certify_json(slab->spacetime_data(), args, std::move(options));
      },
      py::arg("slab"), py::arg("k"), py::arg("coverage"), py::arg("numbers"));
}

}  // namespace tents::python
