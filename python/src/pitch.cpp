// tents.pitch (the whole slab, as `tents pitch` does it) and tents.Pitcher (tent by tent,
// Fig. 5's advancing front: the caller gives the cone at each apex).

#include <cmath>

#include "bindings.hpp"
#include "field_options.hpp"
#include "tents/field/cone_field.hpp"
#include "tents/number/error.hpp"
#include "tents/number/parse.hpp"
#include "tents/number/rational.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "tents/pitch/pitcher.hpp"
#include "tents/pitch/progress_mode.hpp"

namespace tents::python {

Cone cone_from_python(const py::handle& value, int dimension) {
  Cone cone;
  if (py::isinstance<Cone>(value)) {
    cone = value.cast<Cone>();
  } else if (PyFloat_Check(value.ptr()) || PyLong_Check(value.ptr()) ||
             py::hasattr(value, "__float__")) {
    cone = Cone::from_slope(value.cast<double>());
  } else {
    throw FieldError("a cone is a number (the slope) or a tents.Cone, not " +
                     py::str(py::type::of(value)).cast<std::string>());
  }
  validate_cone(cone, dimension);
  return cone;
}

namespace {

// The progress mode as `tents pitch --mode` chooses it (cli/pitch_command.cpp): auto is the
// paper's rule on an acute mesh with isotropic cones and the box rule otherwise.
ProgressMode choose_mode(const PySpaceMesh& space, const std::string& name, bool allow_non_acute,
                         std::string* reason) {
  ProgressMode mode = ProgressMode::paper;
  if (name != "auto") {
    const auto named = progress_mode_from_name(name);
    if (!named) {
      throw InputError("mode", 0,
                       "unknown mode '" + name +
                           "' (auto, paper, box, hybrid, erickson, ngstents-edge, ngstents-vol)");
    }
    mode = *named;
  }
  const bool paper = name == "paper" || (name == "auto" && allow_non_acute);
  if (!paper && name != "auto") return mode;
  if (allow_non_acute || space.acute()) {
    if (name == "auto") {
      *reason = allow_non_acute ? "--allow-non-acute: the paper's mode on any mesh"
                                : "acute mesh, isotropic cones";
    }
    return name == "auto" ? ProgressMode::paper : mode;
  }
  const NonAcuteError& e = space.non_acute_error();
  if (paper) {
    throw InputError(e.file(), e.line(),
                     e.message("use mode='box' (any mesh) or allow_non_acute=True to try the "
                               "paper's mode anyway"));
  }
  *reason = "non-acute mesh";
  return ProgressMode::box;
}

// An empty name: the command line's default for the mesh's dimension (default_heuristic).
Heuristic choose_heuristic(const std::string& name, int dimension) {
  if (name.empty()) return default_heuristic(dimension);
  const auto heuristic = heuristic_from_name(name);
  if (!heuristic) {
    throw InputError(
        "heuristic", 0,
        "unknown heuristic '" + name + "' (lowest-apex, face-angle, max-volume, lowest-node)");
  }
  return *heuristic;
}

double erickson_eps_of(const std::string& text) {
  const auto eps = parse_rational(text);
  double value = 0.0;
  if (!eps || *eps <= 0 || *eps > Rational(1, 2) || !exactly_double(*eps, &value)) {
    throw InputError("erickson_eps", 0, "'" + text + "' is not a double in (0, 1/2]");
  }
  return value;
}

// The initial front: the mesh's times section (checked as `tents pitch` checks it), or flat.
std::vector<double> initial_times(const PySpaceMesh& space, double start, double until) {
  std::vector<double> times;
  const SpaceMeshData& data = space.data();
  if (!data.times) {
    if (!(until > start))
      throw InputError("until", 0, "the slab end must lie above the start time");
    return times;
  }
  for (std::size_t v = 0; v < data.times->size(); ++v) {
    const double t = nearest_double((*data.times)[v]);
    if (!std::isfinite(t) || t > until) {
      throw InputError(data.file, data.times_line,
                       "the initial time of vertex " + std::to_string(v) +
                           (std::isfinite(t) ? " lies above the slab end" : " is not finite"));
    }
    times.push_back(t);
  }
  return times;
}

std::shared_ptr<SlabData> pitch(const std::shared_ptr<PySpaceMesh>& space, double until,
                                double start, const std::string& slope,
                                const std::string& wave_speed, const std::string& field_spec,
                                const std::string& mode_name, const std::string& heuristic,
                                bool split, const std::string& erickson_eps, bool allow_non_acute) {
  const SpaceMesh& mesh = space->mesh();
  std::string reason;
  ProgressMode mode = choose_mode(*space, mode_name, allow_non_acute, &reason);
  PitchOptions options;
  options.end_time = until;
  options.heuristic = choose_heuristic(heuristic, mesh.dimension());
  options.erickson_eps = erickson_eps_of(erickson_eps);
  options.split_1d = split;
  if (split && mesh.dimension() != 1) {
    throw InputError("split", 0, "the diagonal split is for 1D x TIME meshes only");
  }
  if (space->data().times && start != 0.0) {
    throw InputError(space->data().file, space->data().times_line,
                     "the mesh has a 'times' section (its initial front): start would be ignored");
  }
  const std::vector<double> times = initial_times(*space, start, until);
  cli::FieldOptions field_options;
  field_options.slope = slope;
  field_options.wave_speed = wave_speed;
  field_options.named = field_spec;
  const auto field = cli::pitch_field(field_options, space->data().vertex_count(),
                                      space->data().slopes, space->data().file);
  if (mode_name == "auto" && mode == ProgressMode::paper && !allow_non_acute) {
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      if (!mesh.active(v)) continue;
      if (!field->at(v, mesh.point(v), times.empty() ? start : times[v]).isotropic) {
        mode = ProgressMode::box;
        reason = "anisotropic cones";
        break;
      }
    }
  }
  options.mode = mode;
  auto slab = std::make_shared<SlabData>(mesh.dimension());
  SlabResult result;
  {
    py::gil_scoped_release release;  // the kernel calls no Python here
    result = pitch_slab(mesh, *field, times, start, options, *slab);
  }
  if (!result.completed) {
    throw InputError(space->data().file, 0,
                     "the front got stuck before t = " + std::to_string(until) + " in " +
                         progress_mode_name(mode) + " mode at " + describe_stuck_bases(result) +
                         " (no apex above a stuck base keeps every new face causal within the "
                         "rule):\n" +
                         describe_stuck_details(result));
  }
  slab->completed = true;
  slab->stats = result.stats;
  slab->mode = progress_mode_name(mode);
  slab->heuristic = heuristic_name(options.heuristic);
  slab->field = field->description();
  slab->start = start;
  slab->until = until;
  slab->initial_times = times;
  slab->tent_bound = result.tent_bound;
  slab->set_aside = result.set_aside;
  slab->apexes_not_proved_largest = result.apexes_not_proved_largest;
  slab->space = space;
  slab->frozen = true;
  return slab;
}

// Fig. 5 driven from Python: the object owns the mesh, the sink and the kernel's Pitcher.
class PyPitcher {
 public:
  PyPitcher(std::shared_ptr<PySpaceMesh> space, double until, const py::sequence& cones,
            double start, const std::string& mode_name, const std::string& heuristic, bool split,
            int max_adjustments, const py::object& rule_cones)
      : space_(std::move(space)), slab_(std::make_shared<SlabData>(space_->mesh().dimension())) {
    const SpaceMesh& mesh = space_->mesh();
    std::string reason;
    const ProgressMode mode = choose_mode(*space_, mode_name, false, &reason);
    options_.end_time = until;
    options_.heuristic = choose_heuristic(heuristic, mesh.dimension());
    options_.split_1d = split;
    options_.max_adjustments = max_adjustments;
    options_.mode = mode;
    if (split && mesh.dimension() != 1) {
      throw InputError("split", 0, "the diagonal split is for 1D x TIME meshes only");
    }
    std::vector<double> times = initial_times(*space_, start, until);
    if (times.empty()) times.assign(mesh.vertex_count(), start);
    if (static_cast<int>(py::len(cones)) != mesh.vertex_count()) {
      throw InputError("cones", 0,
                       "one initial cone per vertex expected (" +
                           std::to_string(mesh.vertex_count()) + "), got " +
                           std::to_string(py::len(cones)));
    }
    std::vector<Cone> initial;
    for (const auto& c : cones) initial.push_back(cone_from_python(c, mesh.dimension()));
    std::vector<Cone> rule;
    if (!rule_cones.is_none()) {
      for (const auto& c : rule_cones.cast<py::sequence>()) {
        rule.push_back(cone_from_python(c, mesh.dimension()));
      }
    } else if (mode != ProgressMode::paper) {
      // The rules that fix boxes ahead need cones at least as strict as any to come; the
      // initial ones are, for a solver whose cones do not change in time.
      rule = initial;
    }
    slab_->mode = progress_mode_name(mode);
    slab_->heuristic = heuristic_name(options_.heuristic);
    slab_->field = "python callback";
    slab_->start = start;
    slab_->until = until;
    slab_->initial_times = space_->data().times ? times : std::vector<double>();
    slab_->space = space_;
    pitcher_ = make_pitcher(mesh, times, initial, options_, *slab_, rule);
  }

