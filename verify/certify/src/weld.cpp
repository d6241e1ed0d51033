// Welding: a soup of simplices (ngstents' VTK files repeat every point per tent) becomes a
// mesh by merging vertices whose coordinate tuples are exactly equal.

#include <algorithm>
#include <numeric>

#include "internal.hpp"

namespace tents::verify::detail {

// Every vertex is mapped to the smallest id with the same coordinates, so that messages
// keep naming vertices by their ids in the file; the merged copies stay in the arrays,
// unused. A merged vertex takes the cone of that smallest id. Returns the merged count.
template <class Input>
long weld(Work<Input>& work) {
  const int width = work.n + 1;
  const auto point = [&](int v) { return work.coordinates.begin() + static_cast<long>(v) * width; };
  std::vector<int> order(static_cast<std::size_t>(work.vertex_count()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const auto pa = point(a), pb = point(b);
    for (int j = 0; j < width; ++j) {
      if (pa[j] < pb[j]) return true;
      if (pb[j] < pa[j]) return false;
    }
    return a < b;  // the smallest id of a class comes first
  });
  std::vector<int> representative(order.size());
  long merged = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const bool same =
        i > 0 && std::equal(point(order[i]), point(order[i]) + width, point(order[i - 1]));
    representative[order[i]] = same ? representative[order[i - 1]] : order[i];
    merged += same ? 1 : 0;
  }
  for (int& v : work.simplices) v = representative[v];
  return merged;
}

template long weld(Work<double>&);
template long weld(Work<Rational>&);

}  // namespace tents::verify::detail
