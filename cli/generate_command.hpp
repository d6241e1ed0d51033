#pragma once
#include <CLI/CLI.hpp>

namespace tents::cli {
// Registers `tents generate` (space meshes: `tents generate a15`); the callback sets
// *exit_code.
void add_generate_command(CLI::App& app, int* exit_code);
}  // namespace tents::cli
