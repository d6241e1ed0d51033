#include "tents/support/non_acute_meshes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

#include "tents/mesh/space_mesh.hpp"
#include "tents/number/error.hpp"
#include "tents/support/acute_meshes.hpp"

#ifdef TENTS_HAVE_CGAL
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#endif

namespace tents::support {

namespace {

// Meshes are built on an integer lattice, coordinates below 2^24 (exact orientation in
// 128-bit integers), and then scaled by 2^-unit_bits: every coordinate is an exact double.
constexpr int kUnitBits = 8;
constexpr std::int64_t kUnit = std::int64_t{1} << kUnitBits;
__extension__ typedef __int128 Wide;

struct IntMesh {
  int dimension = 0;
  int unit_bits = kUnitBits;
  std::vector<std::int64_t> x;  // dimension per vertex
  std::vector<int> s;           // dimension + 1 per simplex
  int vertex_count() const { return static_cast<int>(x.size()) / dimension; }
};

Wide orientation(const IntMesh& m, const int* ids) {
  const int n = m.dimension;
  auto at = [&](int i, int j) { return Wide{m.x[static_cast<std::size_t>(ids[i]) * n + j]}; };
  if (n == 1) return at(1, 0) - at(0, 0);
  if (n == 2) {
    return (at(1, 0) - at(0, 0)) * (at(2, 1) - at(0, 1)) -
           (at(1, 1) - at(0, 1)) * (at(2, 0) - at(0, 0));
  }
  std::array<std::array<Wide, 3>, 3> d{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d[i][j] = at(i + 1, j) - at(0, j);
  return d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) -
         d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
         d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
}

// Swaps the last two vertices of every negatively oriented simplex; drops zero ones.
void orient_positively(IntMesh& m) {
  const int k = m.dimension + 1;
  std::vector<int> kept;
  for (std::size_t i = 0; i + k <= m.s.size(); i += k) {
    int* ids = m.s.data() + i;
    const Wide o = orientation(m, ids);
    if (o == 0) continue;
    if (o < 0) std::swap(ids[k - 1], ids[k - 2]);
    kept.insert(kept.end(), ids, ids + k);
  }
  m.s = std::move(kept);
}

bool all_positive(const IntMesh& m) {
  const int k = m.dimension + 1;
  for (std::size_t i = 0; i + k <= m.s.size(); i += k) {
    if (orientation(m, m.s.data() + i) <= 0) return false;
  }
  return true;
}

SpaceMeshData to_data(const IntMesh& m) {
  std::vector<double> x;
  x.reserve(m.x.size());
  for (const std::int64_t c : m.x) x.push_back(std::ldexp(static_cast<double>(c), -m.unit_bits));
  return mesh_data(m.dimension, x, m.s);
}

MeshCase finish(MeshCase c, int scale_exponent) {
  c.scale_exponent = scale_exponent;
  if (scale_exponent != 0) c.data = scaled(c.data, scale_exponent);
  c.dimension = c.data.dimension;
  if (!positively_oriented(c.data) || !is_valid_mesh(c.data)) {
    throw std::logic_error("non_acute_meshes: built an invalid mesh (" + c.family + ")");
  }
  return c;
}

// Moves every coordinate by an integer in [-amplitude, amplitude] from the seed, halving
// the amplitude until the result is positively oriented and passes the mesh checks.
// Returns the amplitude kept (0: no jitter).
std::int64_t jitter(IntMesh& m, std::int64_t amplitude, std::uint32_t seed) {
  const std::vector<std::int64_t> original = m.x;
  for (; amplitude > 0; amplitude /= 2) {
    for (std::size_t i = 0; i < m.x.size(); ++i) {
      const double u = unit_random(seed, i);  // [0, 1)
      const auto offset =
          static_cast<std::int64_t>(std::floor(u * static_cast<double>(2 * amplitude + 1)));
      m.x[i] = original[i] + offset - amplitude;
    }
    if (all_positive(m) && is_valid_mesh(to_data(m))) return amplitude;
  }
  m.x = original;
  return 0;
}

// Cumulative lattice coordinates of n cells whose widths grow from kUnit to kUnit * 2^r
// geometrically (rounded to integers; r = 0: uniform).
std::vector<std::int64_t> graded_axis(int n, int r) {
  std::vector<std::int64_t> axis = {0};
  for (int i = 0; i < n; ++i) {
    const double e = n > 1 ? static_cast<double>(r) * i / (n - 1) : 0.0;
    axis.push_back(axis.back() + std::llround(std::ldexp(std::exp2(e), kUnitBits)));
  }
  return axis;
}

bool flips(Diagonals d, int i, int j, std::uint32_t seed, int nx) {
  switch (d) {
    case Diagonals::parallel:
      return false;
    case Diagonals::alternating:
      return (i + j) % 2 != 0;
    case Diagonals::random:
      return unit_random(seed ^ 0x5bd1e995u, static_cast<std::uint64_t>(j) * nx + i) < 0.5;
  }
  return false;
}

const char* diagonals_name(Diagonals d) {
  switch (d) {
    case Diagonals::parallel:
      return "parallel";
    case Diagonals::alternating:
      return "alternating";
    case Diagonals::random:
      return "random";
  }
  return "?";
}

IntMesh grid_2d(const std::vector<std::int64_t>& ax, const std::vector<std::int64_t>& ay,
                Diagonals diagonals, std::uint32_t seed) {
  const int nx = static_cast<int>(ax.size()) - 1, ny = static_cast<int>(ay.size()) - 1;
  IntMesh m;
  m.dimension = 2;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) m.x.insert(m.x.end(), {ax[i], ay[j]});
  }
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (flips(diagonals, i, j, seed, nx)) {
        m.s.insert(m.s.end(), {a, b, d, b, c, d});  // diagonal b-d
      } else {
        m.s.insert(m.s.end(), {a, b, c, a, c, d});  // diagonal a-c
      }
    }
  }
  return m;
}

