// The A15 block generator (tents/meshes/a15.hpp). The template below was printed by
// scripts/a15_template.cpp (CGAL's Delaunay triangulation of a 5 x 5 x 5 block, the
// tetrahedra with their centroid in the central cell); meshes/tests/a15_test.cpp checks it
// exactly and meshes/tests/a15_cgal_test.cpp against CGAL again.

#include <cmath>
#include <string>
#include <vector>

#include "tents/meshes/a15.hpp"
#include "tents/number/error.hpp"
#include "tents/number/rational.hpp"
#include "tents/predicates/acute.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents {
namespace {

constexpr std::array<std::array<double, 3>, 8> kPoints = {{{0, 0, 0},
                                                           {0.5, 0.5, 0.5},
                                                           {0.25, 0, 0.5},
                                                           {0.75, 0, 0.5},
                                                           {0.5, 0.25, 0},
                                                           {0.5, 0.75, 0},
                                                           {0, 0.5, 0.25},
                                                           {0, 0.5, 0.75}}};

constexpr int kTemplateSize = 46;
constexpr std::array<A15Tetrahedron, kTemplateSize> kTemplate = {{
    {{{0, {0, 0, 1}}, {2, {0, 0, 0}}, {4, {0, 0, 1}}, {5, {0, -1, 1}}}},
    {{{0, {1, 0, 0}}, {3, {0, 0, 0}}, {4, {0, 0, 0}}, {5, {0, -1, 0}}}},
    {{{0, {1, 1, 0}}, {5, {0, 0, 0}}, {7, {1, 0, -1}}, {6, {1, 0, 0}}}},
    {{{0, {1, 1, 1}}, {5, {0, 0, 1}}, {3, {0, 1, 0}}, {7, {1, 0, 0}}}},
    {{{1, {0, 0, 0}}, {2, {0, 0, 0}}, {7, {0, 0, 0}}, {6, {0, 0, 0}}}},
    {{{1, {0, 0, 0}}, {2, {0, 1, 0}}, {5, {0, 0, 1}}, {3, {0, 1, 0}}}},
    {{{1, {0, 0, 0}}, {6, {0, 0, 0}}, {5, {0, 0, 0}}, {4, {0, 0, 0}}}},
    {{{1, {0, 0, 0}}, {6, {1, 0, 0}}, {3, {0, 1, 0}}, {7, {1, 0, 0}}}},
    {{{2, {0, 0, 0}}, {0, {0, 0, 1}}, {4, {0, 0, 1}}, {7, {0, 0, 0}}}},
    {{{2, {0, 0, 0}}, {3, {-1, 0, 0}}, {7, {0, 0, 0}}, {6, {0, 0, 0}}}},
    {{{2, {0, 0, 0}}, {4, {0, 0, 1}}, {1, {0, 0, 0}}, {7, {0, 0, 0}}}},
    {{{2, {0, 1, 0}}, {3, {-1, 1, 0}}, {7, {0, 0, 0}}, {0, {0, 1, 1}}}},
    {{{2, {0, 1, 0}}, {6, {0, 0, 0}}, {0, {0, 1, 0}}, {5, {0, 0, 0}}}},
    {{{2, {0, 1, 0}}, {7, {0, 0, 0}}, {1, {0, 0, 0}}, {5, {0, 0, 1}}}},
    {{{3, {-1, 0, 0}}, {0, {0, 0, 1}}, {2, {0, 0, 0}}, {7, {0, 0, 0}}}},
    {{{3, {-1, 0, 0}}, {2, {0, 0, 0}}, {0, {0, 0, 0}}, {6, {0, 0, 0}}}},
    {{{3, {-1, 1, 0}}, {2, {0, 1, 0}}, {7, {0, 0, 0}}, {6, {0, 0, 0}}}},
    {{{3, {0, 0, 0}}, {1, {0, 0, 0}}, {6, {1, 0, 0}}, {4, {0, 0, 0}}}},
    {{{3, {0, 0, 0}}, {2, {0, 0, 0}}, {1, {0, 0, 0}}, {4, {0, 0, 0}}}},
    {{{3, {0, 0, 0}}, {4, {0, 0, 1}}, {2, {0, 0, 0}}, {5, {0, -1, 1}}}},
    {{{3, {0, 0, 0}}, {6, {1, 0, 0}}, {0, {1, 0, 0}}, {4, {0, 0, 0}}}},
    {{{3, {0, 0, 0}}, {7, {1, 0, 0}}, {4, {0, 0, 1}}, {0, {1, 0, 1}}}},
    {{{4, {0, 0, 0}}, {2, {0, 0, 0}}, {0, {0, 0, 0}}, {5, {0, -1, 0}}}},
    {{{4, {0, 0, 0}}, {3, {0, 0, 0}}, {2, {0, 0, 0}}, {5, {0, -1, 0}}}},
    {{{4, {0, 0, 1}}, {2, {0, 0, 0}}, {1, {0, 0, 0}}, {3, {0, 0, 0}}}},
    {{{4, {0, 0, 1}}, {3, {0, 0, 0}}, {0, {1, 0, 1}}, {5, {0, -1, 1}}}},
    {{{5, {0, 0, 0}}, {2, {0, 1, 0}}, {1, {0, 0, 0}}, {3, {0, 1, 0}}}},
    {{{5, {0, 0, 0}}, {6, {0, 0, 0}}, {7, {0, 0, -1}}, {4, {0, 0, 0}}}},
    {{{5, {0, 0, 0}}, {6, {1, 0, 0}}, {1, {0, 0, 0}}, {4, {0, 0, 0}}}},
    {{{5, {0, 0, 1}}, {1, {0, 0, 0}}, {3, {0, 1, 0}}, {7, {1, 0, 0}}}},
    {{{5, {0, 0, 1}}, {4, {0, 0, 1}}, {1, {0, 0, 0}}, {7, {1, 0, 0}}}},
    {{{6, {0, 0, 0}}, {1, {0, 0, 0}}, {2, {0, 0, 0}}, {4, {0, 0, 0}}}},
    {{{6, {0, 0, 0}}, {2, {0, 0, 0}}, {0, {0, 0, 0}}, {4, {0, 0, 0}}}},
    {{{6, {0, 0, 0}}, {2, {0, 1, 0}}, {1, {0, 0, 0}}, {5, {0, 0, 0}}}},
    {{{6, {0, 0, 0}}, {3, {-1, 1, 0}}, {2, {0, 1, 0}}, {0, {0, 1, 0}}}},
    {{{6, {0, 0, 0}}, {7, {0, 0, -1}}, {0, {0, 1, 0}}, {5, {0, 0, 0}}}},
    {{{6, {1, 0, 0}}, {0, {1, 1, 0}}, {5, {0, 0, 0}}, {3, {0, 1, 0}}}},
    {{{6, {1, 0, 0}}, {5, {0, 0, 0}}, {1, {0, 0, 0}}, {3, {0, 1, 0}}}},
    {{{6, {1, 0, 0}}, {5, {0, 0, 0}}, {7, {1, 0, -1}}, {4, {0, 0, 0}}}},
    {{{6, {1, 0, 0}}, {7, {1, 0, -1}}, {0, {1, 0, 0}}, {4, {0, 0, 0}}}},
    {{{7, {0, 0, -1}}, {6, {0, 0, 0}}, {0, {0, 0, 0}}, {4, {0, 0, 0}}}},
    {{{7, {0, 0, 0}}, {2, {0, 1, 0}}, {0, {0, 1, 1}}, {5, {0, 0, 1}}}},
    {{{7, {0, 0, 0}}, {2, {0, 1, 0}}, {1, {0, 0, 0}}, {6, {0, 0, 0}}}},
    {{{7, {0, 0, 0}}, {4, {0, 0, 1}}, {1, {0, 0, 0}}, {5, {0, 0, 1}}}},
    {{{7, {1, 0, 0}}, {1, {0, 0, 0}}, {6, {1, 0, 0}}, {3, {0, 0, 0}}}},
    {{{7, {1, 0, 0}}, {4, {0, 0, 1}}, {1, {0, 0, 0}}, {3, {0, 0, 0}}}},
}};

// Corners poke out of their tetrahedron's cell by at most this many cells.
constexpr int kPad = 1;
constexpr bool corners_within_pad() {
  for (const auto& t : kTemplate) {
    for (const auto& corner : t) {
      if (corner.point < 0 || corner.point > 7) return false;
      for (const int d : corner.cell) {
        if (d < -kPad || d > kPad) return false;
      }
    }
  }
  return true;
}
static_assert(corners_within_pad());
// Positions are kept as integers in units of 2^-kFraction cell edges: the points are
// multiples of 1/4, the jitter steps of 2^-10.
constexpr int kFraction = 10;
constexpr long kUnit = 1L << kFraction;

// SplitMix64 (Steele, Lea and Flood): fixed arithmetic, so a seed means the same mesh on
// every platform (std::uniform_int_distribution is implementation-defined).
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in [-steps, steps] (the modulo bias, below 2^-55, does not matter here).
  long step(int steps) {
    return static_cast<long>(next() % static_cast<std::uint64_t>(2 * steps + 1)) - steps;
  }

