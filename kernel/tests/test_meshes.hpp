#pragma once
// Small meshes and an exact checking sink for the kernel's own tests.

#include <cmath>
#include <vector>

#include "tents/mesh/mesh_data.hpp"
#include "tents/mesh/space_mesh.hpp"
#include "tents/pitch/pitcher.hpp"
#include "tents/predicates/causal_face.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents::testing {

inline SpaceMeshData mesh_data(int dimension, const std::vector<double>& coordinates,
                               const std::vector<int>& simplices) {
  SpaceMeshData data;
  data.file = "test";
  data.dimension = dimension;
  for (double x : coordinates) data.coordinates.push_back(to_rational(x));
  data.simplices = simplices;
  data.vertex_lines.assign(coordinates.size() / dimension, 0);
  data.simplex_lines.assign(simplices.size() / (dimension + 1), 0);
  return data;
}

inline SpaceMeshData interval(int cells, double length = 1.0) {
  std::vector<double> x;
  std::vector<int> s;
  for (int i = 0; i <= cells; ++i) x.push_back(length * i / cells);
  for (int i = 0; i < cells; ++i) s.insert(s.end(), {i, i + 1});
  return mesh_data(1, x, s);
}

// A parallelogram patch of the equilateral lattice: every triangle is equilateral.
inline SpaceMeshData equilateral_patch(int nx, int ny, double h = 1.0) {
  std::vector<double> x;
  std::vector<int> s;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      x.push_back(h * (i + 0.5 * j));
      x.push_back(h * j * std::sqrt(3.0) / 2.0);
    }
  }
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      s.insert(s.end(), {id(i, j), id(i + 1, j), id(i, j + 1)});
      s.insert(s.end(), {id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return mesh_data(2, x, s);
}

// The 20 tetrahedra joining the centre of a regular icosahedron to its faces (all acute).
inline SpaceMeshData icosahedral_star() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<double> x = {0, 0, 0};
  std::vector<std::array<double, 3>> v;
  for (double a : {-1.0, 1.0}) {
    for (double b : {-phi, phi}) {
      v.push_back({0, a, b});
      v.push_back({a, b, 0});
      v.push_back({b, 0, a});
    }
  }
  for (const auto& p : v) x.insert(x.end(), p.begin(), p.end());
  // Faces: triples of mutually adjacent vertices (edge length 2).
  std::vector<int> s;
  auto d2 = [&](int i, int j) {
    double sum = 0;
    for (int k = 0; k < 3; ++k) sum += (v[i][k] - v[j][k]) * (v[i][k] - v[j][k]);
    return sum;
  };
  for (int i = 0; i < 12; ++i)
    for (int j = i + 1; j < 12; ++j)
      for (int k = j + 1; k < 12; ++k)
        if (std::fabs(d2(i, j) - 4) < 1e-9 && std::fabs(d2(j, k) - 4) < 1e-9 &&
            std::fabs(d2(i, k) - 4) < 1e-9)
          s.insert(s.end(), {0, i + 1, j + 1, k + 1});
  return mesh_data(3, x, s);
}

// Keeps the whole space-time mesh in memory and lets a test check it exactly.
struct CollectingSink : TentSink {
  int dimension = 1;
  std::vector<std::vector<double>> vertices;  // x..., t
  std::vector<Cone> cones;
  std::vector<std::vector<long>> simplices;
  std::vector<long> simplex_tent;
  std::vector<TentView> tents;  // spans not kept
  std::vector<long> tent_level;
  std::vector<int> tent_size;

  long add_vertex(std::span<const double> x, double t, const Cone& cone) override {
    std::vector<double> p(x.begin(), x.end());
    p.push_back(t);
    vertices.push_back(p);
    cones.push_back(cone);
    return static_cast<long>(vertices.size()) - 1;
  }
  void add_tent(const TentView& tent) override {
    for (std::size_t i = 0; i < tent.simplices.size(); i += tent.simplex_size) {
      simplices.emplace_back(tent.simplices.begin() + i,
                             tent.simplices.begin() + i + tent.simplex_size);
      simplex_tent.push_back(tent.id);
    }
    tent_level.push_back(tent.level);
    tent_size.push_back(static_cast<int>(tent.simplices.size()) / tent.simplex_size);
    TentView copy = tent;
    copy.elements = {};
    copy.dependencies = {};
    copy.simplices = {};
    tents.push_back(copy);
  }

  template <int Dim>
  int orientation(const std::vector<long>& s) const {
    SimplexPoints<Dim + 1, double> p{};
    for (int i = 0; i <= Dim + 1; ++i)
      for (int j = 0; j <= Dim; ++j) p[i][j] = vertices[s[i]][j];
    return orientation_sign<Dim + 1>(p);
  }

  // Exact: is the face made of these vertex ids causal at the cones of all its vertices?
  template <int Dim>
  bool causal(const std::vector<long>& face) const {
    FaceCoordinates<Dim, double> f{};
    std::vector<Cone> c;
    for (int i = 0; i <= Dim; ++i) {
      for (int j = 0; j < Dim; ++j) f.space[i][j] = vertices[face[i]][j];
      f.time[i] = vertices[face[i]][Dim];
      c.push_back(cones[face[i]]);
    }
    return face_is_causal<Dim, double, double>(f, c);
  }
};

}  // namespace tents::testing
