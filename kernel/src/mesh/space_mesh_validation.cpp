#include "space_mesh_validation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "tents/mesh/dimension.hpp"
#include "tents/number/error.hpp"
#include "tents/predicates/acute.hpp"
#include "tents/predicates/simplex_overlap.hpp"

namespace tents::mesh_validation {
namespace {

std::string simplex_noun(int dim, bool plural) {
  if (dim == 1) return plural ? "segments" : "segment";
  if (dim == 2) return plural ? "triangles" : "triangle";
  return plural ? "tetrahedra" : "tetrahedron";
}
std::string facet_noun(int dim) {
  return dim == 1 ? "vertex" : dim == 2 ? "edge" : "face";
}

std::string simplex_with_line(const SpaceMesh& mesh, int s) {
  return std::to_string(s) + " (line " + std::to_string(mesh.simplex_line(s)) + ")";
}

[[noreturn]] void not_embedded(const SpaceMesh& mesh, long line, const std::string& what) {
  throw InputError(mesh.file(), line, what + " (the space mesh must be embedded)");
}

// ---------------------------------------------------------------------------------------------
// Winding around interior codimension-2 faces E. In the plane normal to E each simplex is a
// wedge between the rays to its two other vertices, p then q counter-clockwise (orient(E, p,
// q) > 0); around an interior face, with conforming facets, every ray ends one wedge and
// starts the next, so the number of wedges holding a direction is the same for every
// direction off the rays: the winding number. It is counted for the direction u just
// counter-clockwise of the first wedge's ray p, by orientation signs only.

struct Wedge {
  int p, q;
};

// cross(x, y): the sign of orient(E, x, y), y counter-clockwise of x around E.
template <class Cross>
long wedges_holding_u(const std::vector<Wedge>& wedges, const Cross& cross) {
  const int a = wedges.front().p;
  long count = 0;
  for (const Wedge& w : wedges) {
    // sign of cross(p, u)
    int cp;
    if (w.p == a) {
      cp = 1;
    } else if (const int c = cross(w.p, a); c != 0) {
      cp = c;
    } else {
      cp = cross(w.q, a) < 0 ? 1 : -1;  // p along a (then a precedes q) or opposite to it
    }
    if (cp <= 0) continue;
    // sign of cross(u, q)
    int cq;
    if (w.q == a) {
      cq = -1;
    } else if (const int c = cross(w.q, a); c != 0) {
      cq = -c;
    } else {
      cq = cross(w.p, a) > 0 ? -1 : 1;
    }
    if (cq > 0) ++count;
  }
  return count;
}

void check_winding_2d(const SpaceMesh& mesh) {
  std::vector<Wedge> wedges;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    if (!mesh.active(v) || mesh.on_boundary(v)) continue;
    wedges.clear();
    for (const int s : mesh.star(v)) {
      const auto ids = mesh.simplex(s);
      const int l = mesh.local_index(s, v);
      wedges.push_back({ids[(l + 1) % 3], ids[(l + 2) % 3]});  // a rotation keeps orientation
    }
    const auto o = mesh.point(v);
    const auto cross = [&](int x, int y) {
      SimplexPoints<2, double> p{};
      p[0] = {o[0], o[1]};
      p[1] = {mesh.point(x)[0], mesh.point(x)[1]};
      p[2] = {mesh.point(y)[0], mesh.point(y)[1]};
      return orientation_sign<2>(p);
    };
    const long winding = wedges_holding_u(wedges, cross);
    if (winding != 1) {
      not_embedded(mesh, mesh.vertex_line(v),
                   "the " + std::to_string(wedges.size()) + " triangles around vertex " +
                       std::to_string(v) + " (line " + std::to_string(mesh.vertex_line(v)) +
                       ") wind " + std::to_string(winding) + " times around it");
    }
  }
}

void check_winding_3d(const SpaceMesh& mesh, const std::vector<int>& across) {
  struct Record {
    int a, b;  // the edge, a < b
    int simplex;
    Wedge wedge;
    bool boundary;  // a boundary facet of this tetrahedron holds the edge
    bool operator<(const Record& o) const {
      return a != o.a ? a < o.a : b != o.b ? b < o.b : simplex < o.simplex;
    }
  };
  std::vector<Record> records;
  records.reserve(static_cast<std::size_t>(mesh.simplex_count()) * 6);
  for (int s = 0; s < mesh.simplex_count(); ++s) {
    const auto ids = mesh.simplex(s);
    for (int i = 0; i < 4; ++i) {
      for (int j = i + 1; j < 4; ++j) {
        int k = 0;
        while (k == i || k == j) ++k;
        const int l = 6 - i - j - k;
        // (i, j, k, l) is an even permutation of (0, 1, 2, 3) iff orient(ids[i], ids[j],
        // ids[k], ids[l]) > 0; count its inversions.
        const std::array<int, 4> perm{i, j, k, l};
        int inversions = 0;
        for (int x = 0; x < 4; ++x) {
          for (int y = x + 1; y < 4; ++y) inversions += perm[x] > perm[y] ? 1 : 0;
        }
        bool positive = inversions % 2 == 0;
        int a = ids[i], b = ids[j];
        if (b < a) {
          std::swap(a, b);
          positive = !positive;
        }
        Record r;
        r.a = a;
        r.b = b;
        r.simplex = s;
        r.wedge = positive ? Wedge{ids[k], ids[l]} : Wedge{ids[l], ids[k]};
        r.boundary = across[static_cast<std::size_t>(s) * 4 + k] < 0 ||
                     across[static_cast<std::size_t>(s) * 4 + l] < 0;
        records.push_back(r);
      }
    }
  }
  std::sort(records.begin(), records.end());
  std::vector<Wedge> wedges;
  for (std::size_t begin = 0; begin < records.size();) {
    std::size_t end = begin + 1;
    while (end < records.size() && records[end].a == records[begin].a &&
           records[end].b == records[begin].b)
      ++end;
    bool interior = true;
    wedges.clear();
    for (std::size_t r = begin; r < end; ++r) {
      interior = interior && !records[r].boundary;
      wedges.push_back(records[r].wedge);
    }
    if (interior) {
      const int a = records[begin].a, b = records[begin].b;
      const auto cross = [&](int x, int y) {
        SimplexPoints<3, double> p{};
        const int ids[4] = {a, b, x, y};
        for (int i = 0; i < 4; ++i) {
          for (int j = 0; j < 3; ++j) p[i][j] = mesh.point(ids[i])[j];
        }
        return orientation_sign<3>(p);
      };
      const long winding = wedges_holding_u(wedges, cross);
      if (winding != 1) {
        not_embedded(mesh, mesh.vertex_line(a),
                     "the " + std::to_string(wedges.size()) + " tetrahedra around edge " +
                         std::to_string(a) + "-" + std::to_string(b) + " (vertex lines " +
                         std::to_string(mesh.vertex_line(a)) + " and " +
                         std::to_string(mesh.vertex_line(b)) + ") wind " + std::to_string(winding) +
                         " times around it");
      }
    }
    begin = end;
  }
}

// ---------------------------------------------------------------------------------------------
// Overlap: pairs of simplices whose bounding boxes overlap (with positive measure), found by
// bucketing the boxes into a uniform grid of about one simplex per cell (sorted cell keys), so
// that a mesh of well-shaped simplices costs n log n and not the n^(2 - 1/d) of a sweep along
// one axis. The grid only finds candidates: its doubles need not be exact, only monotone
// (a box overlapping another gets an overlapping range of cells); every candidate is decided
// by the exact test.

template <int Dim>
void check_overlaps(const SpaceMesh& mesh) {
  const int n = mesh.simplex_count();
  std::vector<std::array<double, Dim>> lo(n), hi(n);
  std::array<double, Dim> low{}, high{};
  for (int s = 0; s < n; ++s) {
    const auto ids = mesh.simplex(s);
    for (int k = 0; k < Dim; ++k) lo[s][k] = hi[s][k] = mesh.point(ids[0])[k];
    for (int i = 1; i <= Dim; ++i) {
      for (int k = 0; k < Dim; ++k) {
        lo[s][k] = std::min(lo[s][k], mesh.point(ids[i])[k]);
        hi[s][k] = std::max(hi[s][k], mesh.point(ids[i])[k]);
      }
    }
    for (int k = 0; k < Dim; ++k) {
      low[k] = s == 0 ? lo[s][k] : std::min(low[k], lo[s][k]);
      high[k] = s == 0 ? hi[s][k] : std::max(high[k], hi[s][k]);
    }
  }
  // Halves, so that a span from -1e308 to 1e308 stays finite; positive: no simplex is flat.
  std::array<double, Dim> span{};
  std::array<long, Dim> cells{};
  for (int k = 0; k < Dim; ++k) {
    span[k] = high[k] * 0.5 - low[k] * 0.5;
    cells[k] = 1;
    if (!(span[k] > 0.0)) continue;  // only for subnormal spans, where halving loses them
    double relative = 0.0;           // mean box extent over the span, in [0, 1]
    for (int s = 0; s < n; ++s) relative += (hi[s][k] * 0.5 - lo[s][k] * 0.5) / span[k];
    relative /= n;
    constexpr double kMaxCells = 1 << 20;
    if (relative * kMaxCells > 1.0) cells[k] = static_cast<long>(std::floor(1.0 / relative));
    if (!(relative * kMaxCells > 1.0)) cells[k] = static_cast<long>(kMaxCells);
  }
  // Monotone in x: x / 2 - low / 2 is in [0, span] (rounding keeps the order), and so on.
  const auto cell = [&](double x, int k) -> long {
    if (cells[k] == 1) return 0;
    const double position = (x * 0.5 - low[k] * 0.5) / span[k] * static_cast<double>(cells[k]);
    return std::min(cells[k] - 1, static_cast<long>(std::max(0.0, std::floor(position))));
  };
  // A few simplices far larger than the rest would each cover many cells: coarsen the grid
  // until the entries stay within a constant per simplex.
  const long budget = (4L << Dim) * static_cast<long>(n);
  std::vector<std::array<long, Dim>> first(n), last(n);
  for (;;) {
    long entries = 0;
    for (int s = 0; s < n && entries <= budget; ++s) {
      long product = 1;
      for (int k = 0; k < Dim; ++k) {
        first[s][k] = cell(lo[s][k], k);
        last[s][k] = cell(hi[s][k], k);
        product *= last[s][k] - first[s][k] + 1;
      }
      entries += product;
    }
    bool coarsest = true;
    for (int k = 0; k < Dim; ++k) coarsest = coarsest && cells[k] == 1;
    if (entries <= budget || coarsest) break;
    for (int k = 0; k < Dim; ++k) cells[k] = std::max(1L, cells[k] / 2);
  }
  struct Entry {
    std::uint64_t key;
    int simplex;
    bool operator<(const Entry& o) const {
      return key != o.key ? key < o.key : simplex < o.simplex;
    }
  };
  std::vector<Entry> entries;
  for (int s = 0; s < n; ++s) {
    std::array<long, Dim> c = first[s];
    for (;;) {
      std::uint64_t key = 0;
      for (int k = 0; k < Dim; ++k) key = key * static_cast<std::uint64_t>(cells[k]) + c[k];
      entries.push_back({key, s});
      int k = 0;
      while (k < Dim && c[k] == last[s][k]) {
        c[k] = first[s][k];
        ++k;
      }
      if (k == Dim) break;
      ++c[k];
    }
  }
  std::sort(entries.begin(), entries.end());

  const auto test = [&](int i, int j, const std::array<long, Dim>& at) {
    for (int k = 0; k < Dim; ++k) {
      if (!(lo[i][k] < hi[j][k] && lo[j][k] < hi[i][k])) return;
      // Each pair once: in the cell of the low corner of the boxes' intersection.
      if (std::max(first[i][k], first[j][k]) != at[k]) return;
    }
    // A shared facet: the facet check put them on opposite sides of it. A shared
    // codimension-2 face with a vertex off the boundary: that face is interior and the
    // simplices around it wind once (checked first), so they lie in disjoint wedges.
    int shared = 0;
    bool interior_vertex = false;
    for (const int x : mesh.simplex(i)) {
      for (const int y : mesh.simplex(j)) {
        if (x == y) {
          ++shared;
          interior_vertex = interior_vertex || !mesh.on_boundary(x);
        }
      }
    }
    if (shared == Dim || (Dim >= 2 && shared == Dim - 1 && interior_vertex)) return;
    if (simplex_interiors_overlap<Dim, double>(simplex_points<Dim>(mesh, i),
                                               simplex_points<Dim>(mesh, j))) {
      const int a = std::min(i, j), b = std::max(i, j);
      not_embedded(mesh, mesh.simplex_line(b),
                   simplex_noun(Dim, true) + " " + simplex_with_line(mesh, a) + " and " +
                       simplex_with_line(mesh, b) + " overlap without sharing " +
                       (Dim == 2 ? "an " : "a ") + facet_noun(Dim));
    }
  };
  for (std::size_t begin = 0; begin < entries.size();) {
    std::size_t end = begin + 1;
    while (end < entries.size() && entries[end].key == entries[begin].key) ++end;
    std::array<long, Dim> at{};  // the group's cell
    std::uint64_t key = entries[begin].key;
    for (int k = Dim - 1; k >= 0; --k) {
      at[k] = static_cast<long>(key % static_cast<std::uint64_t>(cells[k]));
      key /= static_cast<std::uint64_t>(cells[k]);
    }
    for (std::size_t x = begin; x < end; ++x) {
      for (std::size_t y = x + 1; y < end; ++y) test(entries[x].simplex, entries[y].simplex, at);
    }
    begin = end;
  }
}

// A facet as its sorted vertex ids, with the simplex and the local index it omits.
struct FacetRecord {
  std::array<int, 3> key{-1, -1, -1};
  int simplex = -1;
  int omitted = -1;
  bool operator<(const FacetRecord& o) const {
    return key != o.key ? key < o.key : simplex < o.simplex;
  }
};

FacetRecord facet_record(std::span<const int> simplex, int s, int omitted) {
  FacetRecord r;
  r.simplex = s;
  r.omitted = omitted;
  int n = 0;
  for (int i = 0; i < static_cast<int>(simplex.size()); ++i) {
    if (i != omitted) r.key[n++] = simplex[i];
  }
  // At most three ids: a sorting network (std::sort here trips -Warray-bounds in GCC 12).
  auto order = [&](int i, int j) {
    if (j < n && r.key[j] < r.key[i]) std::swap(r.key[i], r.key[j]);
  };
  order(0, 1);
  order(1, 2);
  order(0, 1);
  return r;
}

}  // namespace

