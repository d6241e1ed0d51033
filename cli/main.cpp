// The `tents` program: pitch space-time meshes and certify them (formats.md).

#include <CLI/CLI.hpp>
#include <iostream>

#include "bench_command.hpp"
#include "certify_command.hpp"
#include "exit_codes.hpp"
#include "generate_command.hpp"
#include "pitch_command.hpp"
#include "render_command.hpp"
#include "run_guarded.hpp"
#include "tents/meshes/temp_files.hpp"
#include "version.hpp"

namespace {

int run(int argc, char** argv) {
  using namespace tents::cli;
  CLI::App app{
      "tents: exact tent pitching (Üngör and Sheffer) and exact certificates for space-time "
      "meshes"};
  app.set_version_flag("--version", std::string("tents ") + kVersion);
  app.require_subcommand(1);
  app.footer(
      "Examples:\n"
      "  tents pitch meshes/data/strip-equilateral.sm --until 1 --wave-speed 2 -o slab.vtu "
      "--certify\n"
      "  tents pitch interval.sm --until 2 --field ramp:1.5,-1 -o slab.stm --report pitch.json\n"
      "  tents certify slab.stm --report certificate.json --order schedule.txt\n"
      "  tents certify ngstents-out.vtk --wave-speed 1 --k 12\n"
      "  tents generate a15 --cells 11,11,11 -o block.sm\n"
      "  tents bench pitch lattice.sm --until 0.25 --slope 1 --json bench.json\n"
      "  tents render slab.stm -o slab.svg\n"
      "\nExit codes: 0 success (CERTIFIED), 1 not completed / NOT CERTIFIED, 2 bad input or "
      "usage, 3 out of memory or internal error.");
  int exit_code = kSuccess;
  add_pitch_command(app, &exit_code);
  add_certify_command(app, &exit_code);
  add_generate_command(app, &exit_code);
  add_bench_command(app, &exit_code);
  add_render_command(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: usage: " << e.what() << " (see tents --help)\n";
    return kBadInput;
  }
  return exit_code;
}

}  // namespace

// Everything runs under the guard, the construction of the command line included: no
// exception escapes main (that would abort with no `error:` line).
int main(int argc, char** argv) {
  // SIGINT, SIGTERM, ... remove the temporary parts of the outputs before the program dies
  // (no destructor runs then); every other path removes them through their owners.
  tents::install_temp_file_cleanup();
  return tents::cli::run_guarded([&] { return run(argc, argv); }, std::cerr);
}
