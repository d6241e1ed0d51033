#pragma once
#include <CLI/CLI.hpp>

namespace tents::cli {
// Registers `tents render` (docs/render.md); the callback sets *exit_code.
void add_render_command(CLI::App& app, int* exit_code);
}  // namespace tents::cli