std::vector<int> check_orientation(const SpaceMesh& mesh) {
  std::vector<int> negative;
  with_dimension(mesh.dimension(), [&](auto d) {
    constexpr int Dim = decltype(d)::value;
    for (int s = 0; s < mesh.simplex_count(); ++s) {
      const int sign = orientation_sign<Dim>(simplex_points<Dim>(mesh, s));
      if (sign == 0) {
        throw InputError(mesh.file(), mesh.simplex_line(s),
                         "simplex " + std::to_string(s) + " is degenerate (zero " +
                             (Dim == 1   ? "length"
                              : Dim == 2 ? "area"
                                         : "volume") +
                             ")");
      }
      if (sign < 0) negative.push_back(s);
    }
  });
  return negative;
}

void check_duplicate_vertices(const SpaceMesh& mesh) {
  const int nv = mesh.vertex_count();
  std::vector<char> used(nv, 0);
  for (int s = 0; s < mesh.simplex_count(); ++s) {
    for (const int id : mesh.simplex(s)) used[id] = 1;
  }
  std::vector<int> order;
  for (int v = 0; v < nv; ++v) {
    if (used[v]) order.push_back(v);
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const auto pa = mesh.point(a), pb = mesh.point(b);
    return std::lexicographical_compare(pa.begin(), pa.end(), pb.begin(), pb.end());
  });
  for (std::size_t i = 1; i < order.size(); ++i) {
    const auto pa = mesh.point(order[i - 1]), pb = mesh.point(order[i]);
    if (std::equal(pa.begin(), pa.end(), pb.begin())) {
      const int first = std::min(order[i - 1], order[i]);
      const int second = std::max(order[i - 1], order[i]);
      throw InputError(mesh.file(), mesh.vertex_line(second),
                       "vertex " + std::to_string(second) + " duplicates vertex " +
                           std::to_string(first) + " (same coordinates)");
    }
  }
}