IntMesh kuhn_3d(const std::vector<std::int64_t>& ax, const std::vector<std::int64_t>& ay,
                const std::vector<std::int64_t>& az) {
  const int nx = static_cast<int>(ax.size()) - 1, ny = static_cast<int>(ay.size()) - 1,
            nz = static_cast<int>(az.size()) - 1;
  IntMesh m;
  m.dimension = 3;
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) m.x.insert(m.x.end(), {ax[i], ay[j], az[k]});
  auto id = [&](std::array<int, 3> p) { return (p[2] * (ny + 1) + p[1]) * (nx + 1) + p[0]; };
  std::array<int, 3> perm = {0, 1, 2};
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        // The six monotone paths from the cube's corner (i, j, k) to its opposite corner.
        std::sort(perm.begin(), perm.end());
        do {
          std::array<int, 3> p = {i, j, k};
          m.s.push_back(id(p));
          for (const int axis : perm) {
            ++p[axis];
            m.s.push_back(id(p));
          }
        } while (std::next_permutation(perm.begin(), perm.end()));
      }
    }
  }
  orient_positively(m);
  return m;
}

}  // namespace

bool is_valid_mesh(const SpaceMeshData& data) {
  try {
    SpaceMesh::build(data, {false});
    return true;
  } catch (const InputError&) {
    return false;
  }
}

bool positively_oriented(const SpaceMeshData& data) {
  try {
    const SpaceMesh mesh = SpaceMesh::build(data, {false});
    // build flips negative simplices: compare its simplices with the data's, vertex by vertex.
    const int k = data.dimension + 1;
    for (int s = 0; s < mesh.simplex_count(); ++s) {
      for (int i = 0; i < k; ++i) {
        if (mesh.simplex(s)[i] != data.simplices[static_cast<std::size_t>(s) * k + i]) return false;
      }
    }
    return true;
  } catch (const InputError&) {
    return false;
  }
}

