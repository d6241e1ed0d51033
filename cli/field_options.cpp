#include "field_options.hpp"

#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "tents/number/parse.hpp"

namespace tents::cli {
namespace {

Rational positive_number(const std::string& text, const std::string& option) {
  const auto value = parse_rational(text);
  if (!value || *value <= 0) {
    throw InputError(option, 0, "'" + text + "' is not a positive number (decimal or p/q)");
  }
  return *value;
}

// The pitcher works on doubles: a value that is not a double (1/3, 0.1) becomes the nearest.
double positive_double(const std::string& text, const std::string& option) {
  const double value = nearest_double(positive_number(text, option));
  if (!(value > 0) || !std::isfinite(value)) {
    throw InputError(option, 0, "'" + text + "' is outside the range of positive doubles");
  }
  return value;
}

std::vector<double> doubles(const std::vector<Rational>& values) {
  std::vector<double> out;
  out.reserve(values.size());
  for (const auto& v : values) out.push_back(nearest_double(v));
  return out;
}

}  // namespace

void FieldOptions::add_to(CLI::App& command, bool with_named_fields) {
  auto* group = command.add_option_group("field", "The cone field (one of these)");
  group->add_option("--wave-speed", wave_speed, "Wave speed C: slope 1/C everywhere (exact)");
  group->add_option("--slope", slope, "Slope S = tan(alpha) everywhere");
  group->add_option("--slope-file", slope_file,
                    "One slope per line (decimal or p/q), in the mesh's vertex order");
  if (with_named_fields) {
    group->add_option("--field", named, "A named field:\n" + named_field_help());
  }
  group->require_option(0, 1);
}

std::unique_ptr<ConeField> pitch_field(const FieldOptions& options, std::size_t vertex_count,
                                       const std::optional<std::vector<Rational>>& file_slopes,
                                       const std::string& mesh_file) {
  try {
    if (!options.wave_speed.empty()) {
      return wave_speed_field(positive_double(options.wave_speed, "--wave-speed"));
    }
    if (!options.slope.empty())
      return constant_slope_field(positive_double(options.slope, "--slope"));
    if (!options.slope_file.empty()) {
      return per_vertex_slope_field(doubles(read_slope_file(options.slope_file, vertex_count)));
    }
    if (!options.named.empty()) return named_field(options.named);
    if (file_slopes) return per_vertex_slope_field(doubles(*file_slopes));
  } catch (const FieldError& e) {
    throw InputError("field", 0, e.what());
  }
  throw InputError(mesh_file, 0,
                   "no cone field: give --wave-speed, --slope, --slope-file or --field, or a "
                   "mesh with a slopes section");
}

std::vector<BasicCone<Rational>> certify_cones(const FieldOptions& options,
                                               std::size_t vertex_count) {
  using ExactCone = BasicCone<Rational>;
  if (!options.wave_speed.empty()) {
    ExactCone cone;
    cone.speed = positive_number(options.wave_speed, "--wave-speed");
    return {cone};
  }
  if (!options.slope.empty())
    return {ExactCone::from_slope(positive_number(options.slope, "--slope"))};
  if (!options.slope_file.empty()) {
    std::vector<ExactCone> cones;
    for (const auto& s : read_slope_file(options.slope_file, vertex_count))
      cones.push_back(ExactCone::from_slope(s));
    return cones;
  }
  return {};
}

}  // namespace tents::cli
