#include "space_mesh_validation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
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
// Overlap: pairs of simplices whose bounding boxes overlap (with positive measure), found in
// a tree of boxes (median splits along the longest side, a few simplices per leaf) walked
// against itself, so that well-shaped meshes cost about n log n whether uniform or graded.
// The tree only finds candidates, with exact comparisons of doubles; every candidate is
// decided by the exact overlap test.
//
// Pairs sharing a vertex off the boundary need no test. In 2D that vertex is an interior
// codimension-2 face, the triangles around it wind once (checked first), so they lie in
// disjoint wedges. In 3D the tetrahedra around it are cones over its link, a closed surface
// (every facet at it is in two tetrahedra, every edge at it is interior and winds once); the
// radial projection of the link onto a sphere around the vertex is then a local
// homeomorphism of a connected closed surface (the star is connected), hence a covering of
// the sphere, hence one-to-one: the cones are disjoint. A node of the tree records the
// interior vertices all its simplices share, so that a fan around one vertex costs k log k
// and not k^2 box tests.

template <int Dim>
struct Box {
  std::array<double, Dim> lo, hi;
  // Overlapping with positive measure (touching boxes hold no overlapping interiors).
  bool overlaps(const Box& o) const {
    for (int k = 0; k < Dim; ++k) {
      if (!(lo[k] < o.hi[k] && o.lo[k] < hi[k])) return false;
    }
    return true;
  }
  void add(const Box& o) {
    for (int k = 0; k < Dim; ++k) {
      lo[k] = std::min(lo[k], o.lo[k]);
      hi[k] = std::max(hi[k], o.hi[k]);
    }
  }
};

// Up to Dim + 1 vertex ids, ascending, padded with kNone.
template <int Dim>
struct Hubs {
  static constexpr int kNone = std::numeric_limits<int>::max();
  std::array<int, Dim + 1> ids;
  bool empty() const { return ids[0] == kNone; }
  Hubs common(const Hubs& o) const {
    Hubs out;
    out.ids.fill(kNone);
    for (int i = 0, j = 0, n = 0; i <= Dim && j <= Dim && ids[i] != kNone;) {
      if (ids[i] == o.ids[j]) {
        out.ids[n++] = ids[i++];
        ++j;
      } else if (ids[i] < o.ids[j]) {
        ++i;
      } else {
        ++j;
      }
    }
    return out;
  }
  bool meets(const Hubs& o) const { return !common(o).empty(); }
};

template <int Dim>
class BoxTree {
 public:
  // hubs[s]: the vertices of simplex s off the boundary (a pair sharing one needs no test).
  BoxTree(std::vector<Box<Dim>> boxes, std::vector<Hubs<Dim>> hubs)
      : boxes_(std::move(boxes)), hubs_(std::move(hubs)) {
    order_.resize(boxes_.size());
    std::iota(order_.begin(), order_.end(), 0);
    nodes_.reserve(2 * boxes_.size() / kLeaf + 2);
    build(0, static_cast<int>(order_.size()));
  }
  const Box<Dim>& box(int s) const { return boxes_[s]; }

  // visit(i, j) once for every pair i != j whose boxes overlap and which share no hub.
  template <class Visit>
  void pairs(const Visit& visit) const {
    if (!nodes_.empty()) self(0, visit);
  }

 private:
  static constexpr int kLeaf = 4;
  struct Node {
    Box<Dim> box;
    Hubs<Dim> hubs;  // shared by every simplex of the node
    int begin, end;
    int left = -1, right = -1;
  };

