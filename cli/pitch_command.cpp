#include "pitch_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "exit_codes.hpp"
#include "field_options.hpp"
#include "progress.hpp"
#include "report_file.hpp"
#include "tents/mesh/space_mesh.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/meshes/spacetime_writer.hpp"
#include "tents/number/error.hpp"
#include "tents/number/format.hpp"
#include "tents/number/parse.hpp"
#include "tents/number/sign.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "tents/verify/certify.hpp"

namespace tents::cli {
namespace {

struct PitchArguments {
  std::string mesh;
  std::string until;
  std::string output;
  std::string start = "0";
  bool start_given = false;  // --start on the command line (a times section excludes it)
  std::string heuristic;     // empty: default_heuristic(the mesh's dimension)
  std::string mode = "auto";
  std::string erickson_eps = "0.5";
  std::string report;
  std::string tents_file;
  bool certify = false;
  bool split = false;
  bool allow_non_acute = false;
  bool quiet = false;
  std::string numbers;  // empty: the format's default
  std::string vtu_encoding = "base64";
  int threads = 1;
  FieldOptions field;
};

// --numbers and --vtu-encoding, checked before any work.
WriterOptions writer_options(const PitchArguments& args) {
  WriterOptions options;
  if (args.numbers == "hex") {
    options.numbers = NumberStyle::hex;
  } else if (args.numbers == "decimal") {
    options.numbers = NumberStyle::decimal;
  } else if (!args.numbers.empty()) {
    throw InputError("--numbers", 0, "expected 'hex' or 'decimal', got '" + args.numbers + "'");
  }
  if (args.vtu_encoding == "ascii") {
    options.vtu_encoding = VtuEncoding::ascii;
  } else if (args.vtu_encoding != "base64") {
    throw InputError("--vtu-encoding", 0,
                     "expected 'base64' or 'ascii', got '" + args.vtu_encoding + "'");
  }
  return options;
}

// Streams the pitcher's vertices and simplices into the writer, and tent records into the
// optional tents file; shows progress.
class WriterSink final : public TentSink {
 public:
  WriterSink(SpaceTimeWriter& writer, std::ostream* tents, int dimension, Progress& progress)
      : writer_(writer), tents_(tents), dimension_(dimension), progress_(progress) {}

  long add_vertex(std::span<const double> x, double t, const Cone& cone) override {
    double point[4] = {};
    for (int i = 0; i < dimension_; ++i) point[i] = x[i];
    point[dimension_] = t;
    const auto packed = static_cast<std::size_t>(dimension_ * (dimension_ + 1) / 2);
    const std::span<const double> metric =
        cone.isotropic ? std::span<const double>()
                       : std::span<const double>(cone.metric.data(), packed);
    return writer_.add_vertex(std::span<const double>(point, dimension_ + 1), cone.slope,
                              cone.speed, metric);
  }

  void add_tent(const TentView& tent) override {
    // A tent is one coupled group, or (split) one group per simplex.
    for (std::size_t i = 0; i < tent.simplices.size(); i += tent.simplex_size) {
      writer_.add_simplex(tent.simplices.subspan(i, tent.simplex_size), tent.id, tent.level,
                          groups_);
      if (tent.groups > 1) ++groups_;
    }
    if (tent.groups == 1) ++groups_;
    const long count = static_cast<long>(tent.simplices.size()) / tent.simplex_size;
    if (tents_ != nullptr) {
      *tents_ << "tent " << tent.id << " base " << tent.base << " bottom "
              << exact_decimal(tent.bottom) << " top " << exact_decimal(tent.top) << " level "
              << tent.level << " simplices " << simplices_written_ << ' ' << count << " elements";
      for (int e : tent.elements) *tents_ << ' ' << e;
      *tents_ << " depends";
      for (long d : tent.dependencies) *tents_ << ' ' << d;
      *tents_ << '\n';
    }
    simplices_written_ += count;
    last_top_ = tent.top;
    progress_.tick(tent.id + 1, [&] {
      std::ostringstream line;
      line << "pitching: " << tent.id + 1 << " tents, last apex t = " << last_top_;
      return line.str();
    });
  }

