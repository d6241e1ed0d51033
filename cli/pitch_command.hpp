#pragma once
#include <CLI/CLI.hpp>

namespace tents::cli {
// Registers `tents pitch`; the callback sets *exit_code.
void add_pitch_command(CLI::App& app, int* exit_code);
}  // namespace tents::cli