std::vector<int> check_conforming_facets(const SpaceMesh& mesh) {
  const int dim = mesh.dimension();
  const int ns = mesh.simplex_count();
  std::vector<FacetRecord> facets;
  facets.reserve(static_cast<std::size_t>(ns) * (dim + 1));
  for (int s = 0; s < ns; ++s) {
    for (int i = 0; i <= dim; ++i) facets.push_back(facet_record(mesh.simplex(s), s, i));
  }
  std::sort(facets.begin(), facets.end());
  std::vector<int> across(static_cast<std::size_t>(ns) * (dim + 1), -1);
  for (std::size_t begin = 0; begin < facets.size();) {
    std::size_t end = begin + 1;
    while (end < facets.size() && facets[end].key == facets[begin].key) ++end;
    if (end - begin > 2) {
      const int s = facets[begin + 2].simplex;
      throw InputError(mesh.file(), mesh.simplex_line(s),
                       "non-manifold: a facet of simplex " + std::to_string(s) +
                           " lies in more than two simplices (" +
                           std::to_string(facets[begin].simplex) + ", " +
                           std::to_string(facets[begin + 1].simplex) + ", " + std::to_string(s) +
                           (end - begin > 3 ? ", ..." : "") + ")");
    }
    if (end - begin == 2) {
      // Two simplices on one facet must lie on opposite sides of it. Both are positively
      // oriented; replacing the omitted vertex of one by the omitted vertex of the other
      // gives a simplex whose orientation is negative iff they are on opposite sides.
      const FacetRecord& f = facets[begin];
      const FacetRecord& g = facets[begin + 1];
      const int apex = mesh.simplex(g.simplex)[g.omitted];
      bool same_side = false;
      with_dimension(dim, [&](auto d) {
        constexpr int Dim = decltype(d)::value;
        SimplexPoints<Dim, double> p = simplex_points<Dim>(mesh, f.simplex);
        const auto x = mesh.point(apex);
        for (int j = 0; j < Dim; ++j) p[f.omitted][j] = x[j];
        same_side = orientation_sign<Dim>(p) >= 0;
      });
      if (same_side) {
        throw InputError(mesh.file(), mesh.simplex_line(g.simplex),
                         "non-conforming: simplices " + std::to_string(f.simplex) + " and " +
                             std::to_string(g.simplex) + " overlap across a shared facet");
      }
      across[static_cast<std::size_t>(f.simplex) * (dim + 1) + f.omitted] = g.simplex;
      across[static_cast<std::size_t>(g.simplex) * (dim + 1) + g.omitted] = f.simplex;
    }
    begin = end;
  }
  return across;
}