MeshCase graded_interval_case(int cells, int ratio_exponent, bool shuffled, std::uint32_t seed,
                              int scale_exponent) {
  cells = std::clamp(cells, 1, 64);
  ratio_exponent = std::clamp(ratio_exponent, 0, 10);
  const std::vector<std::int64_t> axis = graded_axis(cells, ratio_exponent);
  std::vector<std::int64_t> widths(static_cast<std::size_t>(cells));
  for (int i = 0; i < cells; ++i) widths[i] = axis[i + 1] - axis[i];
  if (shuffled) {
    for (int i = cells - 1; i > 0; --i) {  // Fisher-Yates from the seed
      const int j = static_cast<int>(unit_random(seed, i) * (i + 1));
      std::swap(widths[i], widths[std::min(j, i)]);
    }
  }
  IntMesh m;
  m.dimension = 1;
  m.x.push_back(0);
  for (const std::int64_t w : widths) m.x.push_back(m.x.back() + w);
  for (int i = 0; i < cells; ++i) m.s.insert(m.s.end(), {i, i + 1});
  MeshCase c;
  c.data = to_data(m);
  c.graded = ratio_exponent > 0;
  c.jittered = shuffled && ratio_exponent > 0;
  c.family = std::string("1D ") + (shuffled ? "non-uniform" : "graded") + " interval (ratio 2^" +
             std::to_string(ratio_exponent) + ")";
  return finish(std::move(c), scale_exponent);
}

MeshCase right_grid_case(int nx, int ny, Diagonals diagonals, int jitter_permille,
                         std::uint32_t seed, int scale_exponent) {
  nx = std::clamp(nx, 1, 32);
  ny = std::clamp(ny, 1, 32);
  IntMesh m = grid_2d(graded_axis(nx, 0), graded_axis(ny, 0), diagonals, seed);
  const std::int64_t amplitude =
      jitter(m, kUnit * std::clamp(jitter_permille, 0, 450) / 1000, seed);
  MeshCase c;
  c.data = to_data(m);
  c.jittered = amplitude > 0;
  c.near_right = amplitude == 0;
  c.family = "2D right-triangle grid " + std::to_string(nx) + "x" + std::to_string(ny) + " (" +
             diagonals_name(diagonals) + " diagonals)";
  return finish(std::move(c), scale_exponent);
}

MeshCase graded_grid_case(int nx, int ny, int rx, int ry, Diagonals diagonals, std::uint32_t seed,
                          int scale_exponent) {
  nx = std::clamp(nx, 1, 32);
  ny = std::clamp(ny, 1, 32);
  rx = std::clamp(rx, 0, 10);
  ry = std::clamp(ry, 0, 10);
  IntMesh m = grid_2d(graded_axis(nx, rx), graded_axis(ny, ry), diagonals, seed);
  MeshCase c;
  c.data = to_data(m);
  c.graded = rx > 0 || ry > 0;
  c.near_right = true;
  c.family = "2D graded grid " + std::to_string(nx) + "x" + std::to_string(ny) + " (ratios 2^" +
             std::to_string(rx) + ", 2^" + std::to_string(ry) + ", " + diagonals_name(diagonals) +
             " diagonals)";
  return finish(std::move(c), scale_exponent);
}

MeshCase kuhn_grid_case(int nx, int ny, int nz, int jitter_permille, std::uint32_t seed,
                        int scale_exponent) {
  nx = std::clamp(nx, 1, 8);
  ny = std::clamp(ny, 1, 8);
  nz = std::clamp(nz, 1, 8);
  IntMesh m = kuhn_3d(graded_axis(nx, 0), graded_axis(ny, 0), graded_axis(nz, 0));
  const std::int64_t amplitude =
      jitter(m, kUnit * std::clamp(jitter_permille, 0, 300) / 1000, seed);
  MeshCase c;
  c.data = to_data(m);
  c.jittered = amplitude > 0;
  c.near_right = amplitude == 0;
  c.family =
      "3D Kuhn grid " + std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz);
  return finish(std::move(c), scale_exponent);
}

