#pragma once
// A TentSink that keeps the whole space-time mesh in memory, so that a test can check the
// kernel's output exactly (orientation, causality) and hand it to the certifier without a
// file in between.

#include <span>
#include <string>
#include <vector>

#include "tents/mesh/mesh_data.hpp"
#include "tents/pitch/pitcher.hpp"
#include "tents/predicates/cone.hpp"

namespace tents::support {

struct CollectingSink : TentSink {
  int dimension = 0;                                 // n, set by the first vertex
  std::vector<std::vector<double>> vertices;         // x_1..x_n, t
  std::vector<Cone> cones;                           // the cone each vertex carries
  std::vector<std::vector<long>> simplices;          // n + 2 vertex ids each
  std::vector<long> simplex_tent;                    // the tent id of each simplex
  std::vector<TentView> tents;                       // spans cleared: they die with the call
  std::vector<std::vector<int>> tent_elements;       // the space star of each tent
  std::vector<std::vector<long>> tent_dependencies;  // the tents right below each tent
  std::vector<long> tent_level;
  std::vector<int> tent_size;  // simplices per tent

  long add_vertex(std::span<const double> x, double t, const Cone& cone) override;
  void add_tent(const TentView& tent) override;

  // Exact sign of the orientation of simplex s (+1 for every simplex a correct kernel emits).
  int orientation(std::size_t s) const;
  // Exact: is the face with these vertex ids causal at the cones of all its vertices?
  bool causal(const std::vector<long>& face) const;
  // True when two vertices of the face share their space point (the face contains a pole,
  // its projection is degenerate: inside a tent, never causal).
  bool vertical(const std::vector<long>& face) const;
};

// The sink's mesh as certifier input: exact rational coordinates (every double is a
// rational), simplices, the tent of each simplex, and per-vertex cones as slopes
// slope/speed (exact rationals) plus metrics when some cone is anisotropic (identity for the
// isotropic ones), so that the certifier decides with exactly the cones the kernel used.
SpaceTimeMeshData to_spacetime_data(const CollectingSink& sink,
                                    const std::string& file = "kernel output");

}  // namespace tents::support
