#include "tents/pitch/progress_mode.hpp"

#include <array>
#include <utility>

#include "progress_rule.hpp"

namespace tents {

namespace {

constexpr std::array<std::pair<ProgressMode, const char*>, 6> kNames{{
    {ProgressMode::paper, "paper"},
    {ProgressMode::box, "box"},
    {ProgressMode::hybrid, "hybrid"},
    {ProgressMode::erickson, "erickson"},
    {ProgressMode::ngstents_edge, "ngstents-edge"},
    {ProgressMode::ngstents_vol, "ngstents-vol"},
}};

}  // namespace

std::optional<ProgressMode> progress_mode_from_name(const std::string& name) {
  for (const auto& [mode, text] : kNames) {
    if (name == text) return mode;
  }
  return std::nullopt;
}

const char* progress_mode_name(ProgressMode mode) {
  for (const auto& [m, text] : kNames) {
    if (m == mode) return text;
  }
  return "?";
}

std::unique_ptr<ProgressRule> make_progress_rule(const SpaceMesh& mesh,
                                                 std::span<const Cone> rule_cones,
                                                 const PitchOptions& options) {
  switch (options.mode) {
    case ProgressMode::paper:
      return nullptr;
    case ProgressMode::box:
      return make_box_rule(mesh, rule_cones, false);
    case ProgressMode::hybrid:
      return make_box_rule(mesh, rule_cones, true);
    case ProgressMode::erickson:
      return make_erickson_rule(mesh, rule_cones, options.erickson_eps);
    case ProgressMode::ngstents_edge:
      return make_ngstents_edge_rule(mesh, rule_cones);
    case ProgressMode::ngstents_vol:
      return make_ngstents_vol_rule(mesh, rule_cones);
  }
  return nullptr;
}

}  // namespace tents