 private:
  std::uint64_t state_;
};

void check_options(const A15Options& options) {
  long product = 1;
  for (const int n : options.cells) {
    if (n < 1 || n > kA15MaxCellsPerSide) {
      throw InputError("a15", 0,
                       "the cell counts must lie in 1.." + std::to_string(kA15MaxCellsPerSide) +
                           ", not " + std::to_string(n));
    }
    product *= n;
  }
  if (product > kA15MaxCells) {
    throw InputError("a15", 0,
                     std::to_string(product) + " cells are more than the " +
                         std::to_string(kA15MaxCells) + " a block may have");
  }
  if (std::abs(options.scale_exponent) > 900) {
    throw InputError("a15", 0, "the scale exponent must lie in -900..900");
  }
  if (options.jitter_steps < 0 || options.jitter_steps > 256) {
    throw InputError("a15", 0, "the jitter steps must lie in 0..256");
  }
}

// The cells of the block and the padded lattice around it that holds every corner.
class Block {
 public:
  explicit Block(const std::array<int, 3>& cells) : cells_(cells) {
    for (int i = 0; i < 3; ++i) padded_[i] = cells[i] + 2 * kPad;
  }
  long cell_count() const { return static_cast<long>(cells_[0]) * cells_[1] * cells_[2]; }
  std::array<int, 3> cell(long index) const {
    return {static_cast<int>(index % cells_[0]), static_cast<int>(index / cells_[0] % cells_[1]),
            static_cast<int>(index / cells_[0] / cells_[1])};
  }
  // -1 when the cell is outside the block.
  long cell_index(const std::array<int, 3>& c) const {
    for (int i = 0; i < 3; ++i) {
      if (c[i] < 0 || c[i] >= cells_[i]) return -1;
    }
    return (static_cast<long>(c[2]) * cells_[1] + c[1]) * cells_[0] + c[0];
  }
  long lattice_size() const { return 8L * padded_[0] * padded_[1] * padded_[2]; }
  // The lattice point `point` of cell c (which may lie one cell outside the block).
  long lattice_index(int point, const std::array<int, 3>& c) const {
    return ((static_cast<long>(c[2] + kPad) * padded_[1] + (c[1] + kPad)) * padded_[0] +
            (c[0] + kPad)) *
               8 +
           point;
  }
  void lattice_point(long index, int* point, std::array<int, 3>* c) const {
    *point = static_cast<int>(index % 8);
    index /= 8;
    (*c)[0] = static_cast<int>(index % padded_[0]) - kPad;
    index /= padded_[0];
    (*c)[1] = static_cast<int>(index % padded_[1]) - kPad;
    (*c)[2] = static_cast<int>(index / padded_[1]) - kPad;
  }

