// Differential target for the certifier's coverage verdict (docs/certificate.md) against a
// reference that decides coverage another way: exact point location.
//
// The bytes describe a VALID slab, then 0..3 mutations:
//  - 1D x TIME: an interval domain with 2..5 vertices (sometimes with a gap: two components),
//    a flat or non-flat bottom, the region between bottom and top triangulated column by
//    column: ladders between the vertical lines (with 0..2 extra points on each), or fans
//    from a point inside a column (sometimes with a point on its bottom or top edge);
//  - 2D x TIME: one or two triangles, each layer of each prism split into 3 tetrahedra
//    (one or two layers);
//  - mutations: a vertex moved in space, in time or onto another vertex, a simplex deleted,
//    duplicated on fresh ids or added, an edge split in one simplex only (a hanging node) or
//    in all, an orientation flipped, two vertex ids swapped, a simplex reflected through one
//    of its facets, a domain simplex dropped or a domain vertex moved, the top, a bottom time
//    or V changed.
// The mesh is certified twice, with --domain (the domain as a space mesh) and with
// --domain-volume, weld on or off, under one wave-speed cone (1/1024, 1 or 1024).
//
// The reference counts, for sample points, the simplices whose interior contains them (exact
// orientation signs, written here; on a vertical line each sign is linear in t). Samples:
// a grid with large prime denominators, on no face of these small-denominator meshes, and in
// 1D also one point in every cell of the arrangement of all edges and of the region's
// boundary (a column between every two consecutive breakpoints: abscissae of vertices and of
// edge crossings; a sample between every two consecutive heights where edges cross it), so
// the count is known everywhere up to a null set. What must hold (R: the domain x [bottom,
// top]; checks 1-3: no zero volume, conforming, no crack):
//  - --domain, coverage_ok and checks 1-3: every sample inside R lies in exactly one
//    simplex, every sample outside R in none (the theorem);
//  - --domain-volume, coverage_ok and checks 1-3: on every vertical line the count is the
//    same at every height inside the slab and 0 outside it; in 1D its integral over x is V;
//  - CERTIFIED (coverage asked, no --k): no sample lies in two simplices;
//  - the unmutated slab (or one with only orientation flips and conforming edge splits):
//    the reference finds every point of R in one simplex (a check of the generator), and the
//    certifier says coverage_ok with checks 1-3 and winding, and CERTIFIED unless the group
//    graph has a cycle, in both modes (--domain-volume: flat bottoms only).
// TENTS_FUZZ_VERDICTS=1 on a replay prints one line per input: what the certifier said.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <utility>
#include <vector>

#include "check.hpp"
#include "fuzz_input.hpp"
#include "tents/number/error.hpp"
#include "tents/verify/certify.hpp"

namespace {

using namespace tents;
using tents::fuzz::require;

struct Frac {
  int num, den;
};

template <std::size_t K>
Rational pick(fuzz::FuzzInput& in, const Frac (&values)[K]) {
  const Frac f = values[in.byte() % K];
  return Rational(f.num, f.den);
}

constexpr Frac kStart[] = {{0, 1}, {-1, 1}, {-1, 2}, {1, 4}, {1, 3}, {2, 1}};
constexpr Frac kStep[] = {{1, 1}, {1, 2}, {1, 4}, {3, 4}, {1, 3}, {2, 3}, {3, 2}, {2, 1}};
constexpr Frac kOffset[] = {{0, 1}, {1, 2}, {-1, 2}, {1, 4}, {-1, 3}, {1, 1}};
constexpr Frac kT0[] = {{0, 1}, {-1, 2}, {1, 4}, {1, 1}, {-1, 3}};
constexpr Frac kHeight[] = {{1, 1}, {1, 2}, {3, 2}, {2, 1}, {1, 3}, {3, 4}};
constexpr Frac kLevel[] = {{1, 2}, {1, 4}, {3, 4}, {1, 3}, {2, 3}};
constexpr Frac kFraction[] = {{1, 2}, {1, 3}, {2, 3}, {1, 4}, {3, 4}};
constexpr Frac kDelta[] = {{1, 4},  {-1, 4}, {1, 2},  {-1, 2}, {1, 1},
                           {-1, 1}, {1, 3},  {-1, 3}, {1, 8},  {-1, 8}};
constexpr Frac kGrid[] = {{-1, 4}, {0, 1}, {1, 4}, {1, 2}, {3, 4}, {1, 1}, {5, 4}, {1, 3}};

int sign_of(const Rational& r) {
  return r > 0 ? 1 : r < 0 ? -1 : 0;
}

template <int K>
using Matrix = std::array<std::array<Rational, K>, K>;

template <int K>
Rational det(const Matrix<K>& m) {
  if constexpr (K == 1) {
    return m[0][0];
  } else if constexpr (K == 2) {
    return m[0][0] * m[1][1] - m[0][1] * m[1][0];
  } else {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }
}

// det(v_1 - v_0, ..., v_K - v_0) of K + 1 points in R^K.
template <int K>
Rational volume_form(const std::array<const std::array<Rational, K>*, K + 1>& v) {
  Matrix<K> m;
  for (int i = 0; i < K; ++i) {
    for (int j = 0; j < K; ++j) m[i][j] = (*v[i + 1])[j] - (*v[0])[j];
  }
  return det<K>(m);
}

// Cosmetic choices (vertex numbering, the order inside each simplex) from one seed byte.
struct Rng {
  std::uint32_t state;
  std::uint32_t next() {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return state;
  }
};

// ---------------------------------------------------------------------------------------------
// The case: what the certifier is given, and what the generator claims about it. D = N + 1
// coordinates per point, time last.

template <int D>
struct Case {
  static constexpr int N = D - 1;
  using Pt = std::array<Rational, D>;
  using Space = std::array<Rational, N>;
  using Simplex = std::array<int, D + 1>;

  std::vector<Space> domain_points;
  std::vector<std::array<int, N + 1>> domain_simplices;
  std::optional<std::vector<Rational>> times;  // the bottom at each domain vertex
  Rational t0, t1;                             // flat bottom (without times), top
  Rational volume;                             // --domain-volume V
  bool give_t0 = false, give_t1 = false;
  std::vector<Pt> points;
  std::vector<Simplex> simplices;
  bool valid = true;    // the generator's claim: a conforming mesh covering R exactly once
  bool covers = true;   // ... covering R exactly once (conforming or not)
  bool on_grid = true;  // no boundary face has a vertex over no domain vertex

