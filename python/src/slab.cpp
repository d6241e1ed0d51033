// tents.Slab: a pitched slab as NumPy views of the pitcher's output (no copies), the tents
// one by one, and the project's writers.

#include <algorithm>
#include <array>
#include <cmath>

#include "bindings.hpp"
#include "tents/meshes/spacetime_writer.hpp"
#include "tents/number/error.hpp"
#include "tents/number/rational.hpp"
#include "tents/pitch/progress_mode.hpp"

namespace tents::python {

namespace {

// |grad t| of the plane through n + 1 points (x, t) in R^n x R, by Gaussian elimination
// with partial pivoting in doubles (for MaxSlope only: no decision rests on it); 0 when the
// projection is degenerate.
double gradient_norm(int n, const std::array<const double*, 4>& p) {
  double a[3][4] = {};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) a[i][j] = p[i + 1][j] - p[0][j];
    a[i][n] = p[i + 1][n] - p[0][n];
  }
  for (int c = 0; c < n; ++c) {
    int pivot = c;
    for (int r = c + 1; r < n; ++r) {
      if (std::abs(a[r][c]) > std::abs(a[pivot][c])) pivot = r;
    }
    if (a[pivot][c] == 0.0) return 0.0;
    std::swap(a[c], a[pivot]);
    for (int r = 0; r < n; ++r) {
      if (r == c) continue;
      const double f = a[r][c] / a[c][c];
      for (int j = c; j <= n; ++j) a[r][j] -= f * a[c][j];
    }
  }
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += (a[i][n] / a[i][i]) * (a[i][n] / a[i][i]);
  return std::sqrt(sum);
}

}  // namespace

long SlabData::add_vertex(std::span<const double> x, double t, const Cone& cone) {
  vertices.insert(vertices.end(), x.begin(), x.end());
  vertices.push_back(t);
  slope.push_back(cone.slope);
  speed.push_back(cone.speed);
  const int packed = dimension * (dimension + 1) / 2;
  metric.insert(metric.end(), cone.metric.begin(), cone.metric.begin() + packed);
  anisotropic = anisotropic || !cone.isotropic;
  return vertex_count() - 1;
}

void SlabData::add_tent(const TentView& tent) {
  const long first = simplex_count();
  simplices.insert(simplices.end(), tent.simplices.begin(), tent.simplices.end());
  const long count = static_cast<long>(tent.simplices.size()) / tent.simplex_size;
  simplex_tent.insert(simplex_tent.end(), count, tent.id);
  simplex_level.insert(simplex_level.end(), count, tent.level);
  tent_base.push_back(tent.base);
  tent_level.push_back(tent.level);
  tent_bottom.push_back(tent.bottom);
  tent_top.push_back(tent.top);
  tent_bottom_vertex.push_back(tent.bottom_vertex);
  tent_top_vertex.push_back(tent.top_vertex);
  tent_first_simplex.push_back(first);
  tent_simplex_count.push_back(count);
  tent_groups.push_back(tent.groups);
  elements.insert(elements.end(), tent.elements.begin(), tent.elements.end());
  element_offsets.push_back(static_cast<std::int64_t>(elements.size()));
  dependencies.insert(dependencies.end(), tent.dependencies.begin(), tent.dependencies.end());
  dependency_offsets.push_back(static_cast<std::int64_t>(dependencies.size()));
  // The top faces: each simplex without the tent's bottom vertex.
  const int n = dimension;
  for (std::size_t i = 0; i < tent.simplices.size(); i += tent.simplex_size) {
    const auto s = tent.simplices.subspan(i, tent.simplex_size);
    if (std::find(s.begin(), s.end(), tent.bottom_vertex) == s.end()) continue;
    std::array<const double*, 4> face{};
    int k = 0;
    for (const long v : s) {
      if (v != tent.bottom_vertex) face[k++] = vertices.data() + v * (n + 1);
    }
    max_slope = std::max(max_slope, gradient_norm(n, face));
  }
}