  Pitcher& pitcher() {
    if (!pitcher_) throw InputError("Pitcher", 0, "the slab was taken: this pitcher is done");
    return *pitcher_;
  }
  int dimension() const { return space_->mesh().dimension(); }
  const SpaceMesh& mesh() const { return space_->mesh(); }

  std::shared_ptr<SlabData> slab() {
    Pitcher& p = pitcher();
    slab_->completed = p.finished();
    slab_->stats = p.stats();
    slab_->tent_bound = p.tent_bound();
    slab_->frozen = true;
    pitcher_.reset();
    return slab_;
  }

  long set_aside_count = 0;

 private:
  std::shared_ptr<PySpaceMesh> space_;
  std::shared_ptr<SlabData> slab_;
  PitchOptions options_;
  std::unique_ptr<Pitcher> pitcher_;
};

}  // namespace

void bind_pitch(py::module_& m) {
  py::class_<Cone>(m, "Cone", R"(The cone at a vertex: speed^2 g^T M g <= slope^2.

Cone(slope=1.0, speed=1.0, metric=None): metric, for an anisotropic cone, is the packed
upper triangle of M by columns ((0,0) (0,1) (1,1) (0,2) (1,2) (2,2)).)")
      .def(py::init([](double slope, double speed, const py::object& metric) {
             Cone c;
             c.slope = slope;
             c.speed = speed;
             if (!metric.is_none()) {
               const auto values = metric.cast<std::vector<double>>();
               if (values.size() > c.metric.size()) {
                 throw FieldError("a metric has at most 6 packed entries");
               }
               std::copy(values.begin(), values.end(), c.metric.begin());
               c.isotropic = false;
             }
             return c;
           }),
           py::arg("slope") = 1.0, py::arg("speed") = 1.0, py::arg("metric") = py::none())
      .def_readonly("slope", &Cone::slope)
      .def_readonly("speed", &Cone::speed)
      .def_readonly("isotropic", &Cone::isotropic)
      .def_property_readonly("metric", [](const Cone& c) { return c.metric; })
      .def("__repr__", [](const Cone& c) {
        return "<tents.Cone slope " + std::to_string(c.slope) + " speed " +
               std::to_string(c.speed) + (c.isotropic ? "" : " anisotropic") + ">";
      });

  m.def("_pitch", &pitch, py::arg("mesh"), py::arg("until"), py::arg("start"), py::arg("slope"),
        py::arg("wave_speed"), py::arg("field"), py::arg("mode"), py::arg("heuristic"),
        py::arg("split"), py::arg("erickson_eps"), py::arg("allow_non_acute"));

  py::class_<TentProposal>(m, "Proposal", "A proposed tent (Pitcher.propose)")
      .def_readonly("base", &TentProposal::base)
      .def_readonly("bottom", &TentProposal::bottom)
      .def_readonly("apex", &TentProposal::apex)
      .def_readonly("capped", &TentProposal::capped, "The apex is at the slab end")
      .def_readonly("adjustments", &TentProposal::adjustments)
      .def("__repr__", [](const TentProposal& t) {
        return "<tents.Proposal base " + std::to_string(t.base) + " " + std::to_string(t.bottom) +
               " -> " + std::to_string(t.apex) + ">";
      });

  py::class_<PyPitcher>(m, "Pitcher", R"(Tent by tent (Fig. 5 of Ungor and Sheffer).

Pitcher(mesh, until, cones, start=0.0, mode="auto", heuristic="", split=False,
        max_adjustments=64, rule_cones=None)
  cones: the cone at every vertex on the initial front. Then: propose() a tent from its
  neighbours' cones, work out the cone at its apex, satisfies()/adjust() it, commit() it;
  slab() when finished(). tents.pitch(..., cone=f) runs this loop.)")
      .def(py::init<std::shared_ptr<PySpaceMesh>, double, const py::sequence&, double,
                    const std::string&, const std::string&, bool, int, const py::object&>(),
           py::arg("mesh"), py::arg("until"), py::arg("cones"), py::arg("start") = 0.0,
           py::arg("mode") = "auto", py::arg("heuristic") = "", py::arg("split") = false,
           py::arg("max_adjustments") = 64, py::arg("rule_cones") = py::none(),
           py::keep_alive<1, 2>())
      .def("propose",
           [](PyPitcher& p) -> py::object {
             auto proposal = p.pitcher().propose();
             if (!proposal) return py::none();
             return py::cast(*proposal);
           })
      .def(
          "point",
          [](const PyPitcher& p, int v) {
            if (v < 0 || v >= p.mesh().vertex_count()) throw py::index_error("no vertex");
            const auto x = p.mesh().point(v);
            return std::vector<double>(x.begin(), x.end());
          },
          py::arg("vertex"), "The space position of a vertex")
      .def("satisfies",
           [](PyPitcher& p, const TentProposal& t, const py::handle& cone) {
             return p.pitcher().satisfies(t, cone_from_python(cone, p.dimension()));
           })
      .def(
          "adjust",
          [](PyPitcher& p, TentProposal& t, const py::handle& cone) {
            return p.pitcher().adjust(t, cone_from_python(cone, p.dimension()));
          },
          "Lowers the apex until the tent is causal at `cone` too; False when none is")
      .def("commit",
           [](PyPitcher& p, const TentProposal& t, const py::handle& cone) {
             const Cone c = cone_from_python(cone, p.dimension());
             if (!p.pitcher().satisfies(t, c)) {
               throw InputError("commit", 0,
                                "the tent over base " + std::to_string(t.base) +
                                    " is not causal at the cone given for its apex (adjust it "
                                    "first)");
             }
             p.pitcher().commit(t, c);
           })
      .def("set_aside",
           [](PyPitcher& p, int base) {
             if (base < 0 || base >= p.mesh().vertex_count()) throw py::index_error("no vertex");
             p.pitcher().set_aside(base);
             ++p.set_aside_count;
           })
      .def("finished", [](PyPitcher& p) { return p.pitcher().finished(); })
      .def("front_time",
           [](PyPitcher& p, int v) {
             if (v < 0 || v >= p.mesh().vertex_count()) throw py::index_error("no vertex");
             return p.pitcher().front_time(v);
           })
      .def(
          "slab",
          [](PyPitcher& p) {
            const long aside = p.set_aside_count;
            auto slab = p.slab();
            slab->set_aside = aside;
            return slab;
          },
          "The slab pitched so far (the pitcher is done after this)");
}

}  // namespace tents::python