  Rational bottom_at(std::size_t v) const { return times ? (*times)[v] : t0; }
  int add_point(const Pt& p) {
    points.push_back(p);
    return static_cast<int>(points.size()) - 1;
  }
  // The measure of the domain.
  Rational domain_measure() const {
    Rational total(0);
    for (const auto& s : domain_simplices) {
      std::array<const Space*, N + 1> v;
      for (int i = 0; i <= N; ++i) v[i] = &domain_points[s[i]];
      const Rational d = volume_form<N>(v);
      total += (d < 0 ? Rational(-d) : d) / (N == 1 ? 1 : 2);
    }
    return total;
  }
};

void build_slab(fuzz::FuzzInput& in, Case<2>& c) {
  const int m = in.range(2, 5);
  Rational x = pick(in, kStart);
  for (int i = 0; i < m; ++i) {
    if (i > 0) x += pick(in, kStep);
    c.domain_points.push_back({x});
  }
  // One interval sometimes left out: a domain of two components (or a shorter one).
  const int gap_choice = in.byte();
  const int gap = m >= 3 && gap_choice % 4 == 3 ? gap_choice / 4 % (m - 1) : -1;
  c.t0 = pick(in, kT0);
  c.t1 = c.t0 + pick(in, kHeight);
  if (in.byte() % 4 == 3) {
    c.times.emplace();
    for (int i = 0; i < m; ++i) c.times->push_back(c.t1 - pick(in, kHeight));
  }
  // The points on each vertical line x = x_i, bottom to top.
  std::vector<std::vector<int>> chain(m);
  for (int i = 0; i < m; ++i) {
    const Rational& xi = c.domain_points[i][0];
    const Rational b = c.bottom_at(i);
    const int extra = in.byte() % 8;
    const int count = extra < 5 ? 0 : extra < 7 ? 1 : 2;
    std::vector<Rational> levels;
    for (int k = 0; k < count; ++k) levels.push_back(b + (c.t1 - b) * pick(in, kLevel));
    std::sort(levels.begin(), levels.end());
    levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
    chain[i].push_back(c.add_point({xi, b}));
    for (const Rational& t : levels) chain[i].push_back(c.add_point({xi, t}));
    chain[i].push_back(c.add_point({xi, c.t1}));
  }
  for (int i = 0; i + 1 < m; ++i) {
    if (i == gap) continue;
    c.domain_simplices.push_back({i, i + 1});
    const std::vector<int>& left = chain[i];
    const std::vector<int>& right = chain[i + 1];
    const int mode = in.byte();
    if (mode % 4 != 3) {
      // A ladder: each triangle has an edge on one vertical line and a vertex on the other.
      const unsigned bits = in.byte();
      std::size_t a = 0, b = 0;
      int used = 0;
      while (a + 1 < left.size() || b + 1 < right.size()) {
        const bool up_left = a + 1 == left.size()    ? false
                             : b + 1 == right.size() ? true
                                                     : ((bits >> (used++ % 8)) & 1) != 0;
        if (up_left) {
          c.simplices.push_back({left[a], right[b], left[a + 1]});
          ++a;
        } else {
          c.simplices.push_back({left[a], right[b], right[b + 1]});
          ++b;
        }
      }
    } else {
      // A fan from a point inside the column (a convex polygon), sometimes with a point on
      // its bottom or top edge (valid, but then a face has a vertex over no domain vertex).
      const Rational &x0 = c.domain_points[i][0], &x1 = c.domain_points[i + 1][0];
      const Rational b0 = c.bottom_at(i), b1 = c.bottom_at(i + 1);
      const auto bottom = [&](const Rational& f) { return b0 + (b1 - b0) * f; };
      std::vector<int> polygon = {left[0]};
      if ((mode & 0x30) == 0x10) {
        const Rational f = pick(in, kFraction);
        polygon.push_back(c.add_point({x0 + (x1 - x0) * f, bottom(f)}));
        c.on_grid = false;
      }
      polygon.insert(polygon.end(), right.begin(), right.end());
      if ((mode & 0xc0) == 0x40) {
        const Rational f = pick(in, kFraction);
        polygon.push_back(c.add_point({x0 + (x1 - x0) * f, c.t1}));
        c.on_grid = false;
      }
      polygon.insert(polygon.end(), left.rbegin(), left.rend() - 1);
      const Rational f = pick(in, kFraction);
      const Rational g = pick(in, kFraction);
      const Rational bm = bottom(f);
      const int centre = c.add_point({x0 + (x1 - x0) * f, bm + (c.t1 - bm) * g});
      for (std::size_t k = 0; k < polygon.size(); ++k)
        c.simplices.push_back({centre, polygon[k], polygon[(k + 1) % polygon.size()]});
    }
  }
  c.volume = c.domain_measure();
}

void build_slab(fuzz::FuzzInput& in, Case<3>& c) {
  using Space = Case<3>::Space;
  const Space p0 = {pick(in, kStart), pick(in, kStart)};
  const Space p1 = {p0[0] + pick(in, kStep), p0[1] + pick(in, kOffset)};
  Space p2 = {p0[0] + pick(in, kOffset), p0[1] + pick(in, kStep)};
  const auto orient2 = [](const Space& a, const Space& b, const Space& q) {
    return sign_of((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]));
  };
  if (orient2(p0, p1, p2) == 0) p2[1] += 1;
  c.domain_points = {p0, p1, p2};
  c.domain_simplices.push_back({0, 1, 2});
  if (in.flag()) {  // a second triangle across the edge p1 p2
    const Space p3 = {p1[0] + p2[0] - p0[0] + pick(in, kOffset),
                      p1[1] + p2[1] - p0[1] + pick(in, kOffset)};
    if (orient2(p1, p2, p3) * orient2(p1, p2, p0) < 0) {
      c.domain_points.push_back(p3);
      c.domain_simplices.push_back({1, 2, 3});
    }
  }
  const int m = static_cast<int>(c.domain_points.size());
  c.t0 = pick(in, kT0);
  c.t1 = c.t0 + pick(in, kHeight);
  if (in.byte() % 4 == 3) {
    c.times.emplace();
    for (int i = 0; i < m; ++i) c.times->push_back(c.t1 - pick(in, kHeight));
  }
  const bool two_layers = in.byte() % 3 == 2;
  std::vector<std::vector<int>> chain(m);
  for (int i = 0; i < m; ++i) {
    const Space& p = c.domain_points[i];
    const Rational b = c.bottom_at(i);
    chain[i].push_back(c.add_point({p[0], p[1], b}));
    if (two_layers)
      chain[i].push_back(c.add_point({p[0], p[1], b + (c.t1 - b) * pick(in, kLevel)}));
    chain[i].push_back(c.add_point({p[0], p[1], c.t1}));
  }
  // Each layer of the prism over (a, b, c) in some order: {a0 b0 c0 c1}, {a0 b0 b1 c1},
  // {a0 a1 b1 c1}; every quadrilateral side is cut by the diagonal from the earlier vertex's
  // bottom to the later one's top. Neighbouring prisms agree when they order the two
  // vertices they share alike (the domain's numbering, unless the bytes permute it): else
  // the side between them is cut twice, a crack, though the region is still covered once.
  std::vector<std::array<int, 3>> orders;
  for (auto s : c.domain_simplices) {
    const int permutation = in.byte() % 8;
    if (permutation >= 2) std::rotate(s.begin(), s.begin() + permutation % 3, s.end());
    if (permutation >= 5) std::swap(s[0], s[1]);
    orders.push_back(s);
  }
  if (orders.size() == 2) {
    const auto rank = [](const std::array<int, 3>& o, int v) {
      return std::find(o.begin(), o.end(), v) - o.begin();
    };
    if ((rank(orders[0], 1) < rank(orders[0], 2)) != (rank(orders[1], 1) < rank(orders[1], 2)))
      c.valid = false;
  }
  for (const auto& s : orders) {
    for (std::size_t l = 0; l + 1 < chain[s[0]].size(); ++l) {
      const int a0 = chain[s[0]][l], b0 = chain[s[1]][l], c0 = chain[s[2]][l];
      const int a1 = chain[s[0]][l + 1], b1 = chain[s[1]][l + 1], c1 = chain[s[2]][l + 1];
      c.simplices.push_back({a0, b0, c0, c1});
      c.simplices.push_back({a0, b0, b1, c1});
      c.simplices.push_back({a0, a1, b1, c1});
    }
  }
  c.volume = c.domain_measure();
}

