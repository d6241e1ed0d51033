#pragma once
// Small meshes and an exact checking sink for the kernel's own tests.

#include <cmath>
#include <vector>

#include "tents/mesh/mesh_data.hpp"
#include "tents/mesh/space_mesh.hpp"
#include "tents/pitch/pitcher.hpp"
#include "tents/predicates/causal_face.hpp"
#include "tents/predicates/orientation.hpp"
#include "tents/support/acute_meshes.hpp"

namespace tents::testing {

using support::equilateral_patch;
using support::icosahedral_star;
using support::interval;
using support::mesh_data;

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

  // Exact checks of a pitched slab: the index of the first simplex that is not positively
  // oriented or has a non-vertical face (a tent's top or bottom) that is not causal at the
  // cones of all its vertices, or -1 when every simplex passes. Vertical faces (the same
  // space point twice) lie inside tents.
  template <int Dim>
  long first_invalid_simplex() const {
    for (std::size_t k = 0; k < simplices.size(); ++k) {
      const auto& s = simplices[k];
      if (orientation<Dim>(s) != 1) return static_cast<long>(k);
      for (int drop = 0; drop <= Dim + 1; ++drop) {
        std::vector<long> face;
        for (int i = 0; i <= Dim + 1; ++i) {
          if (i != drop) face.push_back(s[i]);
        }
        bool vertical = false;
        for (std::size_t a = 0; a < face.size(); ++a) {
          for (std::size_t b = a + 1; b < face.size(); ++b) {
            bool same = true;
            for (int j = 0; j < Dim; ++j) same &= vertices[face[a]][j] == vertices[face[b]][j];
            vertical |= same;
          }
        }
        if (!vertical && !causal<Dim>(face)) return static_cast<long>(k);
      }
    }
    return -1;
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
