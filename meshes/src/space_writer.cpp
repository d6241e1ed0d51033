#include "tents/meshes/space_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include "temp_part.hpp"
#include "tents/meshes/spacetime_writer.hpp"
#include "tents/number/error.hpp"
#include "tents/number/format.hpp"
#include "tents/number/rational.hpp"

namespace tents {
namespace {

std::string number_text(const Rational& value) {
  double as_double = 0.0;
  if (exactly_double(value, &as_double)) return exact_decimal(as_double);
  return exact_text(value);
}

void write_numbers(std::ostream& out, const std::vector<Rational>& values, std::size_t per_line) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    out << number_text(values[i]) << ((i + 1) % per_line == 0 ? '\n' : ' ');
  }
}

void write_native(const SpaceMeshData& mesh, std::ostream& out) {
  const auto n = static_cast<std::size_t>(mesh.dimension);
  out << "tents-space 1\ndimension " << n << "\nvertices " << mesh.vertex_count() << '\n';
  write_numbers(out, mesh.coordinates, n);
  out << "simplices " << mesh.simplex_count() << '\n';
  for (std::size_t i = 0; i < mesh.simplices.size(); ++i) {
    out << mesh.simplices[i] << ((i + 1) % (n + 1) == 0 ? '\n' : ' ');
  }
  if (mesh.times) {
    out << "times " << mesh.times->size() << '\n';
    write_numbers(out, *mesh.times, 1);
  }
  if (mesh.slopes) {
    out << "slopes " << mesh.slopes->size() << '\n';
    write_numbers(out, *mesh.slopes, 1);
  }
}

// One node block and one element block, both of the mesh's dimension; no physical groups.
void write_gmsh(const SpaceMeshData& mesh, const std::string& path, std::ostream& out) {
  if (mesh.times || mesh.slopes) {
    throw InputError(path, 0, "a .msh space mesh holds no times or slopes: use .sm");
  }
  const auto n = static_cast<std::size_t>(mesh.dimension);
  const std::size_t nodes = mesh.vertex_count();
  const std::size_t elements = mesh.simplex_count();
  const int element_type = mesh.dimension == 1 ? 1 : mesh.dimension == 2 ? 2 : 4;
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n";
  out << "1 " << nodes << " 1 " << nodes << '\n' << n << " 1 0 " << nodes << '\n';
  for (std::size_t tag = 1; tag <= nodes; ++tag) out << tag << '\n';
  for (std::size_t v = 0; v < nodes; ++v) {
    for (std::size_t i = 0; i < 3; ++i) {
      double x = 0.0;
      if (i < n && !exactly_double(mesh.coordinates[v * n + i], &x)) {
        throw InputError(path, 0,
                         "coordinate " + exact_text(mesh.coordinates[v * n + i]) +
                             " is not a double: a .msh cannot hold it exactly; use .sm");
      }
      out << exact_decimal(x) << (i < 2 ? ' ' : '\n');
    }
  }
  out << "$EndNodes\n$Elements\n";
  out << "1 " << elements << " 1 " << elements << '\n'
      << n << " 1 " << element_type << ' ' << elements << '\n';
  for (std::size_t s = 0; s < elements; ++s) {
    out << s + 1;
    for (std::size_t i = 0; i <= n; ++i) out << ' ' << mesh.simplices[s * (n + 1) + i] + 1;
    out << '\n';
  }
  out << "$EndElements\n";
}

std::string lowercase_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace

void write_space_mesh(const SpaceMeshData& mesh, const std::string& path) {
  const std::string extension = lowercase_extension(path);
  if (extension != ".sm" && extension != ".msh") {
    throw InputError(path, 0,
                     "unknown space mesh format '" + extension + "' (expected .sm or .msh)");
  }
  if (mesh.dimension < 1 || mesh.dimension > 3 || mesh.vertex_count() == 0 ||
      mesh.coordinates.size() != mesh.vertex_count() * static_cast<std::size_t>(mesh.dimension) ||
      mesh.simplices.size() !=
          mesh.simplex_count() * static_cast<std::size_t>(mesh.dimension + 1)) {
    throw InputError(path, 0, "inconsistent space mesh");
  }
  const std::string target = output_target(path);
  detail::TempPart part(target + ".tents-tmp-" + std::to_string(getpid()), path);
  if (extension == ".sm") {
    write_native(mesh, part.out());
  } else {
    write_gmsh(mesh, path, part.out());
  }
  part.close();
  // rename() replaces the output atomically: readers see the old file or the complete new one.
  if (std::rename(part.path().c_str(), target.c_str()) != 0) {
    throw InputError(path, 0, "cannot move the finished file into place");
  }
}

}  // namespace tents