 private:
  SpaceTimeWriter& writer_;
  std::ostream* tents_;
  int dimension_;
  Progress& progress_;
  long simplices_written_ = 0;
  long groups_ = 0;
  double last_top_ = 0.0;
};

double parse_time(const std::string& text, const char* option) {
  const auto value = parse_double(text);
  if (!value) throw InputError(option, 0, "'" + text + "' is not a finite number");
  return *value;
}

// The kernel reports which simplices are not acute; how to go on is the command line's to
// say. auto: the paper's mode on an acute mesh, the box rule on any other (*mode is set).
SpaceMesh build_space_mesh(const SpaceMeshData& data, const std::string& mode_name,
                           bool allow_non_acute, ProgressMode* mode) {
  if (mode_name != "auto") {
    const auto named = progress_mode_from_name(mode_name);
    if (!named) {
      throw InputError("--mode", 0,
                       "unknown mode '" + mode_name +
                           "' (auto, paper, box, hybrid, erickson, ngstents-edge, ngstents-vol)");
    }
    *mode = *named;
  }
  const bool paper = mode_name == "paper" || (mode_name == "auto" && allow_non_acute);
  if (!paper && mode_name != "auto") return SpaceMesh::build(data, MeshOptions{false});
  try {
    SpaceMesh mesh = SpaceMesh::build(data, MeshOptions{!allow_non_acute});
    if (mode_name == "auto") *mode = ProgressMode::paper;
    return mesh;
  } catch (const NonAcuteError& e) {
    if (paper) {
      throw InputError(e.file(), e.line(),
                       e.message("use --mode box (any mesh) or pass --allow-non-acute to try "
                                 "the paper's mode anyway"));
    }
  }
  *mode = ProgressMode::box;
  return SpaceMesh::build(data, MeshOptions{false});
}

// Every output is checked before any work, so that an unusable path costs no pitch and
// leaves no finished mesh behind: the file it replaces (through symbolic links) is not a
// directory, and its directory exists and is writable. Two outputs naming the same file
// would overwrite each other.
void check_outputs(const std::vector<std::pair<const char*, std::string>>& outputs) {
  namespace fs = std::filesystem;
  std::vector<std::pair<const char*, fs::path>> seen;
  for (const auto& [option, path] : outputs) {
    if (path.empty()) continue;
    const fs::path target(output_target(path));
    std::error_code error;
    if (fs::is_directory(target, error)) {
      throw InputError(path, 0, std::string("the ") + option + " output is a directory");
    }
    const fs::path directory = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    if (!fs::is_directory(directory, error)) {
      throw InputError(path, 0,
                       std::string("cannot write the ") + option + " output: the directory " +
                           directory.string() + " does not exist");
    }
    if (access(directory.c_str(), W_OK | X_OK) != 0) {
      throw InputError(path, 0,
                       std::string("cannot write the ") + option + " output: the directory " +
                           directory.string() + " is not writable");
    }
    const fs::path canonical = fs::weakly_canonical(target, error);
    for (const auto& [other_option, other] : seen) {
      if (!error && canonical == other) {
        throw InputError(path, 0,
                         std::string(option) + " and " + other_option + " name the same file");
      }
    }
    seen.emplace_back(option, canonical);
  }
}

// A flat front from which no vertex can rise by one double: the kernel found no apex above
// any base, and from a flat front every base can rise by some real amount (its faces are
// flat and its cone is open), so it is the doubles that cannot hold the slab there.
[[noreturn]] void unrepresentable_slab(const PitchArguments& args, double start, double end) {
  const double ulp = std::nextafter(start, end) - start;
  std::ostringstream message;
  message << "the slab from t = " << args.start << " to t = " << args.until
          << " cannot be represented in doubles: no vertex of the initial front can rise by "
             "one ulp (at t = "
          << start << " one ulp is " << ulp
          << ", more than slope x edge length at every base); use a larger slope or a start "
             "time nearer 0";
  throw InputError(args.mesh, 0, message.str());
}

int run_pitch(const PitchArguments& args) {
  const auto started = std::chrono::steady_clock::now();
  check_outputs({{"-o", args.output}, {"--report", args.report}, {"--tents", args.tents_file}});
  const WriterOptions output_options = writer_options(args);
  const SpaceMeshData data = read_space_mesh(args.mesh);
  if (data.times && args.start_given) {
    throw InputError(args.mesh, data.times_line,
                     "the mesh has a 'times' section (its initial front): --start would be "
                     "ignored; drop --start or the section");
  }
  ProgressMode mode = ProgressMode::paper;
  const SpaceMesh mesh = build_space_mesh(data, args.mode, args.allow_non_acute, &mode);
  const auto heuristic = args.heuristic.empty()
                             ? std::optional<Heuristic>(default_heuristic(mesh.dimension()))
                             : heuristic_from_name(args.heuristic);
  if (!heuristic) {
    throw InputError("--heuristic", 0,
                     "unknown heuristic '" + args.heuristic +
                         "' (lowest-apex, face-angle, max-volume, lowest-node)");
  }
  PitchOptions options;
  options.end_time = parse_time(args.until, "--until");
  options.heuristic = *heuristic;
  options.mode = mode;
  {
    const auto eps = parse_rational(args.erickson_eps);
    double eps_double = 0.0;
    if (!eps || *eps <= 0 || *eps > Rational(1, 2) || !exactly_double(*eps, &eps_double)) {
      throw InputError("--erickson-eps", 0,
                       "'" + args.erickson_eps + "' is not a double in (0, 1/2]");
    }
    options.erickson_eps = eps_double;
  }
  options.split_1d = args.split;
  if (args.split && mesh.dimension() != 1) {
    throw InputError("--split", 0, "the diagonal split is for 1D x TIME meshes only");
  }
  const double start = parse_time(args.start, "--start");
  std::vector<double> times;
  if (data.times) {
    for (const auto& t : *data.times) times.push_back(nearest_double(t));
    // Checked here, where the section's line is known (the kernel checks them again).
    for (std::size_t v = 0; v < times.size(); ++v) {
      if (!std::isfinite(times[v])) {
        throw InputError(
            args.mesh, data.times_line,
            "the initial time of vertex " + std::to_string(v) + " is outside the range of doubles");
      }
      if (times[v] > options.end_time) {
        throw InputError(args.mesh, data.times_line,
                         "the initial time of vertex " + std::to_string(v) +
                             " lies above the slab end --until " + args.until);
      }
    }
  }
  if (times.empty() && !(options.end_time > start)) {
    throw InputError("--until", 0, "the slab end must lie above the start time");
  }
  const auto field = pitch_field(args.field, data.vertex_count(), data.slopes, args.mesh);
  // auto: the paper's Lemma 1 needs isotropic cones as well as an acute mesh (an
  // orientation-dependent cone can stall the front on an acute triangle: docs/
  // progress-rules.md); with any anisotropic cone on the initial front, the box rule.
  std::string auto_reason;
  if (args.mode == "auto") {
    auto_reason = mode == ProgressMode::paper ? "acute mesh, isotropic cones" : "non-acute mesh";
    if (mode == ProgressMode::paper && !args.allow_non_acute) {
      for (int v = 0; v < mesh.vertex_count(); ++v) {
        if (!mesh.active(v)) continue;
        const double t = times.empty() ? start : times[v];
        if (!field->at(v, mesh.point(v), t).isotropic) {
          mode = ProgressMode::box;
          auto_reason = "anisotropic cones";
          break;
        }
      }
    }
    if (args.allow_non_acute) auto_reason = "--allow-non-acute: the paper's mode on any mesh";
    options.mode = mode;
  }

  auto writer = make_spacetime_writer(args.output, mesh.dimension(), output_options);
  TempOutput tents_output(args.tents_file);
  // Opened before pitching too: a report that cannot be written stops the run here.
  TempOutput report_output(args.report);
  Progress progress(args.quiet);
  WriterSink sink(*writer, tents_output.stream(), mesh.dimension(), progress);
  filter_stats() = {};
  ParallelOptions parallel;
  parallel.threads = args.threads;
  const SlabResult result = pitch_slab(mesh, *field, times, start, options, sink, parallel);
  progress.clear();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const FilterStats filter = filter_stats();

  if (!result.completed && result.stats.tents == 0 && times.empty()) {
    writer->abort();
    unrepresentable_slab(args, start, options.end_time);
  }
  if (!result.completed) {
    writer->abort();
    std::cerr << "error: " << args.mesh << ": the front got stuck before t = " << args.until
              << " in " << progress_mode_name(mode) << " mode at " << describe_stuck_bases(result)
              << " (no apex above a stuck base keeps every new face causal within the rule):\n"
              << describe_stuck_details(result);
    return kNotCompleted;
  }
  writer->finish();
  tents_output.commit();

  nlohmann::ordered_json report;
  const PitchStats& s = result.stats;
  int active = 0;
  for (int v = 0; v < mesh.vertex_count(); ++v) active += mesh.active(v) ? 1 : 0;
  // The time the vertices cover: T - start each for a flat front, T - t0(v) for a front from
  // the mesh's times section.
  double vertex_time = 0.0;
  if (times.empty()) {
    vertex_time = active * (options.end_time - start);
  } else {
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      if (mesh.active(v)) vertex_time += options.end_time - times[v];
    }
  }
  report["mesh"] = args.mesh;
  report["output"] = args.output;
  report["dimension"] = mesh.dimension();
  report["field"] = field->description();
  report["heuristic"] = heuristic_name(options.heuristic);
  report["mode"] = progress_mode_name(mode);
  if (!auto_reason.empty()) report["auto_mode_reason"] = auto_reason;
  if (mode == ProgressMode::erickson) report["erickson_eps"] = exact_decimal(options.erickson_eps);
  if (result.tent_bound) report["tent_bound"] = *result.tent_bound;
  report["apexes_below_rule_ceiling"] = result.stats.below_rule_ceiling;
  report["until"] = exact_decimal(options.end_time);
  report["space_vertices"] = active;
  report["space_simplices"] = mesh.simplex_count();
  report["space_measure"] = exact_text(mesh.measure());
  report["largest_star"] = mesh.largest_star();
  report["tents"] = s.tents;
  report["simplices"] = s.simplices;
  report["k"] = s.largest_group;
  report["levels"] = s.levels;
  report["adjustments"] = s.adjustments;
  report["bases_set_aside"] = result.set_aside;  // time-dependent fields: see pitch_slab.hpp
  // Apexes only a local top (a field without a bound over time): see pitch_slab.hpp.
  report["apexes_not_proved_largest"] = result.apexes_not_proved_largest;
  report["capped_at_end"] = s.capped;
  report["split_tents"] = s.split_tents;
  report["min_tent_height"] = s.tents ? s.min_height : 0.0;
  report["mean_tent_height"] = s.tents ? s.total_height / static_cast<double>(s.tents) : 0.0;
  report["tents_per_vertex_per_unit_time"] = vertex_time > 0 ? s.tents / vertex_time : 0.0;
  report["filter_decisions"] = filter.decided_by_filter;
  report["exact_fallbacks"] = filter.needed_exact;
  report["threads"] = result.rounds.threads;
  report["rounds"] = result.rounds.rounds ? nlohmann::ordered_json(result.rounds.round_count)
                                          : nlohmann::ordered_json(nullptr);
  if (!result.rounds.serial_reason.empty()) report["serial_reason"] = result.rounds.serial_reason;
  report["wall_seconds"] = seconds;
  report["tents_per_second"] = seconds > 0 ? s.tents / seconds : 0.0;

