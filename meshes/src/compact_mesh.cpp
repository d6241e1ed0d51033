// SpaceTimeMeshData's compact form (mesh_data.hpp) from the exact one.

#include <utility>

#include "tents/meshes/readers.hpp"

namespace tents {
namespace {

CompactNumbers compact_numbers(const std::vector<Rational>& exact) {
  CompactNumbers out;
  out.values.reserve(exact.size());
  for (const Rational& x : exact) out.push_exact(x);
  return out;
}

LineIndex line_index(const std::vector<long>& lines) {
  LineIndex out;
  for (const long line : lines) out.push(line);
  return out;
}

}  // namespace

SpaceTimeMeshData make_compact(SpaceTimeMeshData mesh) {
  if (mesh.compact) return mesh;
  SpaceTimeMeshData out;
  out.file = std::move(mesh.file);
  out.space_dimension = mesh.space_dimension;
  out.simplices = std::move(mesh.simplices);
  out.compact = true;
  out.compact_coordinates = compact_numbers(mesh.coordinates);
  if (mesh.slopes) out.compact_slopes = compact_numbers(*mesh.slopes);
  if (mesh.metrics) out.compact_metrics = compact_numbers(*mesh.metrics);
  out.compact_vertex_lines = line_index(mesh.vertex_lines);
  out.compact_simplex_lines = line_index(mesh.simplex_lines);
  return out;
}

}  // namespace tents
