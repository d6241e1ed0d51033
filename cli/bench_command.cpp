// `tents bench`: the kernel and the certifier timed alone, with no output (issue 14).

#include "bench_command.hpp"

#include <stdlib.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iomanip>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "exit_codes.hpp"
#include "field_options.hpp"
#include "report_file.hpp"
#include "tents/mesh/space_mesh.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "tents/number/parse.hpp"
#include "tents/number/sign.hpp"
#include "tents/pitch/double_decision_pitcher.hpp"
#include "tents/pitch/double_reference_pitcher.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "tents/verify/certify.hpp"

namespace tents::cli {
namespace {

struct BenchPitchArguments {
  std::string mesh;
  std::string until;
  std::string start = "0";
  std::string heuristic = "lowest-node";
  std::string mode = "auto";
  int repeat = 3;
  int threads = 1;
  std::string json;
  FieldOptions field;
};

struct BenchCertifyArguments {
  std::string mesh;
  int repeat = 1;
  int threads = 0;  // 0: every core
  std::string json;
};

// Counts what it is given and keeps nothing: the pitcher alone is timed.
struct CountingSink final : TentSink {
  long vertices = 0;
  long add_vertex(std::span<const double>, double, const Cone&) override { return vertices++; }
  void add_tent(const TentView&) override {}
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double process_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// The best wall-clock and the best CPU time over the runs: on a shared machine the wall
// clock is what a user waits, and the CPU time (all of the process's threads, so that a
// parallel certifier counts whole) what the code costs.
struct BestTime {
  double wall = std::numeric_limits<double>::infinity();
  double cpu = std::numeric_limits<double>::infinity();
  template <class Run>
  void time(Run&& run) {
    const auto started = std::chrono::steady_clock::now();
    const double cpu_started = process_cpu_seconds();
    run();
    cpu = std::min(cpu, process_cpu_seconds() - cpu_started);
    wall = std::min(wall, seconds_since(started));
  }
};

double parse_time(const std::string& text, const char* option) {
  const auto value = parse_double(text);
  if (!value) throw InputError(option, 0, "'" + text + "' is not a finite number");
  return *value;
}

struct DoubleRun {
  bool completed = false;
  long tents = 0;
  std::string error;  // why it stopped, when a double decision broke the pitcher's contract
};

// The kernel's Pitcher with plain double decisions, driven as pitch_slab drives the exact
// one for a field that does not change in time (the apex's own cone checked, the apex
// lowered for it when it is stricter, the base set aside when no apex is left).
DoubleRun pitch_with_double_decisions(const SpaceMesh& mesh, const ConeField& field,
                                      std::span<const double> times, double start,
                                      std::span<const Cone> cones, const PitchOptions& options) {
  CountingSink sink;
  std::vector<double> front(times.begin(), times.end());
  if (front.empty()) front.assign(mesh.vertex_count(), start);
  const auto pitcher = make_double_decision_pitcher(mesh, front, cones, options, sink);
  while (auto tent = pitcher->propose()) {
    const Cone cone = field.at(tent->base, mesh.point(tent->base), tent->apex);
    if (!pitcher->satisfies(*tent, cone) && !pitcher->adjust(*tent, cone)) {
      pitcher->set_aside(tent->base);
      continue;
    }
    pitcher->commit(*tent, cone);
  }
  return {pitcher->finished(), pitcher->stats().tents, {}};
}

// As `tents pitch`: auto is the paper's mode on an acute mesh with isotropic cones, the box
// rule otherwise (the pitch command's --allow-non-acute has no counterpart here).
SpaceMesh build_mesh(const SpaceMeshData& data, const std::string& mode_name, ProgressMode* mode) {
  if (mode_name != "auto") {
    const auto named = progress_mode_from_name(mode_name);
    if (!named) {
      throw InputError("--mode", 0,
                       "unknown mode '" + mode_name +
                           "' (auto, paper, box, hybrid, erickson, ngstents-edge, ngstents-vol)");
    }
    *mode = *named;
    if (*named != ProgressMode::paper) return SpaceMesh::build(data, MeshOptions{false});
  }
  try {
    SpaceMesh mesh = SpaceMesh::build(data, MeshOptions{true});
    if (mode_name == "auto") *mode = ProgressMode::paper;
    return mesh;
  } catch (const NonAcuteError& e) {
    if (mode_name == "paper") throw InputError(e.file(), e.line(), e.message("use --mode box"));
  }
  *mode = ProgressMode::box;
  return SpaceMesh::build(data, MeshOptions{false});
}

// stdout carries the JSON with --json -; the table then goes to stderr.
std::ostream& table_stream(const std::string& json) {
  return json == "-" ? std::cerr : std::cout;
}

void write_json(const std::string& path, const nlohmann::ordered_json& report) {
  if (path.empty()) return;
  if (path == "-") {
    std::cout << report.dump(2) << "\n";
  } else {
    write_report_file(path, report);
  }
}

void check_json_path(const std::string& path) {
  // Opened (and removed) before any work, so that an unusable path costs no run.
  if (!path.empty() && path != "-") TempOutput probe(path);
}

int run_bench_pitch(const BenchPitchArguments& args) {
  check_json_path(args.json);
  const SpaceMeshData data = read_space_mesh(args.mesh);
  ProgressMode mode = ProgressMode::paper;
  const SpaceMesh mesh = build_mesh(data, args.mode, &mode);
  const auto heuristic = heuristic_from_name(args.heuristic);
  if (!heuristic) {
    throw InputError("--heuristic", 0,
                     "unknown heuristic '" + args.heuristic +
                         "' (lowest-apex, face-angle, max-volume, lowest-node)");
  }
  PitchOptions options;
  options.end_time = parse_time(args.until, "--until");
  options.heuristic = *heuristic;
  const double start = parse_time(args.start, "--start");
  std::vector<double> times;
  if (data.times) {
    for (const auto& t : *data.times) times.push_back(nearest_double(t));
    // As `tents pitch`: the field is asked about these times, so they are checked first.
    for (std::size_t v = 0; v < times.size(); ++v) {
      if (!(std::isfinite(times[v]) && times[v] <= options.end_time)) {
        throw InputError(args.mesh, data.times_line,
                         "the initial time of vertex " + std::to_string(v) +
                             " is not a finite double at or below the slab end --until " +
                             args.until);
      }
    }
  } else if (!(options.end_time > start)) {
    throw InputError("--until", 0, "the slab end must lie above the start time");
  }
  const auto field = pitch_field(args.field, data.vertex_count(), data.slopes, args.mesh);
  std::vector<Cone> cones(mesh.vertex_count());
  bool isotropic = true;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    cones[v] = field->at(v, mesh.point(v), times.empty() ? start : times[v]);
    isotropic = isotropic && (cones[v].isotropic || !mesh.active(v));
  }
  if (args.mode == "auto" && mode == ProgressMode::paper && !isotropic) mode = ProgressMode::box;
  options.mode = mode;