  int code = kSuccess;
  if (args.certify) {
    // The file as written, read back like any input, with the cones it stores (every format
    // holds each cone exactly) and `tents certify`'s defaults: what a user of the file gets,
    // not what the kernel meant to write.
    verify::CertifyOptions certify_options;
    certify_options.weld = true;
    certify_options.max_group = mesh.largest_star();  // Lemma 3: k <= the largest star
    // The domain as the kernel pitched it: its double coordinates and initial front, so that
    // coverage is proved for the slab the kernel was asked for (docs/certificate.md).
    SpaceMeshData domain = data;
    domain.coordinates.clear();
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      for (const double x : mesh.point(v)) domain.coordinates.push_back(to_rational(x));
    }
    if (!times.empty()) {
      domain.times = std::vector<Rational>();
      for (const double t : times) domain.times->push_back(to_rational(t));
    } else {
      domain.times.reset();
      certify_options.t0 = to_rational(start);
    }
    certify_options.t1 = to_rational(options.end_time);
    certify_options.domain = std::move(domain);
    const verify::Certificate certificate =
        verify::certify(read_spacetime_mesh(args.output), certify_options);
    report["certified"] = certificate.certified;
    report["certificate"] = {{"k", certificate.k},
                             {"groups", certificate.groups},
                             {"levels", certificate.levels},
                             {"total_volume", exact_text(certificate.total_volume)}};
    if (!certificate.certified) {
      std::cerr << "error: " << args.output << ": the pitched mesh does not certify:\n";
      verify::write_summary(certificate, std::cerr);
      code = kNotCompleted;
    }
  }
  if (!args.report.empty()) {
    *report_output.stream() << report.dump(2) << "\n";
    report_output.commit();
  }
  if (!args.quiet && !result.rounds.serial_reason.empty()) {
    std::cerr << "note: --threads " << args.threads
              << ": pitched serially: " << result.rounds.serial_reason << "\n";
  }
  if (!args.quiet) {
    std::cerr << "pitched " << s.tents << " tents (" << s.simplices
              << " simplices, k = " << s.largest_group << ", " << s.levels << " levels, "
              << s.adjustments << " apex adjustments) in " << seconds << " s -> " << args.output
              << (args.certify ? (code == kSuccess ? " [certified]" : " [NOT certified]") : "")
              << "\n";
  }
  return code;
}

}  // namespace