MeshCase graded_kuhn_case(int nx, int ny, int nz, int rx, int ry, int rz, int scale_exponent) {
  nx = std::clamp(nx, 1, 8);
  ny = std::clamp(ny, 1, 8);
  nz = std::clamp(nz, 1, 8);
  rx = std::clamp(rx, 0, 10);
  ry = std::clamp(ry, 0, 10);
  rz = std::clamp(rz, 0, 10);
  IntMesh m = kuhn_3d(graded_axis(nx, rx), graded_axis(ny, ry), graded_axis(nz, rz));
  MeshCase c;
  c.data = to_data(m);
  c.graded = rx > 0 || ry > 0 || rz > 0;
  c.near_right = true;
  c.family = "3D graded Kuhn grid " + std::to_string(nx) + "x" + std::to_string(ny) + "x" +
             std::to_string(nz) + " (ratios 2^" + std::to_string(rx) + ", 2^" + std::to_string(ry) +
             ", 2^" + std::to_string(rz) + ")";
  return finish(std::move(c), scale_exponent);
}

std::vector<double> box_front(const SpaceMesh& mesh, const ConeField& field, int amplitude,
                              std::uint32_t seed) {
  if (amplitude <= 0) return {};
  const double bound = mesh.smallest_height() * smallest_vertex_slope(mesh, field, {}) /
                       (2.0 * mesh.dimension() * amplitude);
  const double unit = std::ldexp(1.0, std::ilogb(bound) - 1);
  std::vector<double> times(mesh.vertex_count());
  bool some_step = false;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const int k = std::min(amplitude, static_cast<int>(unit_random(seed, v) * (amplitude + 1)));
    times[v] = unit * k;
    some_step = some_step || k > 0;
  }
  if (!some_step) return {};
  return times;
}

double progress_slab_end(const SpaceMesh& mesh, const ConeField& field,
                         const std::vector<double>& times, int quarters) {
  double highest = 0.0;
  for (const double t : times) highest = std::max(highest, t);
  const double reach = std::min(mesh.largest_edge(), 16.0 * mesh.smallest_height());
  return highest + std::max(quarters, 1) / 4.0 * reach * smallest_vertex_slope(mesh, field, times);
}

#ifdef TENTS_HAVE_CGAL

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// `points` distinct random lattice points in [0, 2^bits)^dimension (fewer if duplicates).
std::vector<std::array<std::int64_t, 3>> random_points(int dimension, int points, int bits,
                                                       std::uint32_t seed) {
  const double range = std::ldexp(1.0, bits);
  std::set<std::array<std::int64_t, 3>> seen;
  std::vector<std::array<std::int64_t, 3>> out;
  for (int p = 0; p < points; ++p) {
    std::array<std::int64_t, 3> q{};
    for (int j = 0; j < dimension; ++j) {
      q[j] = static_cast<std::int64_t>(unit_random(seed, static_cast<std::uint64_t>(p) * 3 + j) *
                                       range);
    }
    if (seen.insert(q).second) out.push_back(q);
  }
  return out;
}

void add_box_corners(int dimension, int bits, std::vector<std::array<std::int64_t, 3>>& pts) {
  const std::int64_t top = (std::int64_t{1} << bits) - 1;
  for (int mask = 0; mask < (1 << dimension); ++mask) {
    std::array<std::int64_t, 3> q{};
    for (int j = 0; j < dimension; ++j) q[j] = (mask >> j) & 1 ? top : 0;
    if (std::find(pts.begin(), pts.end(), q) == pts.end()) pts.push_back(q);
  }
}

int clamp_bits(int bits) {
  return std::clamp(bits, 2, 20);
}

