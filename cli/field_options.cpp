#include "field_options.hpp"

#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "tents/number/parse.hpp"

namespace tents::cli {

const char* const kCertifyFieldNote =
    "  certify evaluates the field at every vertex (x, t) as pitch does, with the parameters\n"
    "  as the rationals they denote: ramp and layered exactly; sine and pulse as a rigorous\n"
    "  LOWER bound of the slope and aniso's metric as a rigorous upper bound. pitch gives the\n"
    "  kernel that cone or the nearest stricter double cone, so a mesh pitched with a field\n"
    "  certifies with the same field\n";

namespace {

Rational positive_number(const std::string& text, const std::string& option) {
  const auto value = parse_rational(text);
  if (!value || *value <= 0) {
    throw InputError(option, 0, "'" + text + "' is not a positive number (decimal or p/q)");
  }
  return *value;
}

// A field's own complaint, tied to where its numbers came from.
template <class Make>
std::unique_ptr<ConeField> located_field(const std::string& where, Make make) {
  try {
    return make();
  } catch (const FieldError& e) {
    throw InputError(where, 0, e.what());
  }
}

}  // namespace

std::vector<BasicCone<Rational>> named_field_cones(const std::string& spec,
                                                   const SpaceTimeMeshData& mesh) {
  FieldSpec field;
  try {
    field = parse_field_spec(spec);
  } catch (const FieldError& e) {
    throw InputError("--field", 0, e.what());
  }
  const auto n = static_cast<std::size_t>(mesh.space_dimension);
  if (field.kind == FieldSpec::Kind::aniso) return {exact_cone(field, {}, Rational(0), 0)};
  std::vector<BasicCone<Rational>> cones;
  cones.reserve(mesh.vertex_count());
  std::vector<Rational> compact_point(n + 1);  // the compact form holds no Rationals
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    if (mesh.compact) {
      for (std::size_t j = 0; j <= n; ++j) compact_point[j] = mesh.coordinate(v * (n + 1) + j);
    }
    const std::span<const Rational> point(
        mesh.compact ? compact_point.data() : mesh.coordinates.data() + v * (n + 1), n + 1);
    try {
      cones.push_back(exact_cone(field, point.first(n), point[n], static_cast<long>(v)));
    } catch (const FieldError& e) {
      throw InputError(mesh.file, mesh.vertex_line(v), e.what());
    }
  }
  return cones;
}

void FieldOptions::add_to(CLI::App& command, bool with_named_fields,
                          const std::string& named_note) {
  auto* group = command.add_option_group("field", "The cone field (one of these)");
  group->add_option("--wave-speed", wave_speed, "Wave speed C: slope 1/C everywhere (exact)");
  group->add_option("--slope", slope, "Slope S = tan(alpha) everywhere");
  group->add_option("--slope-file", slope_file,
                    "One slope per line (decimal or p/q), in the mesh's vertex order");
  if (with_named_fields) {
    group->add_option("--field", named, "A named field:\n" + named_field_help() + named_note);
  }
  group->require_option(0, 1);
}

std::unique_ptr<ConeField> pitch_field(const FieldOptions& options, std::size_t vertex_count,
                                       const std::optional<std::vector<Rational>>& file_slopes,
                                       const std::string& mesh_file) {
  if (!options.wave_speed.empty()) {
    const Rational c = positive_number(options.wave_speed, "--wave-speed");
    return located_field("--wave-speed", [&] { return wave_speed_field(c); });
  }
  if (!options.slope.empty()) {
    const Rational s = positive_number(options.slope, "--slope");
    return located_field("--slope", [&] { return constant_slope_field(s); });
  }
  if (!options.slope_file.empty()) {
    const std::vector<Rational> slopes = read_slope_file(options.slope_file, vertex_count);
    return located_field(options.slope_file, [&] { return per_vertex_slope_field(slopes); });
  }
  if (!options.named.empty()) {
    return located_field("--field", [&] { return named_field(options.named); });
  }
  if (file_slopes) {
    return located_field(mesh_file, [&] { return per_vertex_slope_field(*file_slopes); });
  }
  throw InputError(mesh_file, 0,
                   "no cone field: give --wave-speed, --slope, --slope-file or --field, or a "
                   "mesh with a slopes section");
}

std::vector<BasicCone<Rational>> certify_cones(const FieldOptions& options,
                                               const SpaceTimeMeshData& mesh) {
  const std::size_t vertex_count = mesh.vertex_count();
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
  if (!options.named.empty()) return named_field_cones(options.named, mesh);
  return {};
}

}  // namespace tents::cli
