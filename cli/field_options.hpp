#pragma once
// The field options shared by `pitch` and `certify`: --wave-speed, --slope, --slope-file,
// --field (named Lipschitz, time-dependent and anisotropic fields).

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tents/field/cone_field.hpp"
#include "tents/mesh/mesh_data.hpp"
#include "tents/number/rational.hpp"
#include "tents/predicates/cone.hpp"

namespace tents::cli {

struct FieldOptions {
  std::string wave_speed;  // kept as text: certify reads it exactly
  std::string slope;
  std::string slope_file;
  std::string named;

  // `named_note`: what --field means for this command, after the list of fields.
  void add_to(CLI::App& command, bool with_named_fields, const std::string& named_note = "");
  bool given() const {
    return !wave_speed.empty() || !slope.empty() || !slope_file.empty() || !named.empty();
  }
};

// The field for the pitcher, every number read exactly: the kernel gets the exact cone, or
// the nearest stricter double cone (kernel_cone in tents/field/exact_cone.hpp), and the
// writers store that cone. `file_slopes`: per-vertex slopes stored in the mesh file (used
// when no option is given). Throws InputError on bad values, naming the option or file.
std::unique_ptr<ConeField> pitch_field(const FieldOptions& options, std::size_t vertex_count,
                                       const std::optional<std::vector<Rational>>& file_slopes,
                                       const std::string& mesh_file);

// The exact cones for the certifier: empty when no option is given (use the file's own).
std::vector<BasicCone<Rational>> certify_cones(const FieldOptions& options,
                                               const SpaceTimeMeshData& mesh);

// certify --field SPEC: exact_cone (tents/field/exact_cone.hpp) of pitch's named field SPEC
// at every vertex (x, t) of the mesh (one cone for aniso, the same everywhere), from the
// parameters as the rationals they denote. Exact for ramp and layered; for sine and pulse a
// rigorous lower bound of the slope; for aniso a rigorous upper bound of the metric. pitch
// hands the kernel kernel_cone of the same cones, never looser. Throws InputError for a bad
// spec or a slope that is not positive at some vertex.
std::vector<BasicCone<Rational>> named_field_cones(const std::string& spec,
                                                   const SpaceTimeMeshData& mesh);
// What certify's --field computes, for its help.
extern const char* const kCertifyFieldNote;

}  // namespace tents::cli