  int build(int begin, int end) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.push_back({boxes_[order_[begin]], hubs_[order_[begin]], begin, end});
    Box<Dim> all = boxes_[order_[begin]];
    for (int i = begin + 1; i < end; ++i) all.add(boxes_[order_[i]]);
    nodes_[index].box = all;
    if (end - begin <= kLeaf) {
      Hubs<Dim> shared = hubs_[order_[begin]];
      for (int i = begin + 1; i < end; ++i) shared = shared.common(hubs_[order_[i]]);
      nodes_[index].hubs = shared;
      return index;
    }
    int axis = 0;  // the longest side, in halves so that no difference overflows
    for (int k = 1; k < Dim; ++k) {
      if (all.hi[k] * 0.5 - all.lo[k] * 0.5 > all.hi[axis] * 0.5 - all.lo[axis] * 0.5) axis = k;
    }
    const int middle = begin + (end - begin) / 2;
    const auto centre = [&](int s) { return boxes_[s].lo[axis] * 0.5 + boxes_[s].hi[axis] * 0.5; };
    std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                     [&](int a, int b) { return centre(a) < centre(b); });
    const int left = build(begin, middle);
    const int right = build(middle, end);
    nodes_[index].left = left;
    nodes_[index].right = right;
    nodes_[index].hubs = nodes_[left].hubs.common(nodes_[right].hubs);
    return index;
  }

  template <class Visit>
  void self(int n, const Visit& visit) const {
    const Node& node = nodes_[n];
    if (!node.hubs.empty()) return;
    if (node.left < 0) {
      for (int i = node.begin; i < node.end; ++i) {
        for (int j = i + 1; j < node.end; ++j) candidate(order_[i], order_[j], visit);
      }
      return;
    }
    self(node.left, visit);
    self(node.right, visit);
    across(node.left, node.right, visit);
  }

  template <class Visit>
  void across(int a, int b, const Visit& visit) const {
    const Node& x = nodes_[a];
    const Node& y = nodes_[b];
    if (!x.box.overlaps(y.box) || x.hubs.meets(y.hubs)) return;
    if (x.left < 0 && y.left < 0) {
      for (int i = x.begin; i < x.end; ++i) {
        for (int j = y.begin; j < y.end; ++j) candidate(order_[i], order_[j], visit);
      }
      return;
    }
    // Split the larger side (by count): the depth of the walk stays that of the tree.
    if (y.left < 0 || (x.left >= 0 && x.end - x.begin >= y.end - y.begin)) {
      across(x.left, b, visit);
      across(x.right, b, visit);
    } else {
      across(a, y.left, visit);
      across(a, y.right, visit);
    }
  }

  template <class Visit>
  void candidate(int i, int j, const Visit& visit) const {
    if (boxes_[i].overlaps(boxes_[j]) && !hubs_[i].meets(hubs_[j])) visit(i, j);
  }

  std::vector<Box<Dim>> boxes_;
  std::vector<Hubs<Dim>> hubs_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

template <int Dim>
void check_overlaps(const SpaceMesh& mesh) {
  const int n = mesh.simplex_count();
  std::vector<Box<Dim>> boxes(n);
  std::vector<Hubs<Dim>> hubs(n);
  for (int s = 0; s < n; ++s) {
    const auto ids = mesh.simplex(s);
    hubs[s].ids.fill(Hubs<Dim>::kNone);
    for (int i = 0, h = 0; i <= Dim; ++i) {
      if (!mesh.on_boundary(ids[i])) hubs[s].ids[h++] = ids[i];
    }
    std::sort(hubs[s].ids.begin(), hubs[s].ids.end());
    for (int k = 0; k < Dim; ++k) boxes[s].lo[k] = boxes[s].hi[k] = mesh.point(ids[0])[k];
    for (int i = 1; i <= Dim; ++i) {
      for (int k = 0; k < Dim; ++k) {
        boxes[s].lo[k] = std::min(boxes[s].lo[k], mesh.point(ids[i])[k]);
        boxes[s].hi[k] = std::max(boxes[s].hi[k], mesh.point(ids[i])[k]);
      }
    }
  }
  const BoxTree<Dim> tree(std::move(boxes), std::move(hubs));
  // The first overlapping pair in simplex order, so that the message does not depend on
  // the tree's shape.
  int first = -1, second = -1;
  tree.pairs([&](int i, int j) {
    const int a = std::min(i, j), b = std::max(i, j);
    if (first >= 0 && (b > second || (b == second && a > first))) return;
    // A shared facet: the facet check put them on opposite sides of it.
    int shared = 0;
    for (const int x : mesh.simplex(a)) {
      for (const int y : mesh.simplex(b)) shared += x == y ? 1 : 0;
    }
    if (shared == Dim) return;
    if (simplex_interiors_overlap<Dim, double>(simplex_points<Dim>(mesh, a),
                                               simplex_points<Dim>(mesh, b))) {
      first = a;
      second = b;
    }
  });
  if (first >= 0) {
    not_embedded(mesh, mesh.simplex_line(second),
                 simplex_noun(Dim, true) + " " + simplex_with_line(mesh, first) + " and " +
                     simplex_with_line(mesh, second) + " overlap without sharing " +
                     (Dim == 2 ? "an " : "a ") + facet_noun(Dim));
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
