// Triangle meshes through OpenMesh (used for .ply). OpenMesh's readers store coordinates as
// floats on the way; what we get is converted to rationals exactly, but it is the float
// value. OpenMesh also silently repairs non-manifold input by duplicating vertices or
// dropping faces, so the counts are checked against the file header, which is read here first
// (ply_header.hpp).

#include <OpenMesh/Core/IO/MeshIO.hh>
// The mesh kernel must come after MeshIO.hh (OpenMesh registers its readers that way).
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <cctype>
#include <cmath>

#include "numbers.hpp"
#include "ply_header.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"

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

bool has_ply_extension(const std::string& path) {
  if (path.size() < 4) return false;
  std::string extension = path.substr(path.size() - 4);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".ply";
}

}  // namespace

SpaceMeshData read_space_openmesh(const std::string& path) {
  // Only PLY: its header is checked here first (counts against the file size, before
  // OpenMesh reserves for them), and its counts show whether OpenMesh repaired the mesh.
  if (!has_ply_extension(path))
    throw InputError(path, 0, "only PLY files are read through OpenMesh");
  const detail::PlyHeader header = detail::read_ply_header(path);
  const detail::PlyElement* vertices = header.find("vertex");
  const detail::PlyElement* faces = header.find("face");
  if (vertices == nullptr)
    throw InputError(path, header.end_line, "no 'element vertex' in the header");
  if (faces == nullptr || faces->count == 0) {
    throw InputError(path, faces == nullptr ? header.end_line : faces->line,
                     "the mesh has no faces");
  }
  if (vertices->count > static_cast<std::uintmax_t>(detail::kMaxVertices)) {
    throw InputError(path, vertices->line, "too many vertices");
  }
  PolyMesh polymesh;
  {
    QuietOpenMesh quiet;
    OpenMesh::IO::Options options;
    if (!OpenMesh::IO::read_mesh(polymesh, path, options)) {
      throw InputError(path, header.end_line, "OpenMesh cannot read the data after the header");
    }
  }
  if (vertices->count != polymesh.n_vertices() || faces->count != polymesh.n_faces()) {
    throw InputError(path, faces->line,
                     "OpenMesh changed the mesh while reading it (non-manifold or degenerate "
                     "faces?): " +
                         std::to_string(polymesh.n_vertices()) + " vertices and " +
                         std::to_string(polymesh.n_faces()) + " faces instead of " +
                         std::to_string(vertices->count) + " and " + std::to_string(faces->count));
  }
  // The data has no lines of its own that OpenMesh tells: messages name the vertex or face
  // and the header line of its element.
  SpaceMeshData mesh;
  mesh.file = path;
  mesh.dimension = 2;
  mesh.coordinates.reserve(2 * polymesh.n_vertices());
  for (const auto vertex : polymesh.vertices()) {
    const auto& point = polymesh.point(vertex);
    const std::string which = "vertex " + std::to_string(vertex.idx()) + ": ";
    for (int axis = 0; axis < 3; ++axis) {
      if (std::isnan(point[axis])) {
        throw InputError(path, vertices->line, which + "NaN is not a coordinate");
      }
      if (std::isinf(point[axis])) {
        throw InputError(path, vertices->line, which + "infinity is not a coordinate");
      }
    }
    if (point[2] != 0) {
      throw InputError(
          path, vertices->line,
          which + "z = " + exact_text(to_rational(point[2])) + " must be 0 in a 2D mesh");
    }
    mesh.coordinates.push_back(to_rational(point[0]));
    mesh.coordinates.push_back(to_rational(point[1]));
    mesh.vertex_lines.push_back(vertices->line);
  }
  for (const auto face : polymesh.faces()) {
    const auto corners = static_cast<std::size_t>(polymesh.valence(face));
    if (corners != 3) {
      throw InputError(path, faces->line,
                       "face " + std::to_string(face.idx()) + " has " + std::to_string(corners) +
                           " vertices: only triangles are supported");
    }
    for (const auto vertex : polymesh.fv_range(face)) mesh.simplices.push_back(vertex.idx());
    mesh.simplex_lines.push_back(faces->line);
  }
  return mesh;
}

}  // namespace tents
