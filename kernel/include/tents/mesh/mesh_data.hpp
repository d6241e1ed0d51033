#pragma once
// What readers produce: plain arrays with every number read EXACTLY (a decimal string is
// the rational it denotes), and the source line of every vertex and simplex so that later
// validation can say `FILE:LINE: ...`.

#include <optional>
#include <string>
#include <vector>

#include "tents/number/rational.hpp"

namespace tents {

// A space mesh: `dimension` (1, 2 or 3) coordinates per vertex, dimension + 1 vertex ids
// (0-based) per simplex.
struct SpaceMeshData {
  std::string file;
  int dimension = 0;
  std::vector<Rational> coordinates;            // dimension per vertex
  std::vector<int> simplices;                   // dimension + 1 per simplex
  std::vector<long> vertex_lines;               // source line of each vertex (0 if none)
  std::vector<long> simplex_lines;              // source line of each simplex (0 if none)
  std::optional<std::vector<Rational>> times;   // non-flat initial front, one per vertex
  long times_line = 0;                          // where the times section starts (0 if none)
  std::optional<std::vector<Rational>> slopes;  // per-vertex slope, one per vertex

  std::size_t vertex_count() const { return vertex_lines.size(); }
  std::size_t simplex_count() const { return simplex_lines.size(); }
};

// A space-time mesh: `space_dimension` = n; each vertex has n space coordinates and then
// its time (n + 1 numbers); each simplex has n + 2 vertex ids.
struct SpaceTimeMeshData {
  std::string file;
  int space_dimension = 0;
  std::vector<Rational> coordinates;  // (n + 1) per vertex, time last
  std::vector<int> simplices;         // (n + 2) per simplex
  std::vector<long> vertex_lines;
  std::vector<long> simplex_lines;
  std::optional<std::vector<Rational>> slopes;  // per-vertex slope
  // Per-vertex metric M of the anisotropic cone g^T M g <= slope^2: n(n+1)/2 numbers per
  // vertex, upper triangle packed by columns (see tents/predicates/cone.hpp).
  std::optional<std::vector<Rational>> metrics;
  std::optional<std::vector<long>> tents;  // tent id of each simplex

  std::size_t vertex_count() const { return vertex_lines.size(); }
  std::size_t simplex_count() const { return simplex_lines.size(); }
};

}  // namespace tents
