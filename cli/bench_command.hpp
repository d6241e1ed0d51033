#pragma once
#include <CLI/CLI.hpp>

namespace tents::cli {
// Registers `tents bench pitch` and `tents bench certify`; the callbacks set *exit_code.
void add_bench_command(CLI::App& app, int* exit_code);
}  // namespace tents::cli
