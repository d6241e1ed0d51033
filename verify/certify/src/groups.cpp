// Decision 4: groups are the classes of simplices joined across non-causal interior faces
// (they must be solved together); k is the largest group (Lemma 3, k-satisfaction).
// Union-find with union by size and path halving.

#include <algorithm>
#include <numeric>

#include "huge_pages.hpp"
#include "internal.hpp"

namespace tents::verify::detail {

std::vector<long> group_simplices(long simplex_count, const FaceTable& table,
                                  const std::vector<FaceDecision>& decisions, Certificate& out) {
  std::vector<long> parent, size;
  assign_huge(parent, static_cast<std::size_t>(simplex_count), 0L);
  assign_huge(size, parent.size(), 1L);
  std::iota(parent.begin(), parent.end(), 0L);
  const auto find = [&](long x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t f = 0; f < table.interior.size(); ++f) {
    if (decisions[f].causal) continue;
    long a = find(table.interior[f].simplex[0]), b = find(table.interior[f].simplex[1]);
    if (a == b) continue;
    if (size[a] < size[b]) std::swap(a, b);
    parent[b] = a;
    size[a] += size[b];
  }
  out.groups = 0;
  out.k = 0;
  for (long s = 0; s < simplex_count; ++s) {
    if (find(s) != s) continue;
    ++out.groups;
    out.k = std::max(out.k, size[s]);
  }
  for (long s = 0; s < simplex_count; ++s) parent[s] = find(s);
  return parent;
}

}  // namespace tents::verify::detail
