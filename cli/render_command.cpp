// `tents render`: an SVG (or, through rsvg-convert, PNG) picture of a space-time slab or a
// space mesh (docs/render.md). Levels, groups and causality come from the certifier and the
// exact predicates; the drawing is tents/render.

#include "render_command.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "exit_codes.hpp"
#include "field_options.hpp"
#include "report_file.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/meshes/temp_files.hpp"
#include "tents/number/error.hpp"
#include "tents/render/pictures.hpp"
#include "tents/render/scene.hpp"
#include "tents/verify/certify.hpp"

extern char** environ;

namespace tents::cli {
namespace {

struct RenderArguments {
  std::string mesh;
  std::string output;
  std::string colour_by = "level";
  std::string width = "960";
  std::string height = "720";
  std::string max_elements = "20000";
  std::string fronts = "0";
  std::string title;
  bool space = false;
  bool quiet = false;
  FieldOptions field;
};

std::string lowercase_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

long parse_count(const std::string& text, const char* option, long lo, long hi) {
  long value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || ptr != end || value < lo || value > hi) {
    throw InputError(option, 0,
                     "'" + text + "' is not an integer from " + std::to_string(lo) + " to " +
                         std::to_string(hi));
  }
  return value;
}

render::ColourBy parse_colour_by(const std::string& text) {
  if (text == "level") return render::ColourBy::level;
  if (text == "time") return render::ColourBy::time;
  if (text == "tent") return render::ColourBy::tent;
  if (text == "group") return render::ColourBy::group;
  throw InputError("--color-by", 0, "expected level, time, tent or group, got '" + text + "'");
}

// The program on PATH, or empty.
std::string find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  std::string entries(path);
  std::size_t start = 0;
  while (start <= entries.size()) {
    const std::size_t colon = std::min(entries.find(':', start), entries.size());
    const std::string directory = entries.substr(start, colon - start);
    const std::string candidate = (directory.empty() ? "." : directory) + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
    start = colon + 1;
  }
  return "";
}

// Runs rsvg-convert on the SVG into `png` (no shell: the names are passed as they are).
void convert_to_png(const std::string& converter, const std::string& svg, const std::string& png,
                    const std::string& output) {
  std::vector<std::string> words{converter, "--format", "png", "--output", png, svg};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, converter.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw InputError(output, 0, "cannot run " + converter);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw InputError(output, 0, "lost track of " + converter);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw InputError(output, 0, converter + " could not convert the picture to PNG");
  }
}

// The SVG text into `output` (.svg), or converted to PNG (.png); whole or not at all.
void write_picture(const std::string& output, const std::string& svg_text,
                   const std::string& converter) {
  if (lowercase_extension(output) == ".svg") {
    TempOutput out(output);
    *out.stream() << svg_text;
    out.commit();
    return;
  }
  const std::string target = output_target(output);
  const std::string stem = target + ".tents-tmp-" + std::to_string(getpid());
  const std::string svg = stem + ".svg";
  const std::string png = stem + ".png";
  const TempFileRegistration svg_registration(svg);
  const TempFileRegistration png_registration(png);
  struct Remove {
    const std::string& a;
    const std::string& b;
    ~Remove() {
      std::remove(a.c_str());
      std::remove(b.c_str());
    }
  } remove{svg, png};
  {
    std::ofstream out(svg);
    out << svg_text;
    out.close();
    if (out.fail()) throw InputError(output, 0, "cannot write file");
  }
  convert_to_png(converter, svg, png, output);
  if (std::rename(png.c_str(), target.c_str()) != 0)
    throw InputError(output, 0, "cannot write file");
}

bool is_space_mesh_file(const std::string& path) {
  const std::string extension = lowercase_extension(path);
  return extension == ".sm" || extension == ".off" || extension == ".obj" || extension == ".ply";
}

