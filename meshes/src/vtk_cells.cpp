#include "vtk_cells.hpp"

#include <algorithm>
#include <limits>

#include "numbers.hpp"
#include "tents/number/error.hpp"

namespace tents::detail {
namespace {

// The dimension of a VTK cell type, or -1 when unknown.
int cell_dimension(long long type) {
  switch (type) {
    case 1:  // vertex
    case 2:  // poly-vertex
      return 0;
    case 3:   // line
    case 4:   // poly-line
    case 21:  // quadratic edge
    case 35:  // cubic line
    case 68:  // Lagrange curve
      return 1;
    case 5:   // triangle
    case 6:   // triangle strip
    case 7:   // polygon
    case 8:   // pixel
    case 9:   // quad
    case 22:  // quadratic triangle
    case 23:  // quadratic quad
    case 28:  // bi-quadratic quad
    case 30:  // quadratic linear quad
    case 32:  // bi-quadratic triangle
    case 34:  // cubic triangle
    case 36:  // quadratic polygon
    case 69:  // Lagrange triangle
    case 70:  // Lagrange quadrilateral
      return 2;
    case 10:  // tetra
    case 11:  // voxel
    case 12:  // hexahedron
    case 13:  // wedge
    case 14:  // pyramid
    case 15:  // pentagonal prism
    case 16:  // hexagonal prism
    case 24:  // quadratic tetra
    case 25:  // quadratic hexahedron
    case 26:  // quadratic wedge
    case 27:  // quadratic pyramid
    case 29:  // tri-quadratic hexahedron
    case 31:  // quadratic linear wedge
    case 33:  // bi-quadratic quadratic wedge
    case 37:  // tri-quadratic pyramid
    case 42:  // polyhedron
    case 71:  // Lagrange tetrahedron
    case 72:  // Lagrange hexahedron
    case 73:  // Lagrange wedge
    case 74:  // Lagrange pyramid
      return 3;
    default:
      return -1;
  }
}

}  // namespace

long VtkCells::line(std::size_t cell) const {
  const std::size_t begin = offsets[cell];
  if (offsets[cell + 1] > begin && begin < connectivity_lines.size()) {
    return connectivity_lines[begin];
  }
  return cell < type_lines.size() ? type_lines[cell] : 0;
}

std::vector<std::size_t> assemble_vtk_mesh(VtkPoints&& points, const VtkCells& cells,
                                           const std::string& file, SpaceTimeMeshData* mesh) {
  int top = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const int dimension = cell_dimension(cells.types[i]);
    if (dimension < 0) {
      throw InputError(file, cells.line(i),
                       "unknown VTK cell type " + std::to_string(cells.types[i]));
    }
    top = std::max(top, dimension);
  }
  if (top < 2) {
    throw InputError(file, cells.types_line,
                     "no triangles (1D x TIME) or tetrahedra (2D x TIME) in this space-time mesh");
  }
  const long long simplex_type = top == 2 ? 5 : 10;
  const std::size_t per_simplex = static_cast<std::size_t>(top) + 1;
  const std::size_t point_count = points.points.size();

  mesh->file = file;
  mesh->space_dimension = top - 1;
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const long long type = cells.types[i];
    if (cell_dimension(type) != top) continue;
    if (type != simplex_type) {
      throw InputError(file, cells.line(i),
                       "VTK cell type " + std::to_string(type) + " is not supported for a " +
                           std::to_string(top - 1) + "D x TIME mesh (expected " +
                           (top == 2 ? "triangles, type 5" : "tetrahedra, type 10") + ")");
    }
    const std::size_t begin = cells.offsets[i];
    const std::size_t size = cells.offsets[i + 1] - begin;
    if (size != per_simplex) {
      throw InputError(file, cells.line(i),
                       "cell of type " + std::to_string(type) + " needs " +
                           std::to_string(per_simplex) + " points, got " + std::to_string(size));
    }
    for (std::size_t k = begin; k < begin + size; ++k) {
      const long long id = cells.connectivity[k];
      if (id < 0 || id >= static_cast<long long>(point_count)) {
        throw InputError(file,
                         k < cells.connectivity_lines.size() ? cells.connectivity_lines[k] : 0,
                         "point index " + std::to_string(id) + " out of range (the mesh has " +
                             std::to_string(point_count) + " points)");
      }
      mesh->simplices.push_back(static_cast<int>(id));
    }
    mesh->simplex_lines.push_back(cells.line(i));
    kept.push_back(i);
  }

  mesh->coordinates.reserve(point_count * static_cast<std::size_t>(top));
  for (std::size_t i = 0; i < point_count; ++i) {
    auto& point = points.points[i];
    if (top == 2) {
      require_zero_coordinate(point[2], "z", "1D x TIME", file, points.lines[i]);
      mesh->coordinates.push_back(std::move(point[0]));
      mesh->coordinates.push_back(std::move(point[1]));
    } else {
      for (auto& value : point) mesh->coordinates.push_back(std::move(value));
    }
  }
  mesh->vertex_lines = std::move(points.lines);
  return kept;
}

std::vector<Rational> vtk_slopes(VtkValues&& slopes, const std::string& file) {
  for (std::size_t i = 0; i < slopes.values.size(); ++i) {
    require_positive_slope(slopes.values[i], file, slopes.lines[i]);
  }
  return std::move(slopes.values);
}

std::vector<long> vtk_tents(const VtkValues& tents, const std::vector<std::size_t>& kept,
                            const std::string& file) {
  std::vector<long> ids;
  ids.reserve(kept.size());
  for (const std::size_t cell : kept) {
    const Rational& value = tents.values[cell];
    if (denominator(value) != 1 || value < 0 || value > std::numeric_limits<long>::max()) {
      throw InputError(file, tents.lines[cell],
                       "tent id " + exact_text(value) + " is not a non-negative integer");
    }
    ids.push_back(static_cast<long>(numerator(value)));
  }
  return ids;
}

}  // namespace tents::detail
