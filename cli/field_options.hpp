#pragma once
// The field options shared by `pitch` and `certify`: --wave-speed, --slope, --slope-file,
// --field (named Lipschitz and anisotropic fields, pitch only).

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tents/field/cone_field.hpp"
#include "tents/number/rational.hpp"
#include "tents/predicates/cone.hpp"

namespace tents::cli {

struct FieldOptions {
  std::string wave_speed;  // kept as text: certify reads it exactly
  std::string slope;
  std::string slope_file;
  std::string named;

  void add_to(CLI::App& command, bool with_named_fields);
  bool given() const {
    return !wave_speed.empty() || !slope.empty() || !slope_file.empty() || !named.empty();
  }
};

// The field for the pitcher. `file_slopes`: per-vertex slopes stored in the mesh file (used
// when no option is given). Throws InputError on bad values.
std::unique_ptr<ConeField> pitch_field(const FieldOptions& options, std::size_t vertex_count,
                                       const std::optional<std::vector<Rational>>& file_slopes,
                                       const std::string& mesh_file);

// The exact cones for the certifier: empty when no option is given (use the file's own).
std::vector<BasicCone<Rational>> certify_cones(const FieldOptions& options,
                                               std::size_t vertex_count);

}  // namespace tents::cli