int run_render(const RenderArguments& args) {
  const std::string extension = lowercase_extension(args.output);
  if (extension != ".svg" && extension != ".png") {
    throw InputError(args.output, 0, "expected an output ending in .svg or .png");
  }
  std::string converter;
  if (extension == ".png") {
    converter = find_program("rsvg-convert");
    if (converter.empty()) {
      throw InputError(args.output, 0,
                       "PNG output needs rsvg-convert on PATH (Debian package librsvg2-bin); "
                       "write .svg instead");
    }
  }
  render::PictureOptions options;
  options.colour_by = parse_colour_by(args.colour_by);
  options.width = static_cast<double>(parse_count(args.width, "--width", 400, 8000));
  options.height = static_cast<double>(parse_count(args.height, "--height", 300, 8000));
  options.max_elements = parse_count(args.max_elements, "--max-elements", 1, 2000000);
  options.title = args.title;
  options.fronts = static_cast<int>(parse_count(args.fronts, "--fronts", 0, 1000));

  const bool space = args.space || is_space_mesh_file(args.mesh);
  std::string svg;
  if (space) {
    if (args.field.given()) {
      throw InputError(args.mesh, 0, "a space mesh picture takes no cone field");
    }
    svg = render::draw_space_mesh(render::space_scene(read_space_mesh(args.mesh)), options);
  } else {
    const SpaceTimeMeshData data = read_spacetime_mesh(args.mesh);
    if (data.space_dimension != 1 && data.space_dimension != 2) {
      throw InputError(args.mesh, 0,
                       "render draws 1D x TIME and 2D x TIME slabs, not " +
                           std::to_string(data.space_dimension) + "D x TIME");
    }
    if (!args.field.given() && !data.slopes) {
      // A triangle .msh is a 1D slab or a 2D space mesh; the file cannot say which.
      throw InputError(args.mesh, 0,
                       "no cone field for the slab: give --wave-speed, --slope, --slope-file or "
                       "--field, or pass --space to draw it as a space mesh");
    }
    verify::CertifyOptions certify_options;
    certify_options.cones = certify_cones(args.field, data);
    const verify::Certificate certificate = verify::certify(data, certify_options);
    svg = render::draw_slab(render::slab_scene(data, certify_options, certificate), options);
  }
  write_picture(args.output, svg, converter);
  if (!args.quiet) {
    std::cerr << "rendered " << args.mesh << " -> " << args.output << " (" << svg.size()
              << " bytes of SVG)\n";
  }
  return kSuccess;
}

}  // namespace

void add_render_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<RenderArguments>();
  CLI::App* render = app.add_subcommand(
      "render", "Draw a slab (1D or 2D x TIME) or a space mesh as SVG or PNG (docs/render.md)");
  render
      ->add_option("MESH", args->mesh,
                   "Space-time mesh (.stm, .msh, .vtu, .vtk) or, with --space or by its "
                   "extension (.sm, .off, .obj, .ply), a space mesh")
      ->required();
  render->add_option("-o,--output", args->output, "The picture: .svg, or .png (via rsvg-convert)")
      ->required();
  render->add_flag("--space", args->space,
                   "MESH is a space mesh (for .msh): draw it, non-acute elements marked");
  render
      ->add_option("--color-by", args->colour_by,
                   "level (default; the certifier's), time, tent (the file's tent ids) or group "
                   "(the certifier's); tent and group for 1D slabs")
      ->capture_default_str();
  args->field.add_to(*render, true, kCertifyFieldNote);
  render->add_option("--width", args->width, "Picture width in px")->capture_default_str();
  render->add_option("--height", args->height, "Picture height in px")->capture_default_str();
  render
      ->add_option("--max-elements", args->max_elements,
                   "At most this many triangles (1D) or edges (2D) drawn: above it, only every "
                   "s-th level (the caption says so); space meshes above it are refused")
      ->capture_default_str();
  render
      ->add_option("--fronts", args->fronts,
                   "2D x TIME: draw K successive fronts (translucent, the last one the slab's "
                   "top) instead of the tetrahedra's edges; 0: edges")
      ->capture_default_str();
  render->add_option("--title", args->title, "The picture's title (default: file and mode)");
  render->add_flag("-q,--quiet", args->quiet, "No summary on stderr");
  render->footer(
      "Examples:\n"
      "  tents render slab.stm -o slab.svg\n"
      "  tents render slab.stm --color-by time -o slab.png\n"
      "  tents render slab2d.stm --fronts 6 -o fronts.svg\n"
      "  tents render slab.msh --wave-speed 2 -o slab.svg\n"
      "  tents render meshes/data/strip-equilateral.sm -o mesh.svg");
  render->callback([args, exit_code] { *exit_code = run_render(*args); });
}

}  // namespace tents::cli
