// Decision 5: the group graph. Across every conforming causal face between two groups an
// edge runs from the group below the face to the group above it (the one that must be
// solved later). Kahn's algorithm orders it; the level of a group is the longest path that
// ends in it, and levels = the longest path + 1. If Kahn stops early, a cycle is found by
// walking backwards through the unordered groups (each still has an unordered predecessor)
// until a group repeats, and the faces on that cycle are reported.

#include <algorithm>

#include "huge_pages.hpp"
#include "internal.hpp"
#include "parallel.hpp"

namespace tents::verify::detail {

void order_groups(std::vector<long> root, const FaceTable& table,
                  const std::vector<FaceDecision>& decisions, const CertifyOptions& options,
                  Certificate& out) {
  const long simplices = static_cast<long>(root.size());
  // Dense group ids in order of their smallest simplex.
  // (ints: there are at most as many groups as simplices, whose ids are ints.)
  std::vector<int> group;
  assign_huge(group, root.size(), 0);
  std::vector<long> smallest, size;
  {
    std::vector<int> dense;
    assign_huge(dense, root.size(), -1);
    for (long s = 0; s < simplices; ++s) {
      if (dense[root[s]] < 0) {
        dense[root[s]] = static_cast<int>(smallest.size());
        smallest.push_back(s);
        size.push_back(0);
      }
      group[s] = dense[root[s]];
      ++size[group[s]];
    }
  }
  root = std::vector<long>();  // freed before the edges, the largest array here
  const long groups = static_cast<long>(smallest.size());

  // Counted first, so that the edges take their exact size (the largest array here).
  const auto crossing = [&](std::size_t f, int& from, int& to) {
    const FaceDecision& d = decisions[f];
    if (!d.causal || d.below < 0) return false;
    from = group[table.interior[f].simplex[d.below]];
    to = group[table.interior[f].simplex[1 - d.below]];
    return from != to;
  };
  // Counted per block of faces first, so that the edges take their exact size (the largest
  // array here) and each block fills its own range; sorted, the order is the schedule's
  // whatever it was.
  constexpr std::size_t kBlock = 1 << 16;
  std::vector<std::size_t> offset((decisions.size() + kBlock - 1) / kBlock + 1, 0);
  parallel_blocks(decisions.size(), kBlock, [&](std::size_t b, std::size_t begin, std::size_t end) {
    int from = 0, to = 0;
    std::size_t n = 0;
    for (std::size_t f = begin; f < end; ++f) n += crossing(f, from, to) ? 1 : 0;
    offset[b + 1] = n;
  });
  for (std::size_t b = 1; b < offset.size(); ++b) offset[b] += offset[b - 1];
  std::vector<GroupEdge> edges;
  assign_huge(edges, offset.back(), GroupEdge{});
  parallel_blocks(decisions.size(), kBlock, [&](std::size_t b, std::size_t begin, std::size_t end) {
    int from = 0, to = 0;
    std::size_t at = offset[b];
    for (std::size_t f = begin; f < end; ++f) {
      if (crossing(f, from, to)) edges[at++] = {from, to};
    }
  });
  offset = std::vector<std::size_t>();
  parallel_sort(edges.begin(), edges.end(), [](const GroupEdge& a, const GroupEdge& b) {
    return a.from != b.from ? a.from < b.from : a.to < b.to;
  });
  edges.erase(std::unique(edges.begin(), edges.end(),
                          [](const GroupEdge& a, const GroupEdge& b) {
                            return a.from == b.from && a.to == b.to;
                          }),
              edges.end());

  // Out-edges of g are edges[first[g] .. first[g + 1]) (sorted by `from`).
  std::vector<long> first(groups + 1, 0), indegree(groups, 0), level(groups, 0), ready;
  for (const GroupEdge& e : edges) {
    ++first[e.from + 1];
    ++indegree[e.to];
  }
  for (long g = 0; g < groups; ++g) first[g + 1] += first[g];
  for (long g = 0; g < groups; ++g) {
    if (indegree[g] == 0) ready.push_back(g);
  }
  std::vector<char> done(groups, 0);
  for (std::size_t i = 0; i < ready.size(); ++i) {
    const long g = ready[i];
    done[g] = 1;
    for (long e = first[g]; e < first[g + 1]; ++e) {
      const long to = edges[e].to;
      level[to] = std::max(level[to], level[g] + 1);
      if (--indegree[to] == 0) ready.push_back(to);
    }
  }
  out.acyclic = static_cast<long>(ready.size()) == groups;
  out.levels = 0;
  if (out.acyclic) {
    for (long g = 0; g < groups; ++g) out.levels = std::max(out.levels, level[g] + 1);
  } else {
    long u = 0;
    while (done[u]) ++u;
    // In-edges of g: into[in_first[g] .. in_first[g + 1]) (edge indices).
    std::vector<long> in_first(groups + 1, 0), into(edges.size());
    for (const GroupEdge& e : edges) ++in_first[e.to + 1];
    for (long g = 0; g < groups; ++g) in_first[g + 1] += in_first[g];
    std::vector<long> fill(in_first.begin(), in_first.end() - 1);
    for (std::size_t e = 0; e < edges.size(); ++e) into[fill[edges[e].to]++] = static_cast<long>(e);
    std::vector<long> seen_at(groups, -1), path;  // path[i]: the edge into the i-th group
    while (seen_at[u] < 0) {
      seen_at[u] = static_cast<long>(path.size());
      for (long i = in_first[u]; i < in_first[u + 1]; ++i) {
        if (!done[edges[into[i]].from]) {
          path.push_back(into[i]);
          u = edges[into[i]].from;
          break;
        }
      }
    }
    const std::vector<long> cycle(path.begin() + seen_at[u], path.end());
    for (auto it = cycle.rbegin(); it != cycle.rend() && it - cycle.rbegin() < options.max_reported;
         ++it) {
      const GroupEdge& e = edges[*it];
      // The witness: the first face that crosses from e.from to e.to (rare: cycles only).
      std::size_t witness = 0;
      int from = 0, to = 0;
      while (!crossing(witness, from, to) || from != e.from || to != e.to) ++witness;
      const SharedFace& face = table.interior[witness];
      const int below = decisions[witness].below == 1 ? 1 : 0;  // 0 or 1 on a cycle edge
      std::vector<long> vertices;
      for (const int v : table.key(witness)) {
        if (v >= 0) vertices.push_back(v);
      }
      out.violations.push_back({"cycle", face.simplex[below], face.simplex[1 - below], vertices,
                                "the group of simplex " + std::to_string(face.simplex[below]) +
                                    " lies below that of simplex " +
                                    std::to_string(face.simplex[1 - below]) + " on a cycle of " +
                                    std::to_string(cycle.size()) + " groups"});
    }
  }

  // The edges are done with: freed before the per-simplex output, so that the two (the
  // largest arrays here) are never held at once.
  edges = std::vector<GroupEdge>();
  first = std::vector<long>();
  indegree = std::vector<long>();

  // Solve order: by level, then by smallest simplex; unordered groups (cycle) last. A
  // counting sort by level: the groups of one level keep their increasing ids.
  std::vector<long> renamed(groups);
  {
    long top = 0;
    for (long g = 0; g < groups; ++g) {
      if (done[g]) top = std::max(top, level[g] + 1);
    }
    std::vector<long> start(static_cast<std::size_t>(top) + 2, 0);  // slot top: unordered
    const auto slot = [&](long g) { return done[g] ? level[g] : top; };
    for (long g = 0; g < groups; ++g) ++start[slot(g) + 1];
    for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    for (long g = 0; g < groups; ++g) renamed[g] = start[slot(g)]++;
  }
  assign_huge(out.group_of, group.size(), 0);
  assign_huge(out.level_of, group.size(), 0);
  parallel_chunks(group.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t s = begin; s < end; ++s) {
      out.group_of[s] = static_cast<int>(renamed[group[s]]);
      out.level_of[s] = done[group[s]] ? static_cast<int>(level[group[s]]) : -1;
    }
  });
  out.largest_group = -1;
  for (long g = 0; g < groups; ++g) {
    if (size[g] == out.k && (out.largest_group < 0 || renamed[g] < out.largest_group)) {
      out.largest_group = renamed[g];
    }
  }
}

}  // namespace tents::verify::detail