// Renumbers the vertices and reorders each simplex (orientation included): a valid slab stays
// valid, and the certifier may not depend on either.
template <int D>
void shuffle(Case<D>& c, Rng& rng) {
  const int n = static_cast<int>(c.points.size());
  std::vector<int> id(n);
  for (int v = 0; v < n; ++v) id[v] = v;
  for (int v = n - 1; v > 0; --v) std::swap(id[v], id[rng.next() % (v + 1)]);
  std::vector<typename Case<D>::Pt> points(n);
  for (int v = 0; v < n; ++v) points[id[v]] = c.points[v];
  c.points = std::move(points);
  for (auto& s : c.simplices) {
    for (int& v : s) v = id[v];
    std::rotate(s.begin(), s.begin() + rng.next() % (D + 1), s.end());
    if (rng.next() % 2 != 0) std::swap(s[0], s[1]);
  }
}

constexpr std::size_t kMaxPoints = 80, kMaxSimplices = 60;

// One mutation; clears `valid` unless it keeps the slab a valid cover.
template <int D>
void mutate(fuzz::FuzzInput& in, Case<D>& c) {
  constexpr int N = D - 1;
  using Pt = typename Case<D>::Pt;
  const int kind = in.byte() % 12;
  const int nv = static_cast<int>(c.points.size());
  const int ns = static_cast<int>(c.simplices.size());
  if (c.points.size() >= kMaxPoints || c.simplices.size() >= kMaxSimplices) return;
  const auto vertex = [&] { return static_cast<int>(in.byte() % nv); };
  const auto simplex = [&] { return static_cast<int>(in.byte() % ns); };
  switch (kind) {
    case 0: {  // a vertex moved in space
      const int v = vertex();
      c.points[v][in.byte() % N] += pick(in, kDelta);
      c.valid = c.covers = false;
      break;
    }
    case 1:  // ... in time
      c.points[vertex()][N] += pick(in, kDelta);
      c.valid = c.covers = false;
      break;
    case 2: {  // ... onto another vertex's position
      const int v = vertex();
      c.points[v] = c.points[vertex()];
      c.valid = c.covers = false;
      break;
    }
    case 3:  // a simplex deleted
      if (ns > 0) c.simplices.erase(c.simplices.begin() + simplex());
      c.valid = c.covers = false;
      break;
    case 4: {  // a simplex duplicated on fresh vertex ids
      if (ns == 0) break;
      auto s = c.simplices[simplex()];
      for (int& v : s) v = c.add_point(c.points[v]);
      c.simplices.push_back(s);
      c.valid = c.covers = false;
      break;
    }
    case 5: {  // a random simplex, on existing vertices or new points in the bounding box
      Pt lo = c.points[0], hi = c.points[0];
      for (const Pt& p : c.points) {
        for (int j = 0; j < D; ++j) {
          lo[j] = std::min(lo[j], p[j]);
          hi[j] = std::max(hi[j], p[j]);
        }
      }
      typename Case<D>::Simplex s{};
      for (int& v : s) {
        const int choice = in.byte();
        if (choice % 2 == 0) {
          v = choice / 2 % nv;
        } else {
          Pt p;
          for (int j = 0; j < D; ++j) p[j] = lo[j] + (hi[j] - lo[j]) * pick(in, kGrid);
          v = c.add_point(p);
        }
      }
      c.simplices.push_back(s);
      c.valid = c.covers = false;
      break;
    }
    case 6: {  // an edge split: in one simplex only (a hanging node) or in all that hold it
      if (ns == 0) break;
      const int s = simplex();
      int i = in.byte() % (D + 1), j = in.byte() % D;
      if (j >= i) ++j;
      const Rational f = pick(in, kFraction);
      const bool all = in.flag();
      const int a = c.simplices[s][i], b = c.simplices[s][j];
      const Pt pa = c.points[a], pb = c.points[b];
      Pt mid;
      for (int k = 0; k < D; ++k) mid[k] = pa[k] + (pb[k] - pa[k]) * f;
      const int m = c.add_point(mid);
      bool others = false;
      for (int r = 0; r < ns; ++r) {
        auto& t = c.simplices[r];
        const auto ia = std::find(t.begin(), t.end(), a), ib = std::find(t.begin(), t.end(), b);
        if (ia == t.end() || ib == t.end() || a == b) continue;
        if (r != s) {
          others = true;
          if (!all) continue;
        }
        auto second = t;
        second[ib - t.begin()] = m;
        *ia = m;
        c.simplices.push_back(second);
      }
      bool vertical = true;
      for (int k = 0; k < N; ++k) vertical = vertical && pa[k] == pb[k];
      if (others && !all) c.valid = false;  // a hanging node: the same points covered
      // A midpoint over no domain vertex may lie on a boundary face (in 1D: unless the edge
      // has a neighbour, so it is interior).
      if (!vertical && !(D == 2 && others && all)) c.on_grid = false;
      break;
    }
    case 7:  // orientation flipped
      if (ns > 0) {
        auto& s = c.simplices[simplex()];
        std::swap(s[0], s[1]);
      }
      break;
    case 8: {  // two vertex ids swapped in every simplex
      const int u = vertex(), w = vertex();
      for (auto& s : c.simplices) {
        for (int& v : s) v = v == u ? w : v == w ? u : v;
      }
      if (u != w) c.valid = c.covers = false;
      break;
    }
    case 9: {  // a vertex of a simplex reflected through the centroid of its facet (fresh id)
      if (ns == 0) break;
      auto& s = c.simplices[simplex()];
      const int k = in.byte() % (D + 1);
      Pt p;
      for (int j = 0; j < D; ++j) {
        Rational sum(0);
        for (int i = 0; i <= D; ++i) {
          if (i != k) sum += c.points[s[i]][j];
        }
        p[j] = sum * 2 / D - c.points[s[k]][j];
      }
      s[k] = c.add_point(p);
      c.valid = c.covers = false;
      break;
    }
    case 10: {  // the domain changed: a simplex dropped, or a vertex moved
      const int what = in.byte();
      if (what % 2 == 0 && c.domain_simplices.size() > 1) {
        c.domain_simplices.erase(c.domain_simplices.begin() +
                                 (what / 2) % c.domain_simplices.size());
      } else {
        const std::size_t v = in.byte() % c.domain_points.size();
        c.domain_points[v][in.byte() % N] += pick(in, kDelta);
      }
      c.valid = c.covers = false;
      break;
    }
    default: {  // the slab changed: the top, a bottom time, or V
      const int what = in.byte() % 3;
      if (what == 0) {
        c.t1 += pick(in, kDelta);
        c.give_t1 = true;
      } else if (what == 1 && c.times) {
        (*c.times)[in.byte() % c.times->size()] += pick(in, kDelta);
      } else {
        c.volume += pick(in, kDelta);
      }
      c.valid = c.covers = false;
      break;
    }
  }
}

