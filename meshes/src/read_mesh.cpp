// Choosing a reader from the file extension.

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"

namespace tents {
namespace {

std::string lowercase_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

std::ifstream open_input(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError(path, 0, "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  return in;
}

// A read error (not the end of the file) would otherwise look like a truncated file.
template <typename Mesh>
Mesh checked(std::ifstream& in, const std::string& path, Mesh mesh) {
  if (in.bad()) throw InputError(path, 0, "read error");
  mesh.file = path;
  return mesh;
}

[[noreturn]] void unknown_format(const std::string& path, const std::string& extension,
                                 const char* expected) {
  throw InputError(path, 0, "unknown mesh format '" + extension + "' (expected " + expected + ")");
}

}  // namespace

SpaceMeshData read_space_mesh(const std::string& path) {
  const std::string extension = lowercase_extension(path);
  if (extension == ".ply") {
    open_input(path);  // the same messages as for the other formats
    return read_space_openmesh(path);
  }
  using Reader = SpaceMeshData (*)(std::istream&, const std::string&);
  Reader reader = nullptr;
  if (extension == ".msh") reader = read_space_gmsh;
  if (extension == ".sm") reader = read_space_native;
  if (extension == ".off") reader = read_space_off;
  if (extension == ".obj") reader = read_space_obj;
  if (reader == nullptr) unknown_format(path, extension, ".msh, .sm, .off, .obj, .ply");
  std::ifstream in = open_input(path);
  return checked(in, path, reader(in, path));
}

SpaceTimeMeshData read_spacetime_mesh(const std::string& path) {
  return read_spacetime_mesh(path, SpaceTimeReadOptions{});
}

SpaceTimeMeshData read_spacetime_mesh(const std::string& path,
                                      const SpaceTimeReadOptions& options) {
  const std::string extension = lowercase_extension(path);
  using Reader = SpaceTimeMeshData (*)(std::istream&, const std::string&);
  Reader reader = nullptr;
  if (extension == ".msh") reader = read_spacetime_gmsh;
  if (extension == ".vtk") reader = read_spacetime_vtk_legacy;
  if (extension == ".vtu") reader = read_spacetime_vtu;
  if (extension == ".stm")
    reader = options.compact ? read_spacetime_native_compact : read_spacetime_native;
  if (reader == nullptr) unknown_format(path, extension, ".msh, .vtk, .vtu, .stm");
  std::ifstream in = open_input(path);
  return checked(in, path, reader(in, path));
}

}  // namespace tents