 private:
  std::array<int, 3> cells_;
  std::array<int, 3> padded_{};
};

std::array<int, 3> plus(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
std::array<int, 3> minus(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

// Where a point of each kind sits in the tetrahedra around it in the infinite lattice: the
// template tetrahedron and the corner. The tetrahedron (t, cell c - corner offset) contains
// the point of kind p at cell c.
struct Incidence {
  int tetrahedron;
  int corner;
};
std::array<std::vector<Incidence>, 8> incidences() {
  std::array<std::vector<Incidence>, 8> result;
  for (int t = 0; t < kTemplateSize; ++t) {
    for (int i = 0; i < 4; ++i) result[kTemplate[t][i].point].push_back({t, i});
  }
  return result;
}

class Generator {
 public:
  explicit Generator(const A15Options& options) : options_(options), block_(options.cells) {}

  A15Mesh run() {
    number_vertices();
    build_tetrahedra();
    A15Mesh mesh;
    std::vector<long> star;
    for (int v = 0; v < static_cast<int>(lattice_.size()); ++v) {
      mesh.interior_vertices += interior_star(v, &star) ? 1 : 0;
    }
    if (options_.jitter_seed) jitter(*options_.jitter_seed, &mesh);
    SpaceMeshData& data = mesh.data;
    data.file = "a15";
    data.dimension = 3;
    data.coordinates.reserve(units_.size());
    for (const long u : units_) data.coordinates.push_back(to_rational(coordinate(u)));
    data.simplices = std::move(simplices_);
    data.vertex_lines.assign(units_.size() / 3, 0);
    data.simplex_lines.assign(data.simplices.size() / 4, 0);
    return mesh;
  }

 private:
  // Ids in lattice order (so in z, then y, then x order of the cells): every corner of every
  // template tetrahedron of every cell of the block.
  void number_vertices() {
    ids_.assign(static_cast<std::size_t>(block_.lattice_size()), -1);
    for (long c = 0; c < block_.cell_count(); ++c) {
      const auto cell = block_.cell(c);
      for (const auto& t : kTemplate) {
        for (const auto& corner : t) {
          ids_[block_.lattice_index(corner.point, plus(cell, corner.cell))] = 0;
        }
      }
    }
    int next = 0;
    for (long k = 0; k < block_.lattice_size(); ++k) {
      if (ids_[k] < 0) continue;
      ids_[k] = next++;
      int point = 0;
      std::array<int, 3> c{};
      block_.lattice_point(k, &point, &c);
      for (int i = 0; i < 3; ++i) {
        units_.push_back(c[i] * kUnit + static_cast<long>(kPoints[point][i] * kUnit));
      }
      lattice_.push_back(k);
    }
  }

  void build_tetrahedra() {
    simplices_.reserve(static_cast<std::size_t>(block_.cell_count()) * kTemplateSize * 4);
    for (long c = 0; c < block_.cell_count(); ++c) {
      const auto cell = block_.cell(c);
      for (const auto& t : kTemplate) {
        for (const auto& corner : t) {
          simplices_.push_back(ids_[block_.lattice_index(corner.point, plus(cell, corner.cell))]);
        }
      }
    }
  }

  // Exact: |u| < 2^31 and the exponent keeps the value normal.
  double coordinate(long u) const {
    return std::ldexp(static_cast<double>(u), options_.scale_exponent - kFraction);
  }

  bool acute_and_positive(long tetrahedron) const {
    SimplexPoints<3, double> p{};
    for (int i = 0; i < 4; ++i) {
      const auto v = static_cast<std::size_t>(simplices_[tetrahedron * 4 + i]);
      for (int j = 0; j < 3; ++j) p[i][j] = coordinate(units_[v * 3 + j]);
    }
    return orientation_sign<3>(p) > 0 && is_acute<3>(p);
  }

  // The tetrahedra around vertex v when it is interior (all of its star in the infinite
  // lattice is in the block), else false.
  bool interior_star(int v, std::vector<long>* star) const {
    static const std::array<std::vector<Incidence>, 8> kIncidences = incidences();
    int point = 0;
    std::array<int, 3> c{};
    block_.lattice_point(lattice_[static_cast<std::size_t>(v)], &point, &c);
    star->clear();
    for (const Incidence& in : kIncidences[point]) {
      const long cell = block_.cell_index(minus(c, kTemplate[in.tetrahedron][in.corner].cell));
      if (cell < 0) return false;
      star->push_back(cell * kTemplateSize + in.tetrahedron);
    }
    return true;
  }

  void jitter(std::uint64_t seed, A15Mesh* mesh) {
    SplitMix64 random(seed);
    std::vector<long> star;
    const int vertices = static_cast<int>(units_.size() / 3);
    for (int v = 0; v < vertices; ++v) {
      if (!interior_star(v, &star)) continue;
      const std::array<long, 3> old = {units_[v * 3], units_[v * 3 + 1], units_[v * 3 + 2]};
      bool moved = false;
      for (int j = 0; j < 3; ++j) {
        const long step = random.step(options_.jitter_steps);
        units_[v * 3 + j] += step;
        moved = moved || step != 0;
      }
      if (!moved) continue;
      bool keep = true;
      for (const long t : star) keep = keep && acute_and_positive(t);
      if (keep) {
        ++mesh->jittered_vertices;
      } else {
        ++mesh->rejected_moves;
        for (int j = 0; j < 3; ++j) units_[v * 3 + j] = old[j];
      }
    }
  }

  const A15Options& options_;
  Block block_;
  std::vector<int> ids_;       // by lattice index, -1 for points no tetrahedron uses
  std::vector<long> lattice_;  // lattice index of each vertex
  std::vector<long> units_;    // 3 per vertex, in 2^-kFraction cell edges
  std::vector<int> simplices_;
};

}  // namespace

std::span<const std::array<double, 3>> a15_points() {
  return kPoints;
}

std::span<const A15Tetrahedron> a15_template() {
  return kTemplate;
}

A15Mesh generate_a15(const A15Options& options) {
  check_options(options);
  return Generator(options).run();
}

}  // namespace tents