template <int D>
SpaceMeshData make_domain(const Case<D>& c, Rng& rng) {
  constexpr int N = D - 1;
  const int m = static_cast<int>(c.domain_points.size());
  std::vector<int> id(m);
  for (int i = 0; i < m; ++i) id[i] = i;
  for (int i = m - 1; i > 0; --i) std::swap(id[i], id[rng.next() % (i + 1)]);
  SpaceMeshData d;
  d.file = "domain.sm";
  d.dimension = N;
  d.coordinates.resize(static_cast<std::size_t>(m) * N);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < N; ++j) d.coordinates[id[i] * N + j] = c.domain_points[i][j];
  }
  if (c.times) {
    d.times.emplace(m);
    for (int i = 0; i < m; ++i) (*d.times)[id[i]] = (*c.times)[i];
  }
  for (int i = 0; i < m; ++i) d.vertex_lines.push_back(i + 1);
  for (std::size_t s = 0; s < c.domain_simplices.size(); ++s) {
    auto ids = c.domain_simplices[s];
    for (int& v : ids) v = id[v];
    std::rotate(ids.begin(), ids.begin() + rng.next() % (N + 1), ids.end());
    if (rng.next() % 2 != 0) std::swap(ids[0], ids[N]);
    d.simplices.insert(d.simplices.end(), ids.begin(), ids.end());
    d.simplex_lines.push_back(static_cast<long>(m + s) + 1);
  }
  return d;
}

template <int D>
SpaceTimeMeshData make_mesh(const Case<D>& c) {
  SpaceTimeMeshData mesh;
  mesh.file = "fuzz.stm";
  mesh.space_dimension = D - 1;
  for (std::size_t v = 0; v < c.points.size(); ++v) {
    mesh.coordinates.insert(mesh.coordinates.end(), c.points[v].begin(), c.points[v].end());
    mesh.vertex_lines.push_back(static_cast<long>(v) + 1);
  }
  for (std::size_t s = 0; s < c.simplices.size(); ++s) {
    mesh.simplices.insert(mesh.simplices.end(), c.simplices[s].begin(), c.simplices[s].end());
    mesh.simplex_lines.push_back(static_cast<long>(c.points.size() + s) + 1);
  }
  return mesh;
}

// ---------------------------------------------------------------------------------------------
// The reference: exact point location.

// An affine function of a point p in R^K: n . p + c.
template <int K>
struct Affine {
  std::array<Rational, K> n;
  Rational c;
};