  // --threads N != 1: the same slab on N threads (the round schedule), each run right after
  // a serial one, so that both see the machine's load alike.
  const bool parallel = args.threads != 1;
  ParallelOptions parallel_options;
  parallel_options.threads = args.threads;
  BestTime exact_time;
  BestTime parallel_time;
  SlabResult result;
  SlabResult parallel_result;
  FilterStats filter;
  const auto stuck = [&](const SlabResult& slab) {
    std::cerr << "error: " << args.mesh << ": the front got stuck before t = " << args.until
              << " in " << progress_mode_name(mode) << " mode at " << describe_stuck_bases(slab)
              << "\n";
    return kNotCompleted;
  };
  for (int r = 0; r < args.repeat; ++r) {
    CountingSink sink;
    filter_stats() = {};
    exact_time.time([&] { result = pitch_slab(mesh, *field, times, start, options, sink); });
    filter = filter_stats();
    if (!result.completed) return stuck(result);
    if (parallel) {
      CountingSink parallel_sink;
      parallel_time.time([&] {
        parallel_result =
            pitch_slab(mesh, *field, times, start, options, parallel_sink, parallel_options);
      });
      if (!parallel_result.completed) return stuck(parallel_result);
    }
  }
  const long tents = result.stats.tents;
  const double decisions = static_cast<double>(filter.decided_by_filter + filter.needed_exact);

  BestTime double_time;
  DoubleRun plain;
  for (int r = 0; r < args.repeat && plain.error.empty(); ++r) {
    double_time.time([&] {
      try {
        plain = pitch_with_double_decisions(mesh, *field, times, start, cones, options);
      } catch (const std::exception& e) {
        // Rounding can make a double decision contradict an exact one (an initial front
        // that is causal only exactly, say): the benchmark says so and goes on.
        plain = {false, 0, e.what()};
      }
    });
  }