void add_pitch_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<PitchArguments>();
  CLI::App* pitch = app.add_subcommand("pitch", "Pitch tents on a space mesh up to time T");
  pitch->add_option("SPACE_MESH", args->mesh, "Space mesh (.msh, .sm, .off, .obj, .ply)")
      ->required();
  pitch->add_option("--until", args->until, "Slab end time T (apexes are capped there)")
      ->required();
  pitch->add_option("-o,--output", args->output, "Output (.msh, .vtu, .stm by extension)")
      ->required();
  CLI::Option* start = pitch->add_option(
      "--start", args->start,
      "Start time of a flat initial front (default 0; not with a mesh that has a times section)");
  args->field.add_to(*pitch, true);
  pitch->add_option("--heuristic", args->heuristic,
                    "Base choice: face-angle (default in 1D and 2D), lowest-apex (default in 3D), "
                    "max-volume, lowest-node");
  pitch
      ->add_option("--mode", args->mode,
                   "Progress rule: auto (paper on acute meshes, box otherwise), paper, box, "
                   "hybrid, erickson, ngstents-edge, ngstents-vol (docs/progress-rules.md)")
      ->capture_default_str();
  pitch
      ->add_option("--erickson-eps", args->erickson_eps,
                   "erickson: eps in (0, 1/2] of tau' <= max tau + (1 - eps) h")
      ->capture_default_str();
  pitch->add_option("--report", args->report, "Write a JSON report");
  pitch->add_option(
      "--tents", args->tents_file,
      "One line per tent: tent ID base V bottom T0 top T1 level L simplices FIRST COUNT "
      "elements E... depends TENT...");
  pitch->add_flag("--certify", args->certify,
                  "Re-read the output and certify it, with the cones it stores, K = the largest "
                  "star and the domain volume");
  pitch->add_flag("--split", args->split, "1D: split tents along the causal diagonal (k = 1)");
  pitch->add_flag("--allow-non-acute", args->allow_non_acute,
                  "Do not reject non-acute elements (the paper's guarantees then do not hold)");
  pitch->add_option("--numbers", args->numbers,
                    "How .stm and .msh (and ascii .vtu) spell the doubles, all exactly: hex "
                    "(C99 hex floats where a short decimal is not exact; default for .stm) or "
                    "decimal (exact decimal expansions; default for .msh and .vtu)");
  pitch
      ->add_option("--vtu-encoding", args->vtu_encoding,
                   ".vtu arrays: base64 (VTK inline binary, exact) or ascii")
      ->capture_default_str();
  pitch
      ->add_option("--threads", args->threads,
                   "1: the serial loop; N > 1: bases whose stars do not overlap pitched at once "
                   "on N threads (lowest-node; paper, box, hybrid, erickson modes), the serial "
                   "run's tents in round order; 0: every core")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  pitch->add_flag("-q,--quiet", args->quiet, "No summary or progress on stderr");
  pitch->footer(
      "Examples:\n"
      "  tents pitch meshes/data/interval-10.sm --until 1 --slope 1 -o slab.msh\n"
      "  tents pitch meshes/data/strip-equilateral.sm --until 2 --field sine:0.8,0.3,1 -o slab.vtu "
      "--certify\n"
      "  tents pitch gmsh-cube.msh --until 0.5 --slope 1 --mode box -o slab.stm --report r.json\n"
      "Modes: auto runs the paper's rule on acute meshes and the element-box rule (proved to "
      "reach T on any valid mesh) otherwise; the report says which ran.");
  pitch->callback([args, exit_code, start] {
    args->start_given = start->count() > 0;
    *exit_code = run_pitch(*args);
  });
}

}  // namespace tents::cli