// The volume form of K + 1 points with p in place of point k, as an affine function of p.
// The form is alternating: moving p to the end (K - k transpositions) leaves
// det(q_1 - q_0, ..., q_{K-1} - q_0, p - q_0) over the other points q in order, which is
// C . (p - q_0) with C the cofactors of its last row.
template <int K>
Affine<K> volume_form_at(const std::array<const std::array<Rational, K>*, K + 1>& v, int k) {
  std::array<const std::array<Rational, K>*, K> q;
  for (int i = 0, m = 0; i <= K; ++i) {
    if (i != k) q[m++] = v[i];
  }
  std::array<std::array<Rational, K>, K> rows;  // the first K - 1 are used
  for (int i = 0; i + 1 < K; ++i) {
    for (int j = 0; j < K; ++j) rows[i][j] = (*q[i + 1])[j] - (*q[0])[j];
  }
  Affine<K> f;
  if constexpr (K == 1) {
    f.n[0] = 1;
  } else if constexpr (K == 2) {
    f.n = {-rows[0][1], rows[0][0]};
  } else {
    f.n = {rows[0][1] * rows[1][2] - rows[0][2] * rows[1][1],
           rows[0][2] * rows[1][0] - rows[0][0] * rows[1][2],
           rows[0][0] * rows[1][1] - rows[0][1] * rows[1][0]};
  }
  if ((K - k) % 2 != 0) {
    for (Rational& x : f.n) x = -x;
  }
  f.c = 0;
  for (int j = 0; j < K; ++j) f.c -= f.n[j] * (*q[0])[j];
  return f;
}

// Point location, one vertical line {y} x R at a time. Every non-degenerate simplex keeps
// its orientation and, for each vertex k, the volume form with the point in place of vertex
// k (the sign of that barycentric coordinate), affine in the point; on the line it is
// A_k t + B_k. count(t): the number of simplices whose interior contains (y, t), nullopt
// when (y, t) lies on the boundary of a (non-degenerate) simplex.
template <int D>
class Locator {
 public:
  static constexpr int N = D - 1;
  using Pt = typename Case<D>::Pt;
  using Space = typename Case<D>::Space;

  explicit Locator(const Case<D>& c) {
    for (const auto& s : c.simplices) {
      std::array<const Pt*, D + 1> v;
      for (int i = 0; i <= D; ++i) v[i] = &c.points[s[i]];
      const int o = sign_of(volume_form<D>(v));
      if (o == 0) continue;  // a degenerate simplex has no interior
      Simplex simplex;
      simplex.orientation = o;
      for (int j = 0; j < N; ++j) {
        simplex.lo[j] = simplex.hi[j] = (*v[0])[j];
        for (int i = 1; i <= D; ++i) {
          simplex.lo[j] = std::min(simplex.lo[j], (*v[i])[j]);
          simplex.hi[j] = std::max(simplex.hi[j], (*v[i])[j]);
        }
      }
      for (int k = 0; k <= D; ++k) simplex.form[k] = volume_form_at<D>(v, k);
      simplices_.push_back(std::move(simplex));
      lines_.emplace_back();
    }
  }

  void column(const Space& y) {
    active_ = 0;
    for (const Simplex& s : simplices_) {
      bool reaches = true;
      for (int j = 0; j < N && reaches; ++j) reaches = !(y[j] < s.lo[j]) && !(s.hi[j] < y[j]);
      if (!reaches) continue;
      Line& line = lines_[active_++];
      line.orientation = s.orientation;
      for (int k = 0; k <= D; ++k) {
        line.a[k] = s.form[k].n[N];
        line.b[k] = s.form[k].c;
        for (int j = 0; j < N; ++j) {
          scratch_ = s.form[k].n[j];
          scratch_ *= y[j];
          line.b[k] += scratch_;
        }
      }
    }
  }

  std::optional<int> count(const Rational& t) {
    int inside = 0;
    for (std::size_t i = 0; i < active_; ++i) {
      const Line& s = lines_[i];
      bool all = true, against = false;
      for (int k = 0; k <= D; ++k) {
        scratch_ = s.a[k];
        scratch_ *= t;
        scratch_ += s.b[k];
        const int sign = sign_of(scratch_);
        all = all && sign == s.orientation;
        against = against || sign == -s.orientation;
      }
      if (all) {
        ++inside;
      } else if (!against) {
        return std::nullopt;
      }
    }
    return inside;
  }

 private:
  struct Simplex {
    int orientation;
    Space lo, hi;  // the space bounding box
    std::array<Affine<D>, D + 1> form;
  };
  struct Line {
    int orientation;
    std::array<Rational, D + 1> a, b;
  };
  std::vector<Simplex> simplices_;
  std::vector<Line> lines_;  // the first active_ are the simplices reaching the column
  std::size_t active_ = 0;
  Rational scratch_;
};

// Where a vertical line {y} x R meets the region R = domain x [bottom, top]: over the
// domain (strictly inside one of its simplices, at a known bottom), outside it, or over its
// boundary or a facet between two of its simplices (skipped).
template <int D>
class DomainLocator {
 public:
  static constexpr int N = D - 1;
  using Space = typename Case<D>::Space;

  DomainLocator(const Case<D>& c, const Rational& flat) {
    for (const auto& s : c.domain_simplices) {
      std::array<const Space*, N + 1> v;
      for (int i = 0; i <= N; ++i) v[i] = &c.domain_points[s[i]];
      Simplex simplex;
      simplex.whole = volume_form<N>(v);
      if (simplex.whole == 0) continue;
      for (int k = 0; k <= N; ++k) {
        simplex.lambda[k] = volume_form_at<N>(v, k);
        simplex.bottom[k] = c.times ? (*c.times)[s[k]] : flat;
      }
      simplices_.push_back(std::move(simplex));
    }
  }

  // 1 over the domain (and *bottom), -1 outside, 0 over its boundary or a facet.
  int locate(const Space& y, Rational* bottom) const {
    bool touched = false;
    for (const Simplex& s : simplices_) {
      std::array<Rational, N + 1> lambda;
      bool all = true, against = false;
      for (int k = 0; k <= N; ++k) {
        lambda[k] = s.lambda[k].c;
        for (int j = 0; j < N; ++j) lambda[k] += s.lambda[k].n[j] * y[j];
        lambda[k] /= s.whole;
        all = all && lambda[k] > 0;
        against = against || lambda[k] < 0;
      }
      if (!all) {
        touched = touched || !against;
        continue;
      }
      *bottom = 0;
      for (int k = 0; k <= N; ++k) *bottom += lambda[k] * s.bottom[k];
      return 1;
    }
    return touched ? 0 : -1;
  }

 private:
  struct Simplex {
    Rational whole;
    std::array<Affine<N>, N + 1> lambda;
    std::array<Rational, N + 1> bottom;
  };
  std::vector<Simplex> simplices_;
};