  std::optional<BestTime> reference_time;
  DoubleReferenceResult reference;
  if (isotropic) {
    reference_time.emplace();
    for (int r = 0; r < args.repeat; ++r) {
      reference_time->time(
          [&] { reference = pitch_double_reference(mesh, times, start, options.end_time, cones); });
    }
  }
  const double best = exact_time.wall;
  // Per tent, since two pitchers need not pitch the same number of tents.
  const double exact_ns = tents > 0 ? best * 1e9 / static_cast<double>(tents) : 0.0;
  const auto ns_per_tent = [](double seconds, long count) {
    return count > 0 ? seconds * 1e9 / static_cast<double>(count) : 0.0;
  };
  const auto ratio = [exact_ns](double ns) { return ns > 0 && exact_ns > 0 ? exact_ns / ns : 0.0; };
  // The same ratio in CPU time (per tent).
  const auto cpu_ratio = [&](double cpu, long count) {
    return cpu > 0 && count > 0 && tents > 0 && exact_time.cpu > 0
               ? (exact_time.cpu / static_cast<double>(tents)) / (cpu / static_cast<double>(count))
               : 0.0;
  };

  nlohmann::ordered_json report;
  report["mesh"] = args.mesh;
  report["dimension"] = mesh.dimension();
  double load[1] = {0.0};
  report["load_average"] = getloadavg(load, 1) == 1 ? nlohmann::ordered_json(load[0]) : nullptr;
  int active = 0;
  for (int v = 0; v < mesh.vertex_count(); ++v) active += mesh.active(v) ? 1 : 0;
  report["space_vertices"] = active;
  report["field"] = field->description();
  report["heuristic"] = heuristic_name(options.heuristic);
  report["mode"] = progress_mode_name(mode);
  report["until"] = args.until;
  report["repeat"] = args.repeat;
  report["tents"] = tents;
  report["simplices"] = result.stats.simplices;
  report["seconds"] = best;
  report["cpu_seconds"] = exact_time.cpu;
  report["ns_per_tent"] = exact_ns;
  report["tents_per_second"] = best > 0 ? static_cast<double>(tents) / best : 0.0;
  report["decisions"] = filter.decided_by_filter + filter.needed_exact;
  report["decisions_per_tent"] = tents > 0 ? decisions / static_cast<double>(tents) : 0.0;
  report["exact_share"] =
      decisions > 0 ? static_cast<double>(filter.needed_exact) / decisions : 0.0;
  // Of the decisions, those of the second filter (double-word, before any exact stage).
  report["double_word_share"] =
      decisions > 0 ? static_cast<double>(filter.decided_by_double_word) / decisions : 0.0;
  report["double_completed"] = plain.completed;
  report["double_tents"] = plain.tents;
  report["double_seconds"] = double_time.wall;
  report["double_cpu_seconds"] = double_time.cpu;
  report["double_ns_per_tent"] = ns_per_tent(double_time.wall, plain.tents);
  report["exact_over_double"] = ratio(ns_per_tent(double_time.wall, plain.tents));
  report["exact_over_double_cpu"] = cpu_ratio(double_time.cpu, plain.tents);
  if (!plain.error.empty()) report["double_error"] = plain.error;
  report["threads"] = parallel ? parallel_result.rounds.threads : 1;
  if (parallel) {
    const RoundStats& rounds = parallel_result.rounds;
    const PitchStats& ps = parallel_result.stats;
    report["parallel_seconds"] = parallel_time.wall;
    report["parallel_cpu_seconds"] = parallel_time.cpu;
    report["speedup"] = parallel_time.wall > 0 ? best / parallel_time.wall : 0.0;
    // The round schedule pitches the serial run's tents (parallel_pitch.hpp): the counts agree.
    report["parallel_same_counts"] =
        ps.tents == result.stats.tents && ps.simplices == result.stats.simplices &&
        ps.largest_group == result.stats.largest_group && ps.levels == result.stats.levels &&
        parallel_result.set_aside == result.set_aside;
    report["rounds"] = rounds.rounds ? nlohmann::ordered_json(rounds.round_count) : nullptr;
    report["round_tents"] = rounds.round_tents;
    report["largest_round"] = rounds.largest_round;
    report["mean_round"] = rounds.round_count > 0 ? static_cast<double>(rounds.round_tents) /
                                                        static_cast<double>(rounds.round_count)
                                                  : 0.0;
    report["parallel_rounds"] = rounds.parallel_rounds;
    report["serial_steps"] = rounds.serial_steps;
    report["round_speedup_bound"] =
        rounds.round_span > 0
            ? static_cast<double>(rounds.round_tents) / static_cast<double>(rounds.round_span)
            : 0.0;
    if (!rounds.serial_reason.empty()) report["serial_reason"] = rounds.serial_reason;
  } else {
    for (const char* key :
         {"parallel_seconds", "parallel_cpu_seconds", "speedup", "parallel_same_counts", "rounds",
          "round_tents", "largest_round", "mean_round", "parallel_rounds", "serial_steps",
          "round_speedup_bound"}) {
      report[key] = nullptr;
    }
  }
  if (reference_time) {
    report["reference_completed"] = reference.completed;
    report["reference_tents"] = reference.tents;
    report["reference_seconds"] = reference_time->wall;
    report["reference_cpu_seconds"] = reference_time->cpu;
    report["reference_ns_per_tent"] = ns_per_tent(reference_time->wall, reference.tents);
    report["exact_over_reference"] = ratio(ns_per_tent(reference_time->wall, reference.tents));
    report["exact_over_reference_cpu"] = cpu_ratio(reference_time->cpu, reference.tents);
  } else {
    for (const char* key :
         {"reference_completed", "reference_tents", "reference_seconds", "reference_cpu_seconds",
          "reference_ns_per_tent", "exact_over_reference", "exact_over_reference_cpu"}) {
      report[key] = nullptr;
    }
  }

