#pragma once
// What readers produce: plain arrays with every number read EXACTLY (a decimal string is
// the rational it denotes), and the source line of every vertex and simplex so that later
// validation can say `FILE:LINE: ...`.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tents/number/rational.hpp"

namespace tents {

// Exact numbers held compactly (the compact space-time form below): a double for every
// number that is exactly one, and the exact value of each other number in a side table.
// A Rational costs dozens of bytes and heap limbs; a mesh written by tents has no
// exceptions at all.
struct CompactNumbers {
  // The number where it is exactly a double; NaN (never a number read) where it is not.
  std::vector<double> values;
  // (index, exact value) of the numbers that are not doubles, by increasing index.
  std::vector<std::pair<std::size_t, Rational>> exceptions;

  std::size_t size() const { return values.size(); }
  bool all_doubles() const { return exceptions.empty(); }
  // The exact value of number i.
  Rational exact(std::size_t i) const {
    if (!std::isnan(values[i])) return Rational(values[i]);
    const auto it = std::lower_bound(
        exceptions.begin(), exceptions.end(), i,
        [](const std::pair<std::size_t, Rational>& e, std::size_t k) { return e.first < k; });
    return it->second;
  }
  // Number i exactly equals number j.
  bool equal(std::size_t i, std::size_t j) const {
    if (!std::isnan(values[i]) && !std::isnan(values[j])) return values[i] == values[j];
    return exact(i) == exact(j);
  }
  void push_double(double value) { values.push_back(value); }
  // Keeps `value` as a double when it is exactly one.
  void push_exact(const Rational& value) {
    double d = 0.0;
    if (exactly_double(value, &d)) {
      values.push_back(d == 0.0 ? 0.0 : d);  // the exact zero is +0
      return;
    }
    exceptions.emplace_back(values.size(), value);
    values.push_back(std::numeric_limits<double>::quiet_NaN());
  }
};

// The source lines of a list of entries (vertices, simplices), which increase: kept as the
// runs of consecutive lines, one (first entry, its line) pair per run. A file without
// comments inside its sections has a single run per section, instead of 8 bytes per entry.
class LineIndex {
 public:
  // Appends the next entry's line (larger than the previous one's).
  void push(long line) {
    if (runs_.empty() ||
        runs_.back().second + static_cast<long>(size_ - runs_.back().first) != line) {
      runs_.emplace_back(size_, line);
    }
    ++size_;
  }
  // Appends `count` entries on consecutive lines from `first_line` on.
  void push_run(long first_line, std::size_t count) {
    if (count == 0) return;
    push(first_line);
    size_ += count - 1;
  }
  std::size_t size() const { return size_; }
  std::size_t runs() const { return runs_.size(); }
  long operator[](std::size_t i) const {
    const auto it = std::upper_bound(
        runs_.begin(), runs_.end(), i,
        [](std::size_t k, const std::pair<std::size_t, long>& run) { return k < run.first; });
    return std::prev(it)->second + static_cast<long>(i - std::prev(it)->first);
  }

 private:
  std::vector<std::pair<std::size_t, long>> runs_;
  std::size_t size_ = 0;
};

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
//
// The compact form (`compact`, from read_spacetime_mesh with SpaceTimeReadOptions::compact:
// what `tents certify` reads) holds the same exact numbers in compact_* instead: then
// coordinates, slopes, metrics, vertex_lines and simplex_lines are empty and `tents` is not
// kept (the certifier does not use it). The accessors below read either form.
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

  bool compact = false;
  CompactNumbers compact_coordinates;
  std::optional<CompactNumbers> compact_slopes;
  std::optional<CompactNumbers> compact_metrics;
  LineIndex compact_vertex_lines;
  LineIndex compact_simplex_lines;

  std::size_t vertex_count() const {
    return compact ? compact_vertex_lines.size() : vertex_lines.size();
  }
  std::size_t simplex_count() const {
    return compact ? compact_simplex_lines.size() : simplex_lines.size();
  }
  // Source line of vertex v / simplex s (0 when unknown).
  long vertex_line(std::size_t v) const {
    if (compact) return v < compact_vertex_lines.size() ? compact_vertex_lines[v] : 0;
    return v < vertex_lines.size() ? vertex_lines[v] : 0;
  }
  long simplex_line(std::size_t s) const {
    if (compact) return s < compact_simplex_lines.size() ? compact_simplex_lines[s] : 0;
    return s < simplex_lines.size() ? simplex_lines[s] : 0;
  }
  std::size_t coordinate_count() const {
    return compact ? compact_coordinates.size() : coordinates.size();
  }
  // The exact coordinate i (vertex i / (n + 1), axis i % (n + 1)).
  Rational coordinate(std::size_t i) const {
    return compact ? compact_coordinates.exact(i) : coordinates[i];
  }
  bool has_slopes() const { return compact ? compact_slopes.has_value() : slopes.has_value(); }
  bool has_metrics() const { return compact ? compact_metrics.has_value() : metrics.has_value(); }
};

}  // namespace tents
