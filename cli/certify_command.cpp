#include "certify_command.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <iostream>
#include <optional>
#include <sstream>
#include <tuple>
#include <utility>

#include "exit_codes.hpp"
#include "field_options.hpp"
#include "report_file.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "tents/number/parse.hpp"
#include "tents/verify/certify.hpp"

namespace tents::cli {
namespace {

struct CertifyArguments {
  std::string mesh;
  std::string k;  // text, so that a negative or fractional K gets our own error
  bool k_given = false;
  std::string domain_volume;
  std::string domain;  // --domain SPACE_MESH
  std::string t0, t1;
  std::string report;
  std::string order;
  std::string numbers = "exact";
  std::string weld = "on";
  bool quiet = false;
  FieldOptions field;
  std::string lipschitz;
};

// K is a group size: a count, so digits only. A negative K used to mean "no bound", which
// turned a typo into a silent pass.
long parse_max_group(const std::string& text) {
  long value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) {
    return std::isdigit(c) != 0;
  });
  if (!digits || error != std::errc() || ptr != end) {
    throw InputError("--k", 0,
                     "'" + text + "' is not a non-negative integer (the largest group allowed)");
  }
  return value;
}

// The certificate has no field for --lipschitz yet (certify.hpp belongs to the coverage
// work): the report states it as its first member, "lipschitz": {"exact", "decimal"} or null.
std::string with_lipschitz(const std::string& json, const std::optional<Rational>& lipschitz) {
  const std::string value = lipschitz ? "{\"exact\": \"" + exact_text(*lipschitz) +
                                            "\", \"decimal\": \"" +
                                            approximate_decimal(*lipschitz, 20) + "\"}"
                                      : "null";
  const std::size_t brace = json.find('{');
  if (brace == std::string::npos) return json;
  return json.substr(0, brace + 1) + "\n  \"lipschitz\": " + value + "," + json.substr(brace + 1);
}

int run_certify(const CertifyArguments& args) {
  // The compact form: doubles (with the exact exceptions aside), a fraction of the memory.
  SpaceTimeMeshData data = read_spacetime_mesh(args.mesh, {.compact = true});
  verify::CertifyOptions options;
  options.cones = certify_cones(args.field, data);
  if (!args.lipschitz.empty()) {
    const auto l = parse_rational(args.lipschitz);
    if (!l || *l < 0)
      throw InputError("--lipschitz", 0, "'" + args.lipschitz + "' is not a number >= 0");
    options.lipschitz = *l;
  }
  if (args.k_given) options.max_group = parse_max_group(args.k);
  if (!args.domain_volume.empty()) {
    const auto v = parse_rational(args.domain_volume);
    if (!v || *v <= 0)
      throw InputError("--domain-volume", 0,
                       "'" + args.domain_volume + "' is not a positive number");
    options.domain_volume = *v;
  }
  if (!args.domain.empty()) options.domain = read_space_mesh(args.domain);
  for (const auto& [text, target, name] :
       {std::tuple{&args.t0, &options.t0, "--t0"}, std::tuple{&args.t1, &options.t1, "--t1"}}) {
    if (text->empty()) continue;
    const auto v = parse_rational(*text);
    if (!v) throw InputError(name, 0, "'" + *text + "' is not a number (decimal or p/q)");
    *target = *v;
  }
  if (args.numbers != "exact" && args.numbers != "double") {
    throw InputError("--numbers", 0, "expected 'exact' or 'double', got '" + args.numbers + "'");
  }
  options.numbers_as_doubles = args.numbers == "double";
  // On for every format: without it, a file that repeats a point per simplex has only
  // boundary faces, and boundary faces are never checked for causality. "auto" was "on for
  // .vtk only"; it stays accepted, as "on".
  if (args.weld == "on" || args.weld == "auto") {
    options.weld = true;
  } else if (args.weld == "off") {
    options.weld = false;
  } else {
    throw InputError("--weld", 0, "expected on or off, got '" + args.weld + "'");
  }
  const verify::Certificate certificate = verify::certify(std::move(data), options);
  if (!args.order.empty()) {
    TempOutput out(args.order);
    verify::write_order(certificate, *out.stream());
    out.commit();
  }
  if (!args.report.empty()) {
    TempOutput out(args.report);
    std::ostringstream report;
    verify::write_json_report(certificate, report);
    *out.stream() << with_lipschitz(report.str(), options.lipschitz);
    out.commit();
  }
  if (!args.quiet) {
    verify::write_summary(certificate, std::cout);
    if (options.lipschitz) {
      std::cout << "  lipschitz: " << exact_text(*options.lipschitz)
                << " (each interior face decided against its smallest slope minus L x its "
                   "space diameter)\n";
    }
  }
  return certificate.certified ? kSuccess : kNotCompleted;
}

}  // namespace

void add_certify_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<CertifyArguments>();
  CLI::App* certify = app.add_subcommand(
      "certify", "Decide exactly: volumes, conformity, causality, groups (k), order, coverage");
  certify->add_option("SPACETIME_MESH", args->mesh, "Space-time mesh (.msh, .vtk, .vtu, .stm)")
      ->required();
  args->field.add_to(*certify, true, kCertifyFieldNote);
  certify->add_option("--k", args->k, "Largest coupled group allowed, K >= 0 (part of the verdict)")
      ->each([args](const std::string&) { args->k_given = true; });
  certify->add_option("--domain-volume", args->domain_volume,
                      "Space domain measure V: the total volume must be V x slab height");
  certify->add_option("--domain", args->domain,
                      "The space mesh the slab covers (its times section: the initial front); "
                      "proves coverage (docs/certificate.md)");
  certify->add_option("--t0", args->t0, "The slab's flat bottom (default: the smallest time)");
  certify->add_option("--t1", args->t1, "The slab's top (default: the largest time)");
  certify->add_option("--report", args->report, "Write the JSON report");
  certify->add_option("--order", args->order, "Write the solve schedule: simplex group level");
  certify->add_option("--numbers", args->numbers,
                      "exact (default: decimals are the rationals they spell) or double");
  certify->add_option("--weld", args->weld,
                      "Merge points with exactly equal coordinates: on (default, every format) "
                      "or off; auto is on");
  certify->add_option("--lipschitz", args->lipschitz,
                      "A Lipschitz constant L of the slope in space: decide each interior face "
                      "against the smallest slope at its vertices minus L x the face's space "
                      "diameter (exactly)");
  certify->add_flag("-q,--quiet", args->quiet, "No summary on stdout");
  certify->footer(
      "Examples:\n"
      "  tents certify slab.stm\n"
      "  tents certify slab.stm --domain space.sm --t1 1\n"
      "  tents certify slab.msh --wave-speed 2 --k 6 --domain-volume 3/4 --order order.txt\n"
      "  tents certify ngstents.vtk --wave-speed 1 --numbers double\n"
      "  tents certify slab.stm --field ramp:1,0.5 --lipschitz 0.5");
  certify->callback([args, exit_code] { *exit_code = run_certify(*args); });
}

}  // namespace tents::cli
