// Triangle meshes through OpenMesh (used for .ply). OpenMesh's readers store coordinates as
// floats on the way; what we get is converted to rationals exactly, but it is the float
// value. OpenMesh also silently repairs non-manifold input by duplicating vertices or
// dropping faces, so for PLY the counts are checked against the file header.

#include <OpenMesh/Core/IO/MeshIO.hh>
// The mesh kernel must come after MeshIO.hh (OpenMesh registers its readers that way).
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <optional>

#include "numbers.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "text_scanner.hpp"

namespace tents {
namespace {

struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

// OpenMesh prints repairs and failures on its own error stream; our errors say enough.
class QuietOpenMesh {
 public:
  QuietOpenMesh() : was_enabled_(omerr().is_enabled()) { omerr().disable(); }
  ~QuietOpenMesh() {
    if (was_enabled_) omerr().enable();
  }
  QuietOpenMesh(const QuietOpenMesh&) = delete;
  QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;

 private:
  bool was_enabled_;
};

struct PlyCounts {
  std::optional<std::size_t> vertices;
  std::optional<std::size_t> faces;
};

// `element vertex N` and `element face F` from an ASCII or binary PLY header.
PlyCounts ply_header_counts(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  detail::TextScanner scan(in, path, false);
  PlyCounts counts;
  while (scan.next_line()) {
    const auto& tokens = scan.tokens();
    if (tokens.front() == "end_header") break;
    if (tokens.size() == 3 && tokens[0] == "element") {
      const std::size_t count = detail::parse_count(tokens[2], "element count", path, scan.line());
      if (tokens[1] == "vertex") counts.vertices = count;
      if (tokens[1] == "face") counts.faces = count;
    }
  }
  return counts;
}

bool has_ply_extension(const std::string& path) {
  if (path.size() < 4) return false;
  std::string extension = path.substr(path.size() - 4);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".ply";
}

}  // namespace

SpaceMeshData read_space_openmesh(const std::string& path) {
  PolyMesh polymesh;
  {
    QuietOpenMesh quiet;
    OpenMesh::IO::Options options;
    if (!OpenMesh::IO::read_mesh(polymesh, path, options)) {
      throw InputError(path, 0, "OpenMesh cannot read this file");
    }
  }
  if (has_ply_extension(path)) {
    const PlyCounts counts = ply_header_counts(path);
    if ((counts.vertices && *counts.vertices != polymesh.n_vertices()) ||
        (counts.faces && *counts.faces != polymesh.n_faces())) {
      throw InputError(path, 0,
                       "OpenMesh changed the mesh while reading it (non-manifold or degenerate "
                       "faces?): " +
                           std::to_string(polymesh.n_vertices()) + " vertices and " +
                           std::to_string(polymesh.n_faces()) + " faces instead of " +
                           std::to_string(counts.vertices.value_or(0)) + " and " +
                           std::to_string(counts.faces.value_or(0)));
    }
  }
  if (polymesh.n_vertices() > static_cast<std::size_t>(detail::kMaxVertices)) {
    throw InputError(path, 0, "too many vertices");
  }
  SpaceMeshData mesh;
  mesh.file = path;
  mesh.dimension = 2;
  mesh.coordinates.reserve(2 * polymesh.n_vertices());
  for (const auto vertex : polymesh.vertices()) {
    const auto& point = polymesh.point(vertex);
    for (int axis = 0; axis < 3; ++axis) {
      if (std::isnan(point[axis])) throw InputError(path, 0, "NaN is not a coordinate");
      if (std::isinf(point[axis])) throw InputError(path, 0, "infinity is not a coordinate");
    }
    detail::require_zero_coordinate(to_rational(point[2]), "z", "2D", path, 0);
    mesh.coordinates.push_back(to_rational(point[0]));
    mesh.coordinates.push_back(to_rational(point[1]));
    mesh.vertex_lines.push_back(0);
  }
  for (const auto face : polymesh.faces()) {
    const auto corners = static_cast<std::size_t>(polymesh.valence(face));
    if (corners != 3) {
      throw InputError(path, 0,
                       "face " + std::to_string(face.idx()) + " has " + std::to_string(corners) +
                           " vertices: only triangles are supported");
    }
    for (const auto vertex : polymesh.fv_range(face)) mesh.simplices.push_back(vertex.idx());
    mesh.simplex_lines.push_back(0);
  }
  return mesh;
}

}  // namespace tents
