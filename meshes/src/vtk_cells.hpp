#pragma once
// What the legacy VTK and the VTU readers share: turning points, cells and cell types as
// VTK stores them into a space-time mesh (triangles with (x, t, 0) for 1D x TIME,
// tetrahedra with (x, y, t) for 2D x TIME; lower-dimensional cells are ignored).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tents/meshes/mesh_data.hpp"

namespace tents::detail {

struct VtkPoints {
  std::vector<std::array<Rational, 3>> points;
  std::vector<long> lines;  // line of each point's first coordinate
};

struct VtkCells {
  std::vector<std::size_t> offsets{0};  // cell i is connectivity[offsets[i] .. offsets[i+1])
  std::vector<long long> connectivity;
  std::vector<long> connectivity_lines;
  std::vector<long long> types;
  std::vector<long> type_lines;
  long types_line = 0;  // where the cell types start (CELL_TYPES, the types DataArray)

  std::size_t size() const { return offsets.size() - 1; }
  // The line where cell i starts (0 when unknown).
  long line(std::size_t cell) const;
};

// One value per cell or point with the line it was read on.
struct VtkValues {
  std::vector<Rational> values;
  std::vector<long> lines;
};

// Builds the mesh from the points and the cells of the top dimension; returns the indices of
// the cells kept (one per simplex), so that cell data can follow.
std::vector<std::size_t> assemble_vtk_mesh(VtkPoints&& points, const VtkCells& cells,
                                           const std::string& file, SpaceTimeMeshData* mesh);

// Per-vertex slopes (must be positive) and per-kept-cell tent ids (non-negative integers).
std::vector<Rational> vtk_slopes(VtkValues&& slopes, const std::string& file);
std::vector<long> vtk_tents(const VtkValues& tents, const std::vector<std::size_t>& kept,
                            const std::string& file);

}  // namespace tents::detail