SpaceTimeMeshData SlabData::spacetime_data() const {
  SpaceTimeMeshData data;
  data.file = "<slab>";
  data.space_dimension = dimension;
  data.coordinates.reserve(vertices.size());
  for (const double c : vertices) data.coordinates.push_back(to_rational(c));
  data.simplices.assign(simplices.begin(), simplices.end());
  data.vertex_lines.assign(static_cast<std::size_t>(vertex_count()), 0);
  data.simplex_lines.assign(static_cast<std::size_t>(simplex_count()), 0);
  data.slopes.emplace();
  for (long v = 0; v < vertex_count(); ++v) {
    data.slopes->push_back(to_rational(slope[v]) / to_rational(speed[v]));
  }
  if (anisotropic) {
    data.metrics.emplace();
    for (const double m : metric) data.metrics->push_back(to_rational(m));
  }
  data.tents = std::vector<long>(simplex_tent.begin(), simplex_tent.end());
  return data;
}

namespace {

// A read-only view of `values` that keeps `owner` (the Python slab) alive.
template <class T>
py::array view(const std::vector<T>& values, std::vector<py::ssize_t> shape,
               const py::object& owner) {
  py::array out(py::dtype::of<T>(), std::move(shape), {}, values.data(), owner);
  py::detail::array_proxy(out.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return out;
}

struct TentRecord {
  long id;
  const SlabData* slab;
};

template <class T>
std::vector<T> csr_row(const std::vector<std::int64_t>& offsets, const std::vector<T>& items,
                       long i) {
  return {items.begin() + offsets[i], items.begin() + offsets[i + 1]};
}

py::dict stats_dict(const SlabData& s) {
  py::dict d;
  d["completed"] = s.completed;
  d["dimension"] = s.dimension;
  d["mode"] = s.mode;
  d["heuristic"] = s.heuristic;
  d["field"] = s.field;
  d["until"] = s.until;
  d["tents"] = s.stats.tents;
  d["simplices"] = s.stats.simplices;
  d["k"] = s.stats.largest_group;
  d["levels"] = s.stats.levels;
  d["adjustments"] = s.stats.adjustments;
  d["capped_at_end"] = s.stats.capped;
  d["split_tents"] = s.stats.split_tents;
  d["min_tent_height"] = s.stats.tents ? s.stats.min_height : 0.0;
  d["apexes_below_rule_ceiling"] = s.stats.below_rule_ceiling;
  d["bases_set_aside"] = s.set_aside;
  d["apexes_not_proved_largest"] = s.apexes_not_proved_largest;
  if (s.tent_bound) d["tent_bound"] = *s.tent_bound;
  d["max_slope"] = s.max_slope;
  return d;
}

}  // namespace

void bind_slab(py::module_& m) {
  py::class_<TentRecord>(m, "Tent", "One tent of a slab (ngstents' names in brackets)")
      .def_property_readonly("id", [](const TentRecord& t) { return t.id; })
      .def_property_readonly(
          "base", [](const TentRecord& t) { return t.slab->tent_base[t.id]; },
          "The space vertex the tent rises over [vertex]")
      .def_property_readonly("vertex", [](const TentRecord& t) { return t.slab->tent_base[t.id]; })
      .def_property_readonly(
          "bottom", [](const TentRecord& t) { return t.slab->tent_bottom[t.id]; },
          "The base's time before the tent [tbot]")
      .def_property_readonly("tbot", [](const TentRecord& t) { return t.slab->tent_bottom[t.id]; })
      .def_property_readonly(
          "top", [](const TentRecord& t) { return t.slab->tent_top[t.id]; }, "The apex time [ttop]")
      .def_property_readonly("ttop", [](const TentRecord& t) { return t.slab->tent_top[t.id]; })
      .def_property_readonly("level", [](const TentRecord& t) { return t.slab->tent_level[t.id]; })
      .def_property_readonly(
          "elements",
          [](const TentRecord& t) {
            return csr_row(t.slab->element_offsets, t.slab->elements, t.id);
          },
          "The space simplices of the base's star [els]")
      .def_property_readonly("els",
                             [](const TentRecord& t) {
                               return csr_row(t.slab->element_offsets, t.slab->elements, t.id);
                             })
      .def_property_readonly(
          "dependencies",
          [](const TentRecord& t) {
            return csr_row(t.slab->dependency_offsets, t.slab->dependencies, t.id);
          },
          "The tents right below this one's bottom faces (solved before it)")
      .def_property_readonly("bottom_vertex",
                             [](const TentRecord& t) { return t.slab->tent_bottom_vertex[t.id]; })
      .def_property_readonly("top_vertex",
                             [](const TentRecord& t) { return t.slab->tent_top_vertex[t.id]; })
      .def_property_readonly(
          "simplices",
          [](const TentRecord& t) {
            const long first = t.slab->tent_first_simplex[t.id];
            return py::make_tuple(first, first + t.slab->tent_simplex_count[t.id]);
          },
          "(first, end): the tent's space-time simplices in Slab.simplices")
      .def("__repr__", [](const TentRecord& t) {
        return "<tents.Tent " + std::to_string(t.id) + " base " +
               std::to_string(t.slab->tent_base[t.id]) + " level " +
               std::to_string(t.slab->tent_level[t.id]) + ">";
      });

  using Slab = std::shared_ptr<SlabData>;
  const auto s = [](const py::object& self) -> const SlabData& {
    return *self.cast<const Slab&>();
  };
  py::class_<SlabData, Slab>(m, "Slab", "A pitched slab (tents.pitch); arrays are read-only views")
      .def_property_readonly(
          "dimension", [](const SlabData& d) { return d.dimension; },
          "n, the space dimension (vertices have n + 1 coordinates)")
      .def_property_readonly(
          "vertices",
          [s](const py::object& self) {
            const SlabData& d = s(self);
            return view(d.vertices, {d.vertex_count(), d.dimension + 1}, self);
          },
          "(vertices, n + 1) space-time points, time last")
      .def_property_readonly(
          "simplices",
          [s](const py::object& self) {
            const SlabData& d = s(self);
            return view(d.simplices, {d.simplex_count(), d.dimension + 2}, self);
          },
          "(simplices, n + 2) vertex ids, positively oriented")
      .def_property_readonly(
          "tent_ids",
          [s](const py::object& self) {
            return view(s(self).simplex_tent, {s(self).simplex_count()}, self);
          },
          "The tent of each simplex")
      .def_property_readonly(
          "levels",
          [s](const py::object& self) {
            return view(s(self).simplex_level, {s(self).simplex_count()}, self);
          },
          "The level of each simplex's tent (0 on the initial front)")
      .def_property_readonly(
          "slope",
          [s](const py::object& self) {
            return view(s(self).slope, {s(self).vertex_count()}, self);
          },
          "Per vertex: the cone is |g| <= slope / speed")
      .def_property_readonly("speed",
                             [s](const py::object& self) {
                               return view(s(self).speed, {s(self).vertex_count()}, self);
                             })
      .def_property_readonly("anisotropic", [](const SlabData& d) { return d.anisotropic; })
      .def_property_readonly(
          "metric",
          [s](const py::object& self) {
            const SlabData& d = s(self);
            return view(d.metric, {d.vertex_count(), d.dimension * (d.dimension + 1) / 2}, self);
          },
          "Per vertex: M of g^T M g <= (slope/speed)^2, packed by columns")
      .def_property_readonly("tent_base",
                             [s](const py::object& self) {
                               return view(s(self).tent_base, {s(self).tent_count()}, self);
                             })
      .def_property_readonly("tent_level",
                             [s](const py::object& self) {
                               return view(s(self).tent_level, {s(self).tent_count()}, self);
                             })
      .def_property_readonly("tent_bottom",
                             [s](const py::object& self) {
                               return view(s(self).tent_bottom, {s(self).tent_count()}, self);
                             })
      .def_property_readonly("tent_top",
                             [s](const py::object& self) {
                               return view(s(self).tent_top, {s(self).tent_count()}, self);
                             })
      .def_property_readonly("tent_first_simplex",
                             [s](const py::object& self) {
                               return view(s(self).tent_first_simplex, {s(self).tent_count()},
                                           self);
                             })
      .def_property_readonly("tent_simplex_count",
                             [s](const py::object& self) {
                               return view(s(self).tent_simplex_count, {s(self).tent_count()},
                                           self);
                             })
      .def_property_readonly("tent_count", &SlabData::tent_count)
      .def_property_readonly(
          "k", [](const SlabData& d) { return d.stats.largest_group; },
          "The largest group of simplices solved together")
      .def_property_readonly(
          "n_levels", [](const SlabData& d) { return d.stats.levels; },
          "The longest chain of dependent tents")
      .def_property_readonly("completed", [](const SlabData& d) { return d.completed; })
      .def_property_readonly("until", [](const SlabData& d) { return d.until; })
      .def_property_readonly("start", [](const SlabData& d) { return d.start; })
      .def_property_readonly("mode", [](const SlabData& d) { return d.mode; })
      .def_property_readonly("space_mesh", [](const SlabData& d) { return d.space; })
      .def_property_readonly("stats", &stats_dict, "What `tents pitch --report` says")
      .def(
          "tent",
          [](const Slab& d, long i) {
            if (i < 0) i += d->tent_count();
            if (i < 0 || i >= d->tent_count())
              throw py::index_error("no tent " + std::to_string(i));
            return TentRecord{i, d.get()};
          },
          py::arg("i"), py::keep_alive<0, 1>())
      .def("GetNTents", &SlabData::tent_count, "ngstents: the number of tents")
      .def(
          "GetNLayers", [](const SlabData& d) { return d.stats.levels; },
          "ngstents: the number of layers (levels) of tents")
      .def(
          "MaxSlope", [](const SlabData& d) { return d.max_slope; },
          "ngstents: the largest |grad t| of a tent's top faces (doubles)")
      .def(
          "GetTent",
          [](const Slab& d, long i) {
            if (i < 0 || i >= d->tent_count())
              throw py::index_error("no tent " + std::to_string(i));
            return TentRecord{i, d.get()};
          },
          py::arg("i"), py::keep_alive<0, 1>())
      .def(
          "_write",
          [](const SlabData& d, const std::string& path, const std::string& numbers,
             const std::string& vtu_encoding) {
            WriterOptions options;
            if (numbers == "hex") {
              options.numbers = NumberStyle::hex;
            } else if (numbers == "decimal") {
              options.numbers = NumberStyle::decimal;
            } else if (!numbers.empty()) {
              throw InputError("numbers", 0, "expected 'hex' or 'decimal', got '" + numbers + "'");
            }
            if (vtu_encoding == "ascii") {
              options.vtu_encoding = VtuEncoding::ascii;
            } else if (vtu_encoding != "base64") {
              throw InputError("vtu_encoding", 0,
                               "expected 'base64' or 'ascii', got '" + vtu_encoding + "'");
            }
            auto writer = make_spacetime_writer(path, d.dimension, options);
            const int packed = d.dimension * (d.dimension + 1) / 2;
            for (long v = 0; v < d.vertex_count(); ++v) {
              const std::span<const double> x(d.vertices.data() + v * (d.dimension + 1),
                                              static_cast<std::size_t>(d.dimension + 1));
              const std::span<const double> metric =
                  d.anisotropic ? std::span<const double>(d.metric.data() + v * packed,
                                                          static_cast<std::size_t>(packed))
                                : std::span<const double>();
              writer->add_vertex(x, d.slope[v], d.speed[v], metric);
            }
            for (long i = 0; i < d.simplex_count(); ++i) {
              writer->add_simplex(
                  std::span<const long>(
                      reinterpret_cast<const long*>(d.simplices.data()) + i * (d.dimension + 2),
                      static_cast<std::size_t>(d.dimension + 2)),
                  d.simplex_tent[i], d.simplex_level[i]);
            }
            writer->finish();
          },
          py::arg("path"), py::arg("numbers") = "", py::arg("vtu_encoding") = "base64")
      .def("__repr__", [](const SlabData& d) {
        return "<tents.Slab " + std::to_string(d.dimension) + "D x time, " +
               std::to_string(d.tent_count()) + " tents, " + std::to_string(d.simplex_count()) +
               " simplices, k = " + std::to_string(d.stats.largest_group) + ", " +
               std::to_string(d.stats.levels) + " levels>";
      });
}

}  // namespace tents::python
