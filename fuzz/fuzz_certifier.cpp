// Differential target for the certifier on tiny 1D x TIME meshes (up to 6 triangles on up to
// 7 points with small integer, dyadic or third coordinates, so that shared faces, welds,
// degenerate and vertical faces are common). The reference below is deliberately naive:
// faces by comparing every pair of simplices, causality from the explicit slope of each
// edge, sides from the explicit line through it, groups by repeated merging, cycles and
// levels by depth-first search. Every count the certifier reports must match; welded points
// whose cones differ must be an InputError.
#include <algorithm>
#include <functional>
#include <set>
#include <vector>

#include "check.hpp"
#include "fuzz_input.hpp"
#include "tents/number/error.hpp"
#include "tents/verify/certify.hpp"

namespace {

using namespace tents;
using tents::fuzz::require;

struct Point {
  Rational x, t;
};
struct ConeQ {
  Rational speed{1}, slope{1}, metric{1};  // speed^2 m g^2 <= slope^2
};

Rational fuzz_coordinate(fuzz::FuzzInput& in, int kind) {
  const int k = in.range(-3, 3);
  if (kind == 0) return Rational(k);
  if (kind == 1) return Rational(k, 4);
  return Rational(k, 3);  // not a double: the certifier's rational path
}

Rational fuzz_positive(fuzz::FuzzInput& in) {
  static const Rational kValues[] = {Rational(1),    Rational(1, 2), Rational(2),    Rational(1, 3),
                                     Rational(3, 2), Rational(3),    Rational(1, 4), Rational(4)};
  return kValues[in.byte() % 8];
}

Rational rounded(const Rational& x, bool as_double) {
  return as_double ? to_rational(nearest_double(x)) : x;
}

int sign_of(const Rational& x) {
  return x > 0 ? 1 : x < 0 ? -1 : 0;
}

struct Reference {
  long zero_volume = 0, nonconforming = 0, interior = 0, boundary = 0, causal = 0, noncausal = 0,
       k = 0, groups = 0, levels = 0;
  bool acyclic = true;
  Rational total_volume{0};
};

Reference reference(const std::vector<Point>& p, const std::vector<std::array<int, 3>>& simplices,
                    const std::vector<ConeQ>& cone) {
  Reference out;
  const int ns = static_cast<int>(simplices.size());
  for (const auto& s : simplices) {
    const Rational det = (p[s[1]].x - p[s[0]].x) * (p[s[2]].t - p[s[0]].t) -
                         (p[s[2]].x - p[s[0]].x) * (p[s[1]].t - p[s[0]].t);
    if (det == 0) ++out.zero_volume;
    out.total_volume += (det < 0 ? Rational(-det) : det) / 2;
  }
  // Every edge of every simplex with three distinct ids, with its opposite vertex.
  struct Edge {
    int a, b, simplex, opposite;
  };
  std::vector<Edge> edges;
  for (int s = 0; s < ns; ++s) {
    const auto& v = simplices[s];
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;
    for (int skip = 0; skip < 3; ++skip) {
      const int a = v[(skip + 1) % 3], b = v[(skip + 2) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), s, v[skip]});
    }
  }
  std::vector<int> label(ns);
  for (int s = 0; s < ns; ++s) label[s] = s;
  std::vector<std::pair<int, int>> causal_links;  // (simplex below, simplex above)
  std::vector<std::pair<int, int>> coupled;
  std::vector<bool> counted(edges.size(), false);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (counted[e]) continue;
    std::vector<std::size_t> same;
    for (std::size_t f = 0; f < edges.size(); ++f) {
      if (edges[f].a == edges[e].a && edges[f].b == edges[e].b) same.push_back(f);
    }
    for (const std::size_t f : same) counted[f] = true;
    if (same.size() == 1) ++out.boundary;
    if (same.size() > 2) ++out.nonconforming;
    if (same.size() != 2) continue;
    ++out.interior;
    const Point &u = p[edges[e].a], &w = p[edges[e].b];
    const Edge& e0 = edges[same[0]];
    const Edge& e1 = edges[same[1]];
    // Sides of the opposite vertices: left/right of a vertical edge, else below/above.
    std::array<int, 2> side{};
    const std::array<int, 2> opposite = {e0.opposite, e1.opposite};
    const bool vertical = u.x == w.x;
    const Rational g = vertical ? Rational(0) : (w.t - u.t) / (w.x - u.x);
    for (int i = 0; i < 2; ++i) {
      const Point& q = p[opposite[i]];
      if (vertical && u.t == w.t) {
        side[i] = 0;  // the edge is a point: no line
      } else if (vertical) {
        side[i] = sign_of(q.x - u.x);
      } else {
        side[i] = sign_of(q.t - (u.t + g * (q.x - u.x)));
      }
    }
    const bool conforming = side[0] * side[1] < 0;
    if (!conforming) ++out.nonconforming;
    bool causal = !vertical;
    for (const int end : {edges[e].a, edges[e].b}) {
      const ConeQ& c = cone[end];
      if (causal && c.speed * c.speed * c.metric * g * g > c.slope * c.slope) causal = false;
    }
    ++(causal ? out.causal : out.noncausal);
    if (!causal) coupled.push_back({e0.simplex, e1.simplex});
    if (causal && conforming) {
      causal_links.push_back(side[0] < 0 ? std::make_pair(e0.simplex, e1.simplex)
                                         : std::make_pair(e1.simplex, e0.simplex));
    }
  }
  // Groups: merge labels until nothing changes.
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& [s1, s2] : coupled) {
      const int low = std::min(label[s1], label[s2]), high = std::max(label[s1], label[s2]);
      if (low == high) continue;
      for (int& l : label) {
        if (l == high) l = low;
      }
      changed = true;
    }
  }
  std::set<int> distinct(label.begin(), label.end());
  out.groups = static_cast<long>(distinct.size());
  for (const int g : distinct)
    out.k = std::max(out.k, static_cast<long>(std::count(label.begin(), label.end(), g)));
  // Group graph: DFS for cycles; longest path (in vertices) when acyclic.
  std::set<std::pair<int, int>> graph;
  for (const auto& [below, above] : causal_links) {
    if (label[below] != label[above]) graph.insert({label[below], label[above]});
  }
  std::vector<int> state(ns, 0);  // 0 new, 1 on the stack, 2 done
  std::vector<long> depth(ns, 1);
  std::function<void(int)> visit = [&](int g) {
    state[g] = 1;
    for (const auto& [from, to] : graph) {
      if (from != g) continue;
      if (state[to] == 1) out.acyclic = false;
      if (state[to] == 0) visit(to);
      depth[g] = std::max(depth[g], depth[to] + 1);
    }
    state[g] = 2;
  };
  for (const int g : distinct) {
    if (state[g] == 0) visit(g);
  }
  for (const int g : distinct) out.levels = std::max(out.levels, depth[g]);
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::FuzzInput in(data, size);
  const int kind = in.byte() % 3;
  const int nv = in.range(3, 7);
  const int ns = in.range(1, 6);
  const int cone_mode = in.byte() % 3;  // 0 one cone in the options, 1 slopes, 2 slopes+metrics
  verify::CertifyOptions options;
  options.weld = in.flag();
  options.numbers_as_doubles = in.flag();

  SpaceTimeMeshData mesh;
  mesh.file = "fuzz";
  mesh.space_dimension = 1;
  std::vector<Point> points;
  for (int v = 0; v < nv; ++v) {
    const Rational x = fuzz_coordinate(in, kind);
    const Rational t = fuzz_coordinate(in, kind);
    mesh.coordinates.insert(mesh.coordinates.end(), {x, t});
    points.push_back(
        {rounded(x, options.numbers_as_doubles), rounded(t, options.numbers_as_doubles)});
  }
  mesh.vertex_lines.assign(nv, 0);
  std::vector<std::array<int, 3>> simplices;
  for (int s = 0; s < ns; ++s) {
    std::array<int, 3> ids{};
    for (int& id : ids) id = in.byte() % nv;
    simplices.push_back(ids);
    mesh.simplices.insert(mesh.simplices.end(), ids.begin(), ids.end());
  }
  mesh.simplex_lines.assign(ns, 0);

  std::vector<ConeQ> cones(nv);
  if (cone_mode == 0) {
    verify::ExactCone c;
    c.speed = fuzz_positive(in);
    c.slope = fuzz_positive(in);
    options.cones.push_back(c);
    for (ConeQ& q : cones) q = {c.speed, c.slope, Rational(1)};
  } else {
    mesh.slopes.emplace();
    if (cone_mode == 2) mesh.metrics.emplace();
    for (int v = 0; v < nv; ++v) {
      cones[v].slope = fuzz_positive(in);
      mesh.slopes->push_back(cones[v].slope);
      if (cone_mode == 2) {
        cones[v].metric = fuzz_positive(in);
        mesh.metrics->push_back(cones[v].metric);
      }
    }
  }
  if (options.numbers_as_doubles) {
    for (ConeQ& q : cones) {
      q = {rounded(q.speed, true), rounded(q.slope, true), rounded(q.metric, true)};
    }
  }
  // Welded points with different cones are bad input: the verdict must not depend on which
  // copy comes first.
  bool cone_conflict = false;
  if (options.weld) {  // every vertex becomes the smallest id with the same coordinates
    std::vector<int> rep(nv);
    for (int v = 0; v < nv; ++v) {
      rep[v] = v;
      for (int u = 0; u < v; ++u) {
        if (points[u].x == points[v].x && points[u].t == points[v].t) {
          rep[v] = u;
          break;
        }
      }
      const ConeQ& a = cones[rep[v]];
      const ConeQ& b = cones[v];
      if (a.speed != b.speed || a.slope != b.slope || a.metric != b.metric) cone_conflict = true;
    }
    for (auto& s : simplices) {
      for (int& id : s) id = rep[id];
    }
  }
  if (cone_conflict) {
    try {
      (void)verify::certify(mesh, options);
    } catch (const InputError&) {
      return 0;
    }
    fuzz::finding("certify: welded points with different cones are not an InputError");
  }

  const verify::Certificate c = verify::certify(mesh, options);
  const Reference r = reference(points, simplices, cones);
  require(c.zero_volume == r.zero_volume, "certify: zero-volume count differs");
  // Cracks (overlapping boundary faces) are non-conforming too; the reference counts faces.
  require(c.nonconforming_faces - c.cracked_faces == r.nonconforming,
          "certify: non-conforming count differs");
  require(c.interior_faces == r.interior && c.boundary_faces == r.boundary,
          "certify: interior/boundary face counts differ");
  require(c.causal_faces == r.causal, "certify: causal count differs");
  require(c.noncausal_faces == r.noncausal, "certify: non-causal count differs");
  require(c.groups == r.groups, "certify: group count differs");
  require(c.k == r.k, "certify: k differs");
  require(c.acyclic == r.acyclic, "certify: acyclic differs");
  require(!r.acyclic || c.levels == r.levels, "certify: levels differ");
  require(c.total_volume == r.total_volume, "certify: total volume differs");
  return 0;
}
