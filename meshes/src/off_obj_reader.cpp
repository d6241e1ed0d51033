// ASCII OFF and OBJ triangle meshes, read here rather than through OpenMesh because OpenMesh
// passes coordinates through floats (0.1 would come back as 0.100000001490116...). Both give
// 2D space meshes: every z must be 0.

#include <limits>

#include "numbers.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "text_scanner.hpp"

namespace tents {
namespace {

using detail::TextScanner;

// Appends (x, y) of a vertex whose coordinates are tokens[first .. first + 3).
void add_planar_vertex(const TextScanner& scan, std::size_t first, SpaceMeshData* mesh) {
  const auto& tokens = scan.tokens();
  if (tokens.size() < first + 3) {
    scan.fail("expected 3 coordinates, got " + std::to_string(tokens.size() - first));
  }
  for (std::size_t axis = 0; axis < 3; ++axis) {
    Rational value =
        detail::parse_number(tokens[first + axis], "coordinate", scan.name(), scan.line());
    if (axis == 2) {
      detail::require_zero_coordinate(value, "z", "2D", scan.name(), scan.line());
    } else {
      mesh->coordinates.push_back(std::move(value));
    }
  }
  if (mesh->vertex_lines.size() >= static_cast<std::size_t>(detail::kMaxVertices)) {
    scan.fail("too many vertices");
  }
  mesh->vertex_lines.push_back(scan.line());
}

void check_triangle(const TextScanner& scan, std::size_t corners) {
  if (corners != 3) {
    scan.fail("face with " + std::to_string(corners) + " vertices: only triangles are supported");
  }
}

}  // namespace

SpaceMeshData read_space_off(std::istream& in, const std::string& name) {
  TextScanner scan(in, name, true);
  SpaceMeshData mesh;
  mesh.file = name;
  mesh.dimension = 2;
  scan.expect_line("the OFF header");
  std::size_t first_count = 0;  // where the counts start on the current line
  const std::string_view keyword = scan.tokens().front();
  if (keyword == "OFF") {
    first_count = 1;
    if (scan.tokens().size() == 1) {
      scan.expect_line("the OFF header");
      first_count = 0;
    }
  } else if (keyword.size() > 3 && keyword.substr(keyword.size() - 3) == "OFF") {
    scan.fail("OFF variant " + detail::quoted(keyword) + " is not supported (expected OFF)");
  }
  const auto& counts = scan.tokens();
  if (counts.size() < first_count + 2) {
    scan.fail("expected 'vertices faces edges' counts");
  }
  const std::size_t vertices =
      detail::parse_count(counts[first_count], "vertex count", name, scan.line());
  const std::size_t faces =
      detail::parse_count(counts[first_count + 1], "face count", name, scan.line());
  // A vertex line has 3 coordinates, a face line a size and 3 indices.
  detail::ByteBudget budget(scan.bytes_left());
  budget.take(vertices, 6, "vertices", name, scan.line());
  budget.take(faces, 8, "faces", name, scan.line());
  if (vertices > static_cast<std::size_t>(detail::kMaxVertices)) scan.fail("too many vertices");
  if (faces == 0) scan.fail("the mesh has no faces");
  mesh.coordinates.reserve(2 * detail::capped_reserve(vertices));
  mesh.vertex_lines.reserve(detail::capped_reserve(vertices));
  for (std::size_t i = 0; i < vertices; ++i) {
    scan.expect_line("the OFF vertices");
    if (scan.tokens().size() != 3) {
      scan.fail("expected 3 coordinates, got " + std::to_string(scan.tokens().size()));
    }
    add_planar_vertex(scan, 0, &mesh);
  }
  mesh.simplices.reserve(3 * detail::capped_reserve(faces));
  for (std::size_t i = 0; i < faces; ++i) {
    scan.expect_line("the OFF faces");
    const auto& tokens = scan.tokens();
    const auto corners = static_cast<std::size_t>(
        detail::parse_integer(tokens[0], "face size", 0, 1000000, name, scan.line()));
    check_triangle(scan, corners);
    if (tokens.size() < 4) {
      scan.fail("expected 3 vertex indices, got " + std::to_string(tokens.size() - 1));
    }
    for (std::size_t k = 1; k <= 3; ++k) {  // further numbers are colours
      mesh.simplices.push_back(static_cast<int>(detail::parse_integer(
          tokens[k], "vertex index", 0, static_cast<long long>(vertices) - 1, name, scan.line())));
    }
    mesh.simplex_lines.push_back(scan.line());
  }
  return mesh;
}

SpaceMeshData read_space_obj(std::istream& in, const std::string& name) {
  TextScanner scan(in, name, true);
  SpaceMeshData mesh;
  mesh.file = name;
  mesh.dimension = 2;
  // Positive indices may refer to vertices defined later, so they are checked at the end.
  std::vector<long long> corners;
  while (scan.next_line()) {
    const auto& tokens = scan.tokens();
    if (tokens.front() == "v") {
      add_planar_vertex(scan, 1, &mesh);
    } else if (tokens.front() == "f") {
      check_triangle(scan, tokens.size() - 1);
      for (std::size_t k = 1; k <= 3; ++k) {
        // i, i/t, i//n or i/t/n: the vertex index comes first.
        const std::string_view index = tokens[k].substr(0, tokens[k].find('/'));
        long long id =
            detail::parse_integer(index, "vertex index", std::numeric_limits<long long>::min(),
                                  std::numeric_limits<long long>::max(), name, scan.line());
        if (id == 0) scan.fail("vertex index 0 out of range (OBJ indices start at 1)");
        // Negative indices count back from the last vertex defined so far.
        id = id > 0 ? id - 1 : static_cast<long long>(mesh.vertex_count()) + id;
        if (id < 0) scan.fail("relative vertex index " + std::string(index) + " out of range");
        corners.push_back(id);
      }
      mesh.simplex_lines.push_back(scan.line());
    }
    // Normals, texture coordinates, groups, materials, lines and points carry nothing we use.
  }
  if (mesh.simplex_lines.empty()) scan.fail("the mesh has no faces ('f' lines)");
  mesh.simplices.reserve(corners.size());
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (corners[i] >= static_cast<long long>(mesh.vertex_count())) {
      throw InputError(name, mesh.simplex_lines[i / 3],
                       "vertex index " + std::to_string(corners[i] + 1) +
                           " out of range (the mesh has " + std::to_string(mesh.vertex_count()) +
                           " vertices)");
    }
    mesh.simplices.push_back(static_cast<int>(corners[i]));
  }
  return mesh;
}

}  // namespace tents