  std::ostream& out = table_stream(args.json);
  const auto line = [&out](const char* key, const std::string& value) {
    out << std::left << std::setw(23) << key << value << "\n";
  };
  const auto number = [](const nlohmann::ordered_json& v) {
    if (v.is_null()) return std::string("- (anisotropic cones)");
    std::ostringstream s;
    s << std::setprecision(4) << v.get<double>();
    return s.str();
  };
  line("tents", std::to_string(tents));
  line("seconds", number(report["seconds"]) + " (best of " + std::to_string(args.repeat) + ")");
  line("cpu_seconds", number(report["cpu_seconds"]) + " (process CPU)");
  line("ns_per_tent", number(report["ns_per_tent"]));
  line("decisions_per_tent", number(report["decisions_per_tent"]));
  line("exact_share", number(report["exact_share"]));
  line("double_word_share", number(report["double_word_share"]));
  line("double_tents", std::to_string(plain.tents) + " (the kernel's Pitcher, double decisions)");
  line("double_seconds", number(report["double_seconds"]));
  line("double_ns_per_tent", number(report["double_ns_per_tent"]));
  line("double_cpu_seconds", number(report["double_cpu_seconds"]));
  line("exact_over_double", number(report["exact_over_double"]) +
                                " (CPU time: " + number(report["exact_over_double_cpu"]) + ")");
  line("reference_tents", report["reference_tents"].is_null()
                              ? number(report["reference_tents"])
                              : std::to_string(reference.tents) + " (the plain-double reference)");
  line("reference_seconds", number(report["reference_seconds"]));
  line("reference_ns_per_tent", number(report["reference_ns_per_tent"]));
  line("reference_cpu_seconds", number(report["reference_cpu_seconds"]));
  line("exact_over_reference", report["exact_over_reference"].is_null()
                                   ? number(report["exact_over_reference"])
                                   : number(report["exact_over_reference"]) + " (CPU time: " +
                                         number(report["exact_over_reference_cpu"]) + ")");
  if (parallel) {
    line("threads", std::to_string(parallel_result.rounds.threads) +
                        (parallel_result.rounds.rounds
                             ? " (rounds)"
                             : " (serial: " + parallel_result.rounds.serial_reason + ")"));
    line("parallel_seconds",
         number(report["parallel_seconds"]) + " (best of " + std::to_string(args.repeat) + ")");
    line("speedup", number(report["speedup"]) + " (seconds / parallel_seconds)");
    line("rounds", report["rounds"].is_null()
                       ? std::string("-")
                       : std::to_string(parallel_result.rounds.round_count) + " (mean " +
                             number(report["mean_round"]) + " tents, largest " +
                             std::to_string(parallel_result.rounds.largest_round) + ")");
    line("round_speedup_bound", number(report["round_speedup_bound"]));
  }
  write_json(args.json, report);
  return kSuccess;
}

// The process's peak resident set (ru_maxrss is in KiB on Linux): reading the file counts.
long peak_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<long>(usage.ru_maxrss) * 1024;
}

int run_bench_certify(const BenchCertifyArguments& args) {
  check_json_path(args.json);
  auto started = std::chrono::steady_clock::now();
  SpaceTimeMeshData data = read_spacetime_mesh(args.mesh, {.compact = true});  // as certify
  const double read_seconds = seconds_since(started);
  verify::CertifyOptions options;  // `tents certify FILE`'s defaults: the file's cones
  options.weld = true;
  options.threads = args.threads;
  BestTime certify_time;
  verify::Certificate certificate;
  for (int r = 0; r < args.repeat; ++r) {
    // The last run takes the mesh, as tents certify does.
    certify_time.time([&] {
      certificate = r + 1 < args.repeat ? verify::certify(data, options)
                                        : verify::certify(std::move(data), options);
    });
  }
  const double best = certify_time.wall;
  nlohmann::ordered_json report;
  report["mesh"] = args.mesh;
  report["certified"] = certificate.certified;
  report["vertices"] = certificate.vertices;
  report["simplices"] = certificate.simplices;
  report["repeat"] = args.repeat;
  report["read_seconds"] = read_seconds;
  report["seconds"] = best;
  report["cpu_seconds"] = certify_time.cpu;
  report["simplices_per_second"] =
      best > 0 ? static_cast<double>(certificate.simplices) / best : 0.0;
  report["peak_bytes"] = peak_bytes();
  report["threads"] = args.threads;
  nlohmann::ordered_json stages = nlohmann::ordered_json::object();
  for (const auto& stage : certificate.stages)
    stages[stage.name] = {{"seconds", stage.seconds},
                          {"cpu_seconds", stage.cpu_seconds},
                          {"peak_bytes", stage.peak_bytes}};
  report["stages"] = stages;  // of the last run
  std::ostream& out = table_stream(args.json);
  const auto line = [&out](const char* key, const std::string& value) {
    out << std::left << std::setw(22) << key << value << "\n";
  };
  const auto number = [](double v) {
    std::ostringstream s;
    s << std::setprecision(4) << v;
    return s.str();
  };
  line("certified", certificate.certified ? "yes" : "NO");
  line("simplices", std::to_string(certificate.simplices));
  line("read_seconds", number(read_seconds));
  line("seconds", number(best) + " (best of " + std::to_string(args.repeat) + ")");
  line("cpu_seconds", number(certify_time.cpu) + " (process CPU)");
  line("simplices_per_second", number(report["simplices_per_second"].get<double>()));
  line("peak_bytes", std::to_string(peak_bytes()) + " (the process peak)");
  for (const auto& stage : certificate.stages) {
    line(("  " + stage.name).c_str(), number(stage.seconds) + " s (CPU " +
                                          number(stage.cpu_seconds) + " s, peak " +
                                          std::to_string(stage.peak_bytes >> 20) + " MiB)");
  }
  write_json(args.json, report);
  return certificate.certified ? kSuccess : kNotCompleted;
}

}  // namespace

