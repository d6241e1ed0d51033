#include "certify_command.hpp"

#include <iostream>
#include <optional>
#include <sstream>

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
  long k = -1;
  std::string domain_volume;
  std::string report;
  std::string order;
  std::string numbers = "exact";
  std::string weld = "auto";
  bool quiet = false;
  FieldOptions field;
  std::string lipschitz;
};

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

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int run_certify(const CertifyArguments& args) {
  const SpaceTimeMeshData data = read_spacetime_mesh(args.mesh);
  verify::CertifyOptions options;
  options.cones = certify_cones(args.field, data);
  if (!args.lipschitz.empty()) {
    const auto l = parse_rational(args.lipschitz);
    if (!l || *l < 0)
      throw InputError("--lipschitz", 0, "'" + args.lipschitz + "' is not a number >= 0");
    options.lipschitz = *l;
  }
  if (args.k >= 0) options.max_group = args.k;
  if (!args.domain_volume.empty()) {
    const auto v = parse_rational(args.domain_volume);
    if (!v || *v <= 0)
      throw InputError("--domain-volume", 0,
                       "'" + args.domain_volume + "' is not a positive number");
    options.domain_volume = *v;
  }
  if (args.numbers != "exact" && args.numbers != "double") {
    throw InputError("--numbers", 0, "expected 'exact' or 'double', got '" + args.numbers + "'");
  }
  options.numbers_as_doubles = args.numbers == "double";
  if (args.weld == "auto") {
    options.weld = ends_with(args.mesh, ".vtk") || ends_with(args.mesh, ".VTK");
  } else if (args.weld == "on" || args.weld == "off") {
    options.weld = args.weld == "on";
  } else {
    throw InputError("--weld", 0, "expected auto, on or off, got '" + args.weld + "'");
  }
  const verify::Certificate certificate = verify::certify(data, options);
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
  certify->add_option("--k", args->k, "Largest coupled group allowed (part of the verdict)");
  certify->add_option("--domain-volume", args->domain_volume,
                      "Space domain measure V: the total volume must be V x slab height");
  certify->add_option("--report", args->report, "Write the JSON report");
  certify->add_option("--order", args->order, "Write the solve schedule: simplex group level");
  certify->add_option("--numbers", args->numbers,
                      "exact (default: decimals are the rationals they spell) or double");
  certify->add_option("--weld", args->weld,
                      "Merge points with equal coordinates: auto (on for .vtk), on, off");
  certify->add_option("--lipschitz", args->lipschitz,
                      "A Lipschitz constant L of the slope in space: decide each interior face "
                      "against the smallest slope at its vertices minus L x the face's space "
                      "diameter (exactly)");
  certify->add_flag("-q,--quiet", args->quiet, "No summary on stdout");
  certify->footer(
      "Examples:\n"
      "  tents certify slab.stm\n"
      "  tents certify slab.msh --wave-speed 2 --k 6 --domain-volume 3/4 --order order.txt\n"
      "  tents certify ngstents.vtk --wave-speed 1 --numbers double\n"
      "  tents certify slab.stm --field ramp:1,0.5 --lipschitz 0.5");
  certify->callback([args, exit_code] { *exit_code = run_certify(*args); });
}

}  // namespace tents::cli