void check_manifold_stars(const SpaceMesh& mesh, const std::vector<int>& across) {
  const int dim = mesh.dimension();
  std::vector<int> seen(mesh.simplex_count(), -1);  // the vertex whose walk reached it
  std::vector<int> todo;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const auto elements = mesh.star(v);
    if (elements.size() <= 1) continue;
    std::size_t reached = 1;
    seen[elements[0]] = v;
    todo.assign(1, elements[0]);
    while (!todo.empty()) {
      const int s = todo.back();
      todo.pop_back();
      const int own = mesh.local_index(s, v);
      for (int i = 0; i <= dim; ++i) {
        if (i == own) continue;  // the facet opposite v does not contain it
        const int t = across[static_cast<std::size_t>(s) * (dim + 1) + i];
        if (t >= 0 && seen[t] != v) {
          seen[t] = v;
          ++reached;
          todo.push_back(t);
        }
      }
    }
    if (reached != elements.size()) {
      throw InputError(mesh.file(), mesh.vertex_line(v),
                       "non-manifold: the simplices around vertex " + std::to_string(v) +
                           " are not connected through facets");
    }
  }
}

void check_embedding(const SpaceMesh& mesh, const std::vector<int>& across) {
  // In 1D the codimension-2 faces are empty: conforming facets already give every interior
  // vertex two segments on opposite sides.
  if (mesh.dimension() == 2) check_winding_2d(mesh);
  if (mesh.dimension() == 3) check_winding_3d(mesh, across);
  with_dimension(mesh.dimension(), [&](auto d) { check_overlaps<decltype(d)::value>(mesh); });
}

void check_acute(const SpaceMesh& mesh) {
  if (mesh.dimension() == 1) return;
  std::vector<int> bad;
  with_dimension(mesh.dimension(), [&](auto d) {
    constexpr int Dim = decltype(d)::value;
    for (int s = 0; s < mesh.simplex_count(); ++s) {
      if (!is_acute<Dim>(simplex_points<Dim>(mesh, s))) bad.push_back(s);
    }
  });
  if (bad.empty()) return;
  constexpr std::size_t kExamples = 5;
  std::vector<NonAcuteError::Simplex> examples;
  for (std::size_t i = 0; i < std::min(bad.size(), kExamples); ++i) {
    examples.push_back(
        {bad[i], mesh.simplex_line(bad[i]), largest_dihedral_angle_degrees(mesh, bad[i])});
  }
  throw NonAcuteError(mesh.file(), bad.size(), std::move(examples));
}

}  // namespace tents::mesh_validation
