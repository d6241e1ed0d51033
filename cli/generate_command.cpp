// `tents generate a15`: acute tetrahedral meshes of boxes (tents/meshes/a15.hpp), written
// as space meshes for `tents pitch`.

#include "generate_command.hpp"

#include <array>
#include <cstdint>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "exit_codes.hpp"
#include "tents/meshes/a15.hpp"
#include "tents/meshes/space_writer.hpp"
#include "tents/number/error.hpp"

namespace tents::cli {
namespace {

struct A15Arguments {
  std::string cells;
  std::string output;
  std::string jitter;
  std::string jitter_steps = "32";
  std::string scale = "0";
  bool quiet = false;
};

// A whole decimal number in [low, high], or an InputError naming the option.
long parse_whole(const std::string& text, const char* option, long low, long high) {
  if (text.empty() || text.size() > 20 ||
      text.find_first_not_of("0123456789", text[0] == '-' ? 1 : 0) != std::string::npos ||
      text == "-") {
    throw InputError(option, 0, "'" + text + "' is not a whole number");
  }
  long value = 0;
  try {
    value = std::stol(text);
  } catch (const std::out_of_range&) {
    value = text[0] == '-' ? low - 1 : high + 1;
  }
  if (value < low || value > high) {
    throw InputError(
        option, 0,
        "'" + text + "' is outside " + std::to_string(low) + ".." + std::to_string(high));
  }
  return value;
}

std::uint64_t parse_seed(const std::string& text) {
  if (text.empty() || text.size() > 20 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    throw InputError("--jitter", 0, "'" + text + "' is not a seed (a whole number >= 0)");
  }
  try {
    return std::stoull(text);
  } catch (const std::out_of_range&) {
    throw InputError("--jitter", 0, "'" + text + "' is larger than 2^64 - 1");
  }
}

// NX,NY,NZ, or one N for a cube.
std::array<int, 3> parse_cells(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
  if (!text.empty() && text.back() == ',') parts.push_back("");
  if (parts.size() == 1) parts = {parts[0], parts[0], parts[0]};
  if (parts.size() != 3) {
    throw InputError("--cells", 0, "expected NX,NY,NZ (or N), not '" + text + "'");
  }
  std::array<int, 3> cells{};
  for (int i = 0; i < 3; ++i) {
    cells[i] = static_cast<int>(parse_whole(parts[i], "--cells", 1, kA15MaxCellsPerSide));
  }
  if (static_cast<long>(cells[0]) * cells[1] * cells[2] > kA15MaxCells) {
    throw InputError("--cells", 0,
                     "'" + text + "' is more than the " + std::to_string(kA15MaxCells) +
                         " cells a block may have");
  }
  return cells;
}

int run_a15(const A15Arguments& args) {
  A15Options options;
  options.cells = parse_cells(args.cells);
  options.scale_exponent = static_cast<int>(parse_whole(args.scale, "--scale", -900, 900));
  options.jitter_steps = static_cast<int>(parse_whole(args.jitter_steps, "--jitter-steps", 0, 256));
  if (!args.jitter.empty()) options.jitter_seed = parse_seed(args.jitter);
  const A15Mesh mesh = generate_a15(options);
  write_space_mesh(mesh.data, args.output);
  if (!args.quiet) {
    std::cerr << "generated an A15 block of " << options.cells[0] << " x " << options.cells[1]
              << " x " << options.cells[2] << " cells: " << mesh.data.vertex_count()
              << " vertices, " << mesh.data.simplex_count() << " acute tetrahedra";
    if (options.jitter_seed) {
      std::cerr << " (" << mesh.jittered_vertices << " of " << mesh.interior_vertices
                << " interior vertices jittered, " << mesh.rejected_moves
                << " moves undone to keep every tetrahedron acute)";
    }
    std::cerr << " -> " << args.output << "\n";
  }
  return kSuccess;
}

}  // namespace

void add_generate_command(CLI::App& app, int* exit_code) {
  CLI::App* generate = app.add_subcommand("generate", "Generate space meshes");
  generate->require_subcommand(1);
  auto args = std::make_shared<A15Arguments>();
  CLI::App* a15 = generate->add_subcommand(
      "a15",
      "An acute tetrahedral mesh of a block of A15 cells (46 tetrahedra per unit cell, every "
      "dihedral angle below 79 degrees; (2NX+1)(2NY+1)(2NZ+1) vertices)");
  a15->add_option("--cells", args->cells, "NX,NY,NZ (or N): the block's size in unit cells")
      ->required();
  a15->add_option("-o,--output", args->output, "Output space mesh (.sm or .msh by extension)")
      ->required();
  a15->add_option("--jitter", args->jitter,
                  "Seed: move interior vertices by random multiples of 2^-10 cells, keeping "
                  "a move only where every tetrahedron stays acute (decided exactly)");
  a15->add_option("--jitter-steps", args->jitter_steps,
                  "Largest move per coordinate, in 2^-10 cells (0..256)")
      ->capture_default_str();
  a15->add_option("--scale", args->scale, "Cell edge length 2^E (E in -900..900)")
      ->capture_default_str();
  a15->add_flag("-q,--quiet", args->quiet, "No summary on stderr");
  a15->footer(
      "Examples:\n"
      "  tents generate a15 --cells 11,11,11 -o block.sm\n"
      "  tents generate a15 --cells 4,2,2 --jitter 7 -o block.msh");
  a15->callback([args, exit_code] { *exit_code = run_a15(*args); });
}

}  // namespace tents::cli
