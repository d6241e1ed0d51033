#pragma once
// Small space-time meshes built in code, so that each test shows its whole input.

#include <string>
#include <vector>

#include "tents/mesh/mesh_data.hpp"
#include "tents/number/error.hpp"
#include "tents/number/parse.hpp"
#include "tents/verify/certify.hpp"

namespace tents::verify::testing {

// Exact numbers from text ("1/3", "0.125", "-1e-30").
inline Rational q(const std::string& text) {
  return *parse_rational(text);
}

// A mesh with n space dimensions from points (n space coordinates then t) and simplices.
inline SpaceTimeMeshData make_mesh(int n, const std::vector<std::vector<Rational>>& points,
                                   const std::vector<std::vector<int>>& simplices) {
  SpaceTimeMeshData mesh;
  mesh.file = "test.stm";
  mesh.space_dimension = n;
  for (std::size_t v = 0; v < points.size(); ++v) {
    mesh.coordinates.insert(mesh.coordinates.end(), points[v].begin(), points[v].end());
    mesh.vertex_lines.push_back(static_cast<long>(v) + 5);
  }
  for (std::size_t s = 0; s < simplices.size(); ++s) {
    mesh.simplices.insert(mesh.simplices.end(), simplices[s].begin(), simplices[s].end());
    mesh.simplex_lines.push_back(static_cast<long>(s + points.size()) + 6);
  }
  return mesh;
}

inline void set_vertex(SpaceTimeMeshData& mesh, int vertex, const std::vector<Rational>& point) {
  const int width = mesh.space_dimension + 1;
  for (int j = 0; j < width; ++j) mesh.coordinates[vertex * width + j] = point[j];
}

inline CertifyOptions wave_speed_one() {
  CertifyOptions options;
  options.cones = {ExactCone::from_wave_speed(Rational(1))};
  return options;
}

// The violations of one kind.
inline std::vector<Violation> of_kind(const Certificate& c, const std::string& kind) {
  std::vector<Violation> out;
  for (const Violation& v : c.violations) {
    if (v.kind == kind) out.push_back(v);
  }
  return out;
}

inline bool names(const std::vector<Violation>& list, long simplex, long other = -2) {
  for (const Violation& v : list) {
    if ((v.simplex == simplex && (other == -2 || v.other_simplex == other)) ||
        (other != -2 && v.simplex == other && v.other_simplex == simplex)) {
      return true;
    }
  }
  return false;
}

// 1D x TIME, slope 1, space [0, 2] with vertices x = 0, 1, 2 on the flat front t = 0.
// Tent 1 at x = 1: apex (1, 1) = 0 + 1 * |1 - 0|: simplices 0 (0 1 3) and 1 (1 2 3), joined
// by the vertical pole 1-3. Tent 2 at x = 0: apex (0, 2) = 1 + 1 * |0 - 1| (face 3-4 exactly
// on the cone): simplex 2 (0 3 4).
inline SpaceTimeMeshData two_tents() {
  return make_mesh(
      1, {{q("0"), q("0")}, {q("1"), q("0")}, {q("2"), q("0")}, {q("1"), q("1")}, {q("0"), q("2")}},
      {{0, 1, 3}, {1, 2, 3}, {0, 3, 4}});
}

// The same with the slab capped at T = 1: tents at x = 0 and x = 2 rise only to 1, so the
// mesh covers [0, 2] x [0, 1] exactly: simplices 0 (0 1 3), 1 (1 2 3), 2 (0 3 4), 3 (2 5 3).
inline SpaceTimeMeshData capped_slab() {
  return make_mesh(1,
                   {{q("0"), q("0")},
                    {q("1"), q("0")},
                    {q("2"), q("0")},
                    {q("1"), q("1")},
                    {q("0"), q("1")},
                    {q("2"), q("1")}},
                   {{0, 1, 3}, {1, 2, 3}, {0, 3, 4}, {2, 5, 3}});
}

}  // namespace tents::verify::testing
