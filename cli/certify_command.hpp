#pragma once
#include <CLI/CLI.hpp>

namespace tents::cli {
// Registers `tents certify`; the callback sets *exit_code.
void add_certify_command(CLI::App& app, int* exit_code);
}  // namespace tents::cli