template <int D>
struct Column {
  Rational width;  // 1D arrangement columns: the x-interval it stands for; else 0
  bool arrangement;
  int domain;       // DomainLocator::locate
  Rational bottom;  // the region's bottom on it, when over the domain
};

struct Sample {
  Rational t;
  int count;
  int column;
};

template <int D>
struct Reference {
  std::vector<Sample> samples;
  std::vector<Column<D>> columns;

  // 1 inside R, -1 outside, 0 on its boundary (or over a domain facet).
  int locate_region(const Sample& s, const Rational& top) const {
    const Column<D>& col = columns[s.column];
    if (col.domain <= 0) return col.domain;
    if (s.t < col.bottom || top < s.t) return -1;
    return s.t == col.bottom || s.t == top ? 0 : 1;
  }
};

int locate_slab(const Rational& lo, const Rational& hi, const Rational& t) {
  return t < lo || hi < t ? -1 : t == lo || t == hi ? 0 : 1;
}

// A multiple of 1/p near v (p prime) that is not an integer.
Rational snap(const Rational& v, long prime) {
  const Rational scaled = v * prime;
  Integer k = numerator(scaled) / denominator(scaled);
  if (k % prime == 0) k += 1;
  return Rational(k) / prime;
}

constexpr long kPrimes[] = {1000003, 999983, 1000033};

// The bounding box of the domain and of the vertices simplices use, times included.
template <int D>
std::pair<typename Case<D>::Pt, typename Case<D>::Pt> bounding_box(const Case<D>& c,
                                                                   const Rational& t_lo,
                                                                   const Rational& t_hi) {
  constexpr int N = D - 1;
  typename Case<D>::Pt lo, hi;
  for (int j = 0; j < N; ++j) lo[j] = hi[j] = c.domain_points[0][j];
  lo[N] = t_lo;
  hi[N] = t_hi;
  for (std::size_t v = 0; v < c.domain_points.size(); ++v) {
    for (int j = 0; j < N; ++j) {
      lo[j] = std::min(lo[j], c.domain_points[v][j]);
      hi[j] = std::max(hi[j], c.domain_points[v][j]);
    }
    lo[N] = std::min(lo[N], c.bottom_at(v));
  }
  for (const auto& s : c.simplices) {
    for (const int v : s) {
      for (int j = 0; j < D; ++j) {
        lo[j] = std::min(lo[j], c.points[v][j]);
        hi[j] = std::max(hi[j], c.points[v][j]);
      }
    }
  }
  return {lo, hi};
}

template <int D>
int add_column(const DomainLocator<D>& domain, const typename Case<D>::Space& y,
               const Rational& width, bool arrangement, Reference<D>& out) {
  Column<D> col{width, arrangement, 0, Rational(0)};
  col.domain = domain.locate(y, &col.bottom);
  out.columns.push_back(std::move(col));
  return static_cast<int>(out.columns.size()) - 1;
}

// The grid: g columns per space axis, g_t heights, every coordinate a multiple of 1/p for a
// large prime p (one per axis), so no sample lies on a hyperplane through points with small
// denominators.
template <int D>
void sample_grid(Locator<D>& locator, const DomainLocator<D>& domain,
                 const typename Case<D>::Pt& lo, const typename Case<D>::Pt& hi, int g, int g_t,
                 Reference<D>& out) {
  constexpr int N = D - 1;
  std::vector<Rational> heights;
  const Rational ta = lo[N] - 1, tb = hi[N] + 1;
  for (int k = 0; k < g_t; ++k)
    heights.push_back(snap(ta + (tb - ta) * Rational(2 * k + 1, 2 * g_t), kPrimes[N]));
  std::array<int, N> index{};
  for (;;) {
    typename Case<D>::Space y;
    for (int j = 0; j < N; ++j) {
      const Rational a = lo[j] - Rational(1, 2), b = hi[j] + Rational(1, 2);
      y[j] = snap(a + (b - a) * Rational(2 * index[j] + 1, 2 * g), kPrimes[j]);
    }
    const int column = add_column(domain, y, Rational(0), false, out);
    locator.column(y);
    for (const Rational& t : heights) {
      if (const std::optional<int> count = locator.count(t))
        out.samples.push_back({t, *count, column});
    }
    int j = 0;
    while (j < N && ++index[j] == g) index[j++] = 0;
    if (j == N) break;
  }
}

