// Welding: a soup of simplices (ngstents' VTK files repeat every point per tent) becomes a
// mesh by merging vertices whose coordinate tuples are exactly equal.

#include <algorithm>
#include <numeric>
#include <string>

#include "internal.hpp"
#include "tents/number/error.hpp"

namespace tents::verify::detail {
namespace {

Rational exact(double x) {
  return to_rational(x);
}
const Rational& exact(const Rational& x) {
  return x;
}

// The metric entry (i, j) the decisions use: the identity for an isotropic cone.
template <class Input>
Rational metric_entry(const BasicCone<Input>& c, int i, int j) {
  if (c.isotropic) return Rational(i == j ? 1 : 0);
  return exact(c.metric[packed_index(i, j)]);
}

// Equal entry by entry (speed, slope and the n x n metric), not merely as sets of gradients:
// --lipschitz uses slope / speed and the metric separately.
template <class Input>
bool same_cone(const BasicCone<Input>& a, const BasicCone<Input>& b, int n) {
  if (exact(a.speed) != exact(b.speed) || exact(a.slope) != exact(b.slope)) return false;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i <= j; ++i) {
      if (metric_entry(a, i, j) != metric_entry(b, i, j)) return false;
    }
  }
  return true;
}

template <class Input>
std::string cone_text(const BasicCone<Input>& c, int n) {
  std::string out = "slope " + exact_text(exact(c.slope)) + ", speed " + exact_text(exact(c.speed));
  if (!c.isotropic) {
    out += ", metric (";
    for (int k = 0; k < n * (n + 1) / 2; ++k)
      out += (k ? " " : "") + exact_text(exact(c.metric[k]));
    out += ")";
  }
  return out;
}

// A welded point must not depend on which copy comes first: different cones on equal
// points would let the file's point order choose the verdict.
template <class Input>
void check_cones(const Work<Input>& work, int kept, int merged) {
  if (work.cones.size() <= 1 || same_cone(work.cone(kept), work.cone(merged), work.n)) return;
  const SpaceTimeMeshData* source = work.source;
  const auto line = [&](int v) {
    return source ? source->vertex_line(static_cast<std::size_t>(v)) : 0L;
  };
  throw InputError(source ? source->file : std::string(), line(merged),
                   "vertices " + std::to_string(kept) + " (line " + std::to_string(line(kept)) +
                       ") and " + std::to_string(merged) + " (line " +
                       std::to_string(line(merged)) +
                       ") have equal coordinates and are welded, but their cones differ: " +
                       std::to_string(kept) + " has " + cone_text(work.cone(kept), work.n) + "; " +
                       std::to_string(merged) + " has " + cone_text(work.cone(merged), work.n));
}

}  // namespace

// Every vertex is mapped to the smallest id with the same coordinates, so that messages
// keep naming vertices by their ids in the file; the merged copies stay in the arrays,
// unused. Merged points must carry equal cones (InputError otherwise). Returns the merged
// count.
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
    if (same) check_cones(work, representative[order[i]], order[i]);
    merged += same ? 1 : 0;
  }
  if (merged == 0) return 0;  // every id stands: the input's list serves as it is
  work.welded = work.simplices();
  for (int& v : work.welded) v = representative[v];
  return merged;
}

template long weld(Work<double>&);
template long weld(Work<Rational>&);

}  // namespace tents::verify::detail
