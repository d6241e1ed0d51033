#include "tents/support/counterexample.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>

#include "tents/number/format.hpp"
#include "tents/number/rational.hpp"

namespace tents::support {

namespace {

// A coordinate read from a file may be any rational; the generators only make doubles, but
// a rational that is not a double is still written exactly, as p/q.
std::string exact_number(const Rational& q) {
  double d = 0.0;
  if (exactly_double(q, &d)) return exact_decimal(d);
  return exact_text(q);
}

std::string quoted(const std::string& s) {
  std::string out(1, '\'');
  for (char ch : s) {
    if (ch == '\'') {
      out.append("'\\''");
    } else {
      out.push_back(ch);
    }
  }
  out.push_back('\'');
  return out;
}

}  // namespace

void write_space_mesh(const SpaceMeshData& data, std::ostream& out,
                      const std::optional<std::vector<double>>& times,
                      const std::optional<std::vector<double>>& slopes) {
  const int n = data.dimension;
  const std::size_t nv = data.coordinates.size() / static_cast<std::size_t>(n);
  const std::size_t ns = data.simplices.size() / static_cast<std::size_t>(n + 1);
  out << "tents-space 1\ndimension " << n << "\nvertices " << nv << "\n";
  for (std::size_t v = 0; v < nv; ++v) {
    for (int j = 0; j < n; ++j) out << (j ? " " : "") << exact_number(data.coordinates[v * n + j]);
    out << "\n";
  }
  out << "simplices " << ns << "\n";
  for (std::size_t s = 0; s < ns; ++s) {
    for (int i = 0; i <= n; ++i) out << (i ? " " : "") << data.simplices[s * (n + 1) + i];
    out << "\n";
  }
  if (times) {
    out << "times " << times->size() << "\n";
    for (double t : *times) out << exact_decimal(t) << "\n";
  } else if (data.times) {
    out << "times " << data.times->size() << "\n";
    for (const Rational& t : *data.times) out << exact_number(t) << "\n";
  }
  if (slopes) {
    out << "slopes " << slopes->size() << "\n";
    for (double s : *slopes) out << exact_decimal(s) << "\n";
  } else if (data.slopes) {
    out << "slopes " << data.slopes->size() << "\n";
    for (const Rational& s : *data.slopes) out << exact_number(s) << "\n";
  }
}

std::string counterexample_root() {
  if (const char* dir = std::getenv("TENTS_COUNTEREXAMPLES"); dir && *dir) return dir;
  const char* tmp = std::getenv("TMPDIR");
  return std::string(tmp && *tmp ? tmp : "/tmp") + "/tents-counterexamples";
}

std::string save_counterexample(const std::string& name, const Scenario& scenario,
                                const std::string& failure) {
  namespace fs = std::filesystem;
  std::string safe = name;
  for (char& ch : safe) {
    if (ch == '/' || ch == ' ') ch = '_';
  }
  const fs::path dir = fs::path(counterexample_root()) / safe;
  std::error_code error;
  fs::create_directories(dir, error);
  {
    std::ofstream out(dir / "space.sm");
    std::optional<std::vector<double>> times;
    if (!scenario.flat()) times = scenario.initial_times;
    std::optional<std::vector<double>> slopes;
    if (scenario.field.kind == FieldKind::per_vertex) slopes = scenario.field.vertex_slopes;
    write_space_mesh(scenario.mesh.data, out, times, slopes);
  }
  std::string field_args;
  for (const std::string& arg : scenario.field.cli_arguments()) {
    field_args += ' ';
    field_args += quoted(arg);
  }
  {
    std::ofstream out(dir / "reproduce.sh");
    out << "#!/bin/sh\n# " << name << ": " << failure << "\n# " << describe(scenario) << "\n"
        << "# The mesh file carries the initial front (times) and per-vertex slopes, if any.\n"
        << "cd \"$(dirname \"$0\")\"\n"
        << "TENTS=${TENTS:-tents}\n"
        << "\"$TENTS\" pitch space.sm --until " << exact_decimal(scenario.end_time) << " -o out.stm"
        << field_args << " --heuristic " << heuristic_name(scenario.heuristic)
        << (scenario.split_1d ? " --split" : "") << " --report pitch.json --certify\n"
        << "\"$TENTS\" certify out.stm --report certify.json\n";
  }
  fs::permissions(dir / "reproduce.sh", fs::perms::owner_exec | fs::perms::group_exec,
                  fs::perm_options::add, error);
  {
    std::ofstream out(dir / "case.txt");
    out << name << "\n"
        << failure << "\n"
        << describe(scenario) << "\nfield spec: " << scenario.field.spec()
        << "\nslab end T: " << exact_decimal(scenario.end_time) << "\n";
  }
  return dir.string();
}

}  // namespace tents::support