void add_bench_command(CLI::App& app, int* exit_code) {
  CLI::App* bench = app.add_subcommand("bench", "Time the kernel and the certifier alone");
  bench->require_subcommand(1);

  auto p = std::make_shared<BenchPitchArguments>();
  CLI::App* pitch = bench->add_subcommand(
      "pitch",
      "Pitch with no output (a counting sink), then the same Pitcher with plain double "
      "decisions and a plain-double reference pitcher, on the same mesh in the same run");
  pitch->add_option("SPACE_MESH", p->mesh, "Space mesh (.msh, .sm, .off, .obj, .ply)")->required();
  pitch->add_option("--until", p->until, "Slab end time T")->required();
  pitch->add_option("--start", p->start, "Start time of a flat initial front (default 0)");
  p->field.add_to(*pitch, true);
  pitch->add_option("--heuristic", p->heuristic,
                    "Base choice: lowest-node (default here: what the reference does), "
                    "lowest-apex, face-angle, max-volume");
  pitch->add_option("--mode", p->mode, "Progress rule, as tents pitch --mode")
      ->capture_default_str();
  pitch->add_option("--repeat", p->repeat, "Runs of each pitcher; the best time counts")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  pitch
      ->add_option("--threads", p->threads,
                   "Also pitch on N threads (the round schedule) and time it against one; 0: "
                   "every core")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  pitch->add_option("--json", p->json, "Write the numbers as JSON (- for stdout)");
  pitch->footer(
      "Keys: tents, simplices, seconds (pitch_slab, exact; best of --repeat; cpu_seconds:\n"
      "the best CPU time of the process, what counts on a busy machine), ns_per_tent,\n"
      "tents_per_second, decisions (predicate decisions), decisions_per_tent, exact_share\n"
      "(the share of decisions that reached an exact stage), double_word_share (the share\n"
      "decided by the second, double-word filter);\n"
      "double_tents, double_seconds, double_ns_per_tent, exact_over_double: the kernel's own\n"
      "Pitcher with every causality decision in plain double (make_double_decision_pitcher:\n"
      "the number policy is a template parameter of the Pitcher, used only here), driven by\n"
      "propose / commit at the field's cone;\n"
      "reference_tents, reference_seconds, reference_ns_per_tent, exact_over_reference: a\n"
      "~100-line plain-double reference pitcher (kernel/include/tents/pitch/\n"
      "double_reference_pitcher.hpp: lowest vertex first, binary heap, cone-plane apex in\n"
      "double, isotropic cones at the start, causality only), null on anisotropic cones.\n"
      "double_cpu_seconds and reference_cpu_seconds likewise. Ratios are per tent (ns per\n"
      "tent, exact / the other; *_cpu: in CPU time). Neither double pitcher's tents are\n"
      "confirmed: they are yardsticks, never output.\n"
      "threads (1 unless --threads), and with --threads N != 1: parallel_seconds and\n"
      "parallel_cpu_seconds (pitch_slab on N threads, the round schedule of\n"
      "tents/pitch/parallel_pitch.hpp: the serial run's tents in round order; each parallel run\n"
      "follows a serial one), speedup (seconds / parallel_seconds), parallel_same_counts\n"
      "(tents, simplices, k, levels and set-asides equal the serial run's), rounds,\n"
      "round_tents, largest_round, mean_round, parallel_rounds (split over threads),\n"
      "serial_steps (no base ready), round_speedup_bound (round_tents over the sum of\n"
      "ceil(round / N): the best the rounds allow at equal tent costs), serial_reason (when\n"
      "the heuristic or mode keeps the serial loop); null without --threads. load_average: the\n"
      "machine's 1-minute load when the report was made.\n"
      "Examples:\n"
      "  tents bench pitch meshes/data/strip-equilateral.sm --until 1 --slope 1\n"
      "  tents bench pitch lattice-129.sm --until 0.25 --slope 1 --repeat 5 --json bench.json\n"
      "  tents bench pitch lattice-129.sm --until 0.25 --slope 1 --threads 2\n"
      "  tents bench pitch meshes/data/interval-10.sm --until 2 --wave-speed 2 --json -");
  pitch->callback([p, exit_code] { *exit_code = run_bench_pitch(*p); });

  auto c = std::make_shared<BenchCertifyArguments>();
  CLI::App* certify = bench->add_subcommand(
      "certify", "Certify as tents certify FILE does (the file's cones) and time it");
  certify->add_option("SPACETIME_MESH", c->mesh, "Space-time mesh (.msh, .vtk, .vtu, .stm)")
      ->required();
  certify->add_option("--repeat", c->repeat, "Runs of the certifier; the best time counts")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  certify->add_option("--json", c->json, "Write the numbers as JSON (- for stdout)");
  certify->add_option("--threads", c->threads, "Threads for the certifier (0: every core)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  certify->footer(
      "Keys: certified, vertices, simplices, repeat, read_seconds (reading the file),\n"
      "seconds (certify alone, best of --repeat), cpu_seconds (its best process CPU time,\n"
      "all threads), simplices_per_second, peak_bytes (the PROCESS's peak resident memory,\n"
      "getrusage ru_maxrss: the mesh as read included), threads, stages (each stage's\n"
      "seconds, cpu_seconds and the process peak at its end, in the last run).\n"
      "Exit 1 when the file does not certify.\n"
      "Examples:\n"
      "  tents bench certify slab.stm\n"
      "  tents bench certify slab.stm --repeat 3 --json certify-bench.json");
  certify->callback([c, exit_code] { *exit_code = run_bench_certify(*c); });
}

}  // namespace tents::cli