// 1D: one sample in every cell of the arrangement of the simplices' edges, the region's
// bottom and top and the slab's lines t = lo and t = hi.
void sample_arrangement(const Case<2>& c, Locator<2>& locator, const DomainLocator<2>& domain,
                        const Rational& flat_bottom, const Rational& top, const Rational& slab_lo,
                        const Rational& slab_hi, const Case<2>::Pt& lo, const Case<2>::Pt& hi,
                        Reference<2>& out) {
  using Pt = Case<2>::Pt;
  struct Segment {
    Pt a, b;  // a[0] <= b[0]
  };
  const auto segment = [](const Pt& p, const Pt& q) {
    return p[0] < q[0] || (p[0] == q[0] && p[1] <= q[1]) ? Segment{p, q} : Segment{q, p};
  };
  const auto orient = [](const Pt& a, const Pt& b, const Pt& q) {
    return sign_of((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]));
  };
  std::vector<std::pair<int, int>> edge_ids;
  for (const auto& s : c.simplices) {
    for (int k = 0; k < 3; ++k) {
      const int u = s[k], w = s[(k + 1) % 3];
      edge_ids.push_back({std::min(u, w), std::max(u, w)});
    }
  }
  std::sort(edge_ids.begin(), edge_ids.end());
  edge_ids.erase(std::unique(edge_ids.begin(), edge_ids.end()), edge_ids.end());
  std::vector<Segment> segments;
  for (const auto& [u, w] : edge_ids) {
    if (c.points[u] != c.points[w]) segments.push_back(segment(c.points[u], c.points[w]));
  }
  std::vector<Rational> breaks;
  for (const auto& s : c.domain_simplices) {
    const Rational &x0 = c.domain_points[s[0]][0], &x1 = c.domain_points[s[1]][0];
    const Rational b0 = c.times ? (*c.times)[s[0]] : flat_bottom;
    const Rational b1 = c.times ? (*c.times)[s[1]] : flat_bottom;
    segments.push_back(segment({x0, b0}, {x1, b1}));
    segments.push_back(segment({x0, top}, {x1, top}));
    breaks.push_back(x0);
    breaks.push_back(x1);
  }
  const Rational xa = lo[0] - 1, xb = hi[0] + 1;
  segments.push_back({{xa, slab_lo}, {xb, slab_lo}});
  segments.push_back({{xa, slab_hi}, {xb, slab_hi}});
  for (const auto& s : c.simplices) {
    for (const int v : s) breaks.push_back(c.points[v][0]);
  }
  // Proper crossings (a touching endpoint is a breakpoint already, and so are the endpoints
  // of collinear overlapping segments).
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    const Rational& s_lo = std::min(s.a[1], s.b[1]);
    const Rational& s_hi = std::max(s.a[1], s.b[1]);
    for (std::size_t j = i + 1; j < segments.size(); ++j) {
      const Segment& r = segments[j];
      if (!(r.a[0] < s.b[0] && s.a[0] < r.b[0])) continue;
      if (std::max(r.a[1], r.b[1]) < s_lo || s_hi < std::min(r.a[1], r.b[1])) continue;
      if (orient(s.a, s.b, r.a) * orient(s.a, s.b, r.b) >= 0) continue;
      if (orient(r.a, r.b, s.a) * orient(r.a, r.b, s.b) >= 0) continue;
      // s.a + u (s.b - s.a) on the line through r.
      const Rational dsx = s.b[0] - s.a[0], dst = s.b[1] - s.a[1];
      const Rational drx = r.b[0] - r.a[0], drt = r.b[1] - r.a[1];
      const Rational u =
          ((r.a[0] - s.a[0]) * drt - (r.a[1] - s.a[1]) * drx) / (dsx * drt - dst * drx);
      breaks.push_back(s.a[0] + u * dsx);
    }
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  std::vector<Rational> heights;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const Case<2>::Space y = {(breaks[k] + breaks[k + 1]) / 2};
    const Rational& x = y[0];
    const int column = add_column(domain, y, breaks[k + 1] - breaks[k], true, out);
    heights.clear();
    for (const Segment& s : segments) {
      if (s.a[0] < x && x < s.b[0])
        heights.push_back(s.a[1] + (s.b[1] - s.a[1]) * (x - s.a[0]) / (s.b[0] - s.a[0]));
    }
    std::sort(heights.begin(), heights.end());
    heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
    locator.column(y);
    for (std::size_t h = 0; h + 1 < heights.size(); ++h) {
      const Rational t = (heights[h] + heights[h + 1]) / 2;
      const std::optional<int> count = locator.count(t);
      require(count.has_value(), "reference: an arrangement sample lies on a face");
      out.samples.push_back({t, *count, column});
    }
  }
}

// The slab's extent as the certifier takes it without --t0 / --t1: the extreme times of the
// vertices that simplices use.
template <int D>
std::pair<Rational, Rational> extreme_times(const Case<D>& c) {
  Rational lo, hi;
  bool first = true;
  for (const auto& s : c.simplices) {
    for (const int v : s) {
      const Rational& t = c.points[v][D - 1];
      if (first || t < lo) lo = t;
      if (first || hi < t) hi = t;
      first = false;
    }
  }
  return {lo, hi};
}

bool checks_1_to_3(const verify::Certificate& cert) {
  return cert.zero_volume == 0 && cert.nonconforming_faces == 0 && cert.cracked_faces == 0;
}

const char* verdict(const std::optional<verify::Certificate>& cert) {
  return !cert                      ? "input-error"
         : cert->certified          ? "CERTIFIED"
         : !cert->coverage_ok       ? "undecided"
         : !*cert->coverage_ok      ? "not-covered"
         : !checks_1_to_3(*cert)    ? "covered-nonconforming"
         : cert->winding_faces != 0 ? "covered-winding"
                                    : "covered-cyclic";
}