template <typename Triangulation, typename Point, int Dim>
IntMesh delaunay(int points, int bits, std::uint32_t seed) {
  auto pts = random_points(Dim, std::max(points, Dim + 1), bits, seed);
  for (int attempt = 0; attempt < 2; ++attempt) {
    Triangulation dt;
    std::vector<std::pair<Point, int>> input;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if constexpr (Dim == 2) {
        input.push_back({Point(static_cast<double>(pts[i][0]), static_cast<double>(pts[i][1])),
                         static_cast<int>(i)});
      } else {
        input.push_back({Point(static_cast<double>(pts[i][0]), static_cast<double>(pts[i][1]),
                               static_cast<double>(pts[i][2])),
                         static_cast<int>(i)});
      }
    }
    // The lattice coordinates are exact doubles and CGAL keeps the points as given, so each
    // vertex is found again by its point (insertion in CGAL's own order).
    std::map<Point, int> index;
    for (const auto& entry : input) index.emplace(entry.first, entry.second);
    for (const auto& entry : input) dt.insert(entry.first);
    if (dt.dimension() < Dim) {
      add_box_corners(Dim, bits, pts);
      continue;
    }
    IntMesh m;
    m.dimension = Dim;
    m.unit_bits = bits;  // the box [0, 2^bits) becomes [0, 1)
    for (const auto& q : pts) {
      for (int j = 0; j < Dim; ++j) m.x.push_back(q[j]);
    }
    if constexpr (Dim == 2) {
      for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
        for (int i = 0; i < 3; ++i) m.s.push_back(index.at(f->vertex(i)->point()));
      }
    } else {
      for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
        for (int i = 0; i < 4; ++i) m.s.push_back(index.at(c->vertex(i)->point()));
      }
    }
    orient_positively(m);  // drops the simplices of zero measure (exact)
    return m;
  }
  throw std::logic_error("delaunay: the box corners are degenerate");
}

// Keeps only the vertices some simplex uses (a dropped simplex or a duplicate can leave one).
IntMesh compact(const IntMesh& m) {
  std::vector<int> renumber(m.vertex_count(), -1);
  IntMesh out;
  out.dimension = m.dimension;
  out.unit_bits = m.unit_bits;
  for (const int v : m.s) {
    if (renumber[v] < 0) {
      renumber[v] = out.vertex_count();
      for (int j = 0; j < m.dimension; ++j) out.x.push_back(m.x[v * m.dimension + j]);
    }
    out.s.push_back(renumber[v]);
  }
  return out;
}

}  // namespace

bool have_delaunay() {
  return true;
}

MeshCase delaunay_2d_case(int points, int bits, std::uint32_t seed, int scale_exponent) {
  using Point = Kernel::Point_2;
  bits = clamp_bits(bits);
  points = std::clamp(points, 3, 400);
  IntMesh m =
      compact(delaunay<CGAL::Delaunay_triangulation_2<Kernel>, Point, 2>(points, bits, seed));
  MeshCase c;
  c.data = to_data(m);
  c.jittered = true;
  c.family = "2D Delaunay of " + std::to_string(points) + " points on a 2^" + std::to_string(bits) +
             " lattice";
  return finish(std::move(c), scale_exponent);
}

MeshCase delaunay_3d_case(int points, int bits, std::uint32_t seed, int scale_exponent) {
  using Point = Kernel::Point_3;
  bits = clamp_bits(bits);
  points = std::clamp(points, 4, 200);
  IntMesh m =
      compact(delaunay<CGAL::Delaunay_triangulation_3<Kernel>, Point, 3>(points, bits, seed));
  MeshCase c;
  c.data = to_data(m);
  c.jittered = true;
  c.family = "3D Delaunay of " + std::to_string(points) + " points on a 2^" + std::to_string(bits) +
             " lattice";
  return finish(std::move(c), scale_exponent);
}

#else

bool have_delaunay() {
  return false;
}

MeshCase delaunay_2d_case(int, int, std::uint32_t, int) {
  throw std::logic_error("delaunay_2d_case: built without CGAL");
}

MeshCase delaunay_3d_case(int, int, std::uint32_t, int) {
  throw std::logic_error("delaunay_3d_case: built without CGAL");
}

#endif

}  // namespace tents::support