template <int D>
void run(fuzz::FuzzInput& in) {
  constexpr int N = D - 1;
  Case<D> c;
  build_slab(in, c);
  Rng rng{0x9e3779b9u ^ (in.byte() * 0x01000193u)};
  c.give_t0 = in.flag();
  c.give_t1 = in.flag();
  const bool weld = in.flag();
  const int cone = in.byte() % 3;
  shuffle(c, rng);
  const int mutations = in.byte() % 4;
  for (int k = 0; k < mutations; ++k) mutate(in, c);

  // --numbers double (sometimes): the certifier rounds every number of the mesh, the domain
  // and the slab to the nearest double (V is taken as given); the reference sees the
  // rounded case. A valid slab stays valid, except where a point on the bottom or top moves.
  const bool as_doubles = in.byte() % 8 == 7;
  Case<D> rounded = c;
  if (as_doubles) {
    const auto round = [](Rational& x) { x = to_rational(nearest_double(x)); };
    for (auto& p : rounded.points) std::for_each(p.begin(), p.end(), round);
    for (auto& p : rounded.domain_points) std::for_each(p.begin(), p.end(), round);
    if (rounded.times) std::for_each(rounded.times->begin(), rounded.times->end(), round);
    round(rounded.t0);
    round(rounded.t1);
    if (!rounded.on_grid) rounded.valid = rounded.covers = false;
    if (rounded.valid) c.volume = rounded.volume = rounded.domain_measure();
  }

  const SpaceTimeMeshData mesh = make_mesh(c);
  verify::CertifyOptions base;
  static const Rational kSpeeds[] = {Rational(1, 1024), Rational(1), Rational(1024)};
  base.cones = {verify::ExactCone::from_wave_speed(kSpeeds[cone])};
  base.weld = weld;
  base.numbers_as_doubles = as_doubles;

  // --domain: the bottom is the domain's times or the flat t0.
  verify::CertifyOptions with_domain = base;
  with_domain.domain = make_domain(c, rng);
  if (!c.times && c.give_t0) with_domain.t0 = c.t0;
  if (c.give_t1) with_domain.t1 = c.t1;
  // --domain-volume: the slab [t0, t1].
  verify::CertifyOptions with_volume = base;
  with_volume.domain_volume = c.volume;
  const auto lowest = [](const Case<D>& k) {
    return k.times ? *std::min_element(k.times->begin(), k.times->end()) : k.t0;
  };
  if (c.give_t0) with_volume.t0 = lowest(c);
  if (c.give_t1) with_volume.t1 = c.t1;

  // From here on the case is what the certifier decides about.
  c = std::move(rounded);
  const auto [lo, hi] = extreme_times(c);
  const Rational domain_bottom = !c.times && c.give_t0 ? c.t0 : lo;
  const Rational domain_top = c.give_t1 ? c.t1 : hi;
  const Rational slab_lo = c.give_t0 ? lowest(c) : lo, slab_hi = c.give_t1 ? c.t1 : hi;

  std::optional<verify::Certificate> by_domain, by_volume;
  try {
    by_domain = verify::certify(mesh, with_domain);
  } catch (const InputError&) {
  }
  try {
    by_volume = verify::certify(mesh, with_volume);
  } catch (const InputError&) {
  }

  Reference<D> ref;
  const auto [box_lo, box_hi] =
      bounding_box(c, std::min({slab_lo, domain_top, lo}), std::max({slab_hi, domain_top, hi}));
  Locator<D> locator(c);
  const DomainLocator<D> domain(c, domain_bottom);
  if constexpr (D == 2) {
    sample_arrangement(c, locator, domain, domain_bottom, domain_top, slab_lo, slab_hi, box_lo,
                       box_hi, ref);
    sample_grid(locator, domain, box_lo, box_hi, 7, 7, ref);
  } else {
    sample_grid(locator, domain, box_lo, box_hi, 6, 10, ref);
  }

  if (c.covers) {  // the generator's claim, checked by the reference: a target bug otherwise
    for (const Sample& s : ref.samples) {
      const int where = ref.locate_region(s, domain_top);
      if (where != 0) require(s.count == (where > 0 ? 1 : 0), "target: the slab is not valid");
    }
  }

  const bool nonempty = !c.simplices.empty();
  if (by_domain && nonempty) {
    const verify::Certificate& cert = *by_domain;
    require(cert.coverage == "domain" && cert.coverage_ok.has_value(),
            "certify --domain: coverage not decided");
    require(cert.t1 == domain_top, "certify --domain: top differs");
    require(c.times || cert.t0 == domain_bottom, "certify --domain: bottom differs");
    if (*cert.coverage_ok && checks_1_to_3(cert)) {
      for (const Sample& s : ref.samples) {
        const int where = ref.locate_region(s, domain_top);
        if (where == 0) continue;
        require(s.count == (where > 0 ? 1 : 0),
                where > 0 ? "certify --domain: coverage_ok, but a point of R is not covered once"
                          : "certify --domain: coverage_ok, but a point outside R is covered");
      }
    }
    if (cert.certified) {
      for (const Sample& s : ref.samples)
        require(s.count <= 1, "certify --domain: CERTIFIED, but a point lies in two simplices");
    }
  }
  if (c.valid && c.on_grid) {
    require(by_domain.has_value(), "certify --domain: a valid slab is rejected as input");
    const verify::Certificate& cert = *by_domain;
    require(cert.coverage_ok.value_or(false) && checks_1_to_3(cert) && cert.winding_faces == 0,
            "certify --domain: a valid slab is not covered");
    require(cert.certified == cert.acyclic, "certify --domain: a valid slab is not CERTIFIED");
  }

  if (by_volume && nonempty) {
    const verify::Certificate& cert = *by_volume;
    require(cert.coverage == "domain-volume" && cert.coverage_ok.has_value(),
            "certify --domain-volume: coverage not decided");
    require(cert.t0 == slab_lo && cert.t1 == slab_hi, "certify --domain-volume: slab differs");
    if (*cert.coverage_ok && checks_1_to_3(cert)) {
      // Per vertical line: one count at every height inside the slab, none outside.
      std::vector<std::optional<int>> inside(ref.columns.size());
      for (const Sample& s : ref.samples) {
        const int where = locate_slab(slab_lo, slab_hi, s.t);
        if (where < 0) {
          require(s.count == 0,
                  "certify --domain-volume: coverage_ok, but a point outside the slab is covered");
        } else if (where > 0) {
          std::optional<int>& seen = inside[s.column];
          if (!seen) seen = s.count;
          require(*seen == s.count,
                  "certify --domain-volume: coverage_ok, but the count changes along a vertical "
                  "line inside the slab");
        }
      }
      if constexpr (D == 2) {
        Rational integral(0);
        for (std::size_t k = 0; k < ref.columns.size(); ++k) {
          if (ref.columns[k].arrangement && inside[k])
            integral += ref.columns[k].width * *inside[k];
        }
        require(integral == c.volume,
                "certify --domain-volume: coverage_ok, but the count's integral is not V");
      }
    }
    if (cert.certified) {
      for (const Sample& s : ref.samples)
        require(s.count <= 1,
                "certify --domain-volume: CERTIFIED, but a point lies in two simplices");
    }
  }
  if (c.valid && !c.times) {
    require(by_volume.has_value(), "certify --domain-volume: a valid slab is rejected as input");
    const verify::Certificate& cert = *by_volume;
    require(cert.coverage_ok.value_or(false) && checks_1_to_3(cert) && cert.winding_faces == 0,
            "certify --domain-volume: a valid slab is not covered");
    require(cert.certified == cert.acyclic,
            "certify --domain-volume: a valid slab is not CERTIFIED");
  }

  if (std::getenv("TENTS_FUZZ_VERDICTS") != nullptr) {
    std::fprintf(
        stderr,
        "verdicts: dim %d mutations %d doubles %d valid %d on-grid %d flat %d domain %s volume "
        "%s samples %zu\n",
        N, mutations, as_doubles ? 1 : 0, c.valid ? 1 : 0, c.on_grid ? 1 : 0, c.times ? 0 : 1,
        verdict(by_domain), verdict(by_volume), ref.samples.size());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::FuzzInput in(data, size);
  if (in.byte() % 4 == 3) {
    run<3>(in);  // 2D x TIME
  } else {
    run<2>(in);  // 1D x TIME
  }
  return 0;
}
