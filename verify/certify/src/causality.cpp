// Decisions 2 and 3 on every interior face, and the side below it (for decision 5).
//
// Sign conventions. With the face's vertices f_0..f_n in key order (ascending ids, the same
// order for both simplices) and q a point, side(q) = orientation_sign(f_0, ..., f_n, q)
// (orientation.hpp: the sign of det[f_1 - f_0; ...; f_n - f_0; q - f_0], time last).
//  - Conforming: side(a) and side(b) of the two opposite vertices are non-zero and differ.
//  - Above: q lies above the face (larger t on the vertical through q) iff side(q) equals
//    side(f_0 + e_t). Expanding that determinant along its last row (0, ..., 0, 1) leaves the
//    n x n determinant of the projected rows (y_i - y_0): n_t of cone_test.hpp, which is
//    non-zero on a causal face. So no point f_0 + e_t (inexact in doubles) is formed.
// Causality and the slope ratio come from the certifier's own cone test (cone_test.hpp).

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "cone_test.hpp"
#include "fast_orientation.hpp"
#include "huge_pages.hpp"
#include "instantiate.hpp"
#include "internal.hpp"
#include "parallel.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents::verify::detail {
namespace {

template <int N, class Input>
ConeFace<N, Input> cone_face(const Work<Input>& work, const FaceKey& key) {
  ConeFace<N, Input> face;
  for (int i = 0; i <= N; ++i) {
    for (int j = 0; j <= N; ++j) face.points[i][j] = work.coordinate(key[i], j);
    face.cones[i] = work.cone(key[i]);
    if (!work.fixed.empty())
      face.fixed[i] = work.fixed.data() + static_cast<std::size_t>(key[i]) * (N + 1);
  }
  return face;
}

// Two vertices of the face on one vertical line (a tent pole): the projection is degenerate,
// so the face is not causal. Exact equality, no arithmetic; worth it because a determinant
// that is exactly zero is never certain to the filter (its products carry an underflow
// allowance), and poles are a large share of the faces of any tent mesh.
template <int N, class Input>
bool has_vertical_edge(const ConeFace<N, Input>& face) {
  for (int a = 0; a <= N; ++a) {
    for (int b = a + 1; b <= N; ++b) {
      if (std::equal(face.points[a].begin(), face.points[a].end() - 1, face.points[b].begin()))
        return true;
    }
  }
  return false;
}

// side(q) for q the vertex of simplex s opposite the face: the orientation of s itself with
// its vertices permuted to (the face in key order, q), so orientation[s] (decision 1, exact)
// times the permutation's sign. Moving q from local index `local` to the end is D - local
// transpositions; sorting the others counts their inversions.
template <int D>
int side_from_orientation(const int* ids, int local, signed char orientation) {
  int others[D];
  for (int i = 0, k = 0; i <= D; ++i) {
    if (i != local) others[k++] = ids[i];
  }
  int parity = D - local;
  for (int a = 0; a < D; ++a) {
    for (int b = a + 1; b < D; ++b) parity += others[a] > others[b] ? 1 : 0;
  }
  return parity % 2 == 0 ? orientation : -orientation;
}

// One face's decision and its ratio bounds (lo = hi = infinity for a vertical face).
// `orientation` (decision 1's signs) gives the sides of the opposite vertices; without it
// they are computed.
template <int N, class Input>
FaceDecision decide_face(const Work<Input>& work, const FaceTable& table, const Lipschitz* l,
                         const std::vector<signed char>* orientation, std::size_t f,
                         RatioBounds& bounds) {
  constexpr int D = N + 1;
  constexpr double infinity = std::numeric_limits<double>::infinity();
  const SharedFace& face = table.interior[f];
  FaceDecision decision;
  const FaceKey key = table.key(f);
  const ConeFace<N, Input> cone_input = cone_face<N>(work, key);
  std::array<int, D + 1> ids{};
  for (int i = 0; i <= N; ++i) ids[i] = key[i];
  std::array<int, 2> side{};
  for (int k = 0; k < 2; ++k) {
    const int* corners =
        work.simplices().data() + static_cast<std::size_t>(face.simplex[k]) * (N + 2);
    if (orientation) {
      side[k] = side_from_orientation<D>(corners, face.local[k], (*orientation)[face.simplex[k]]);
    } else {
      ids[D] = corners[face.local[k]];
      side[k] = orientation_by_ids<D>(work, ids);
    }
  }
  decision.conforming = side[0] * side[1] < 0;
  bounds = {infinity, infinity};
  if (has_vertical_edge<N>(cone_input)) return decision;  // not causal (no direction needed)
  const ConeTest test = test_face<N>(cone_input, l);
  decision.causal = test.causal;
  if (test.vertical) return decision;
  bounds = test.ratio;
  if (decision.causal && decision.conforming) {
    // side(f_0 + e_t) is the sign of n_t (cone_test.hpp): side 0 is above, or side 1.
    decision.below = side[0] == test.up ? 1 : 0;
  }
  return decision;
}

// The estimate a face keeps unless it is compared for the largest ratio.
double estimate(const RatioBounds& b) {
  return std::isfinite(b.lo) ? b.lo + (b.hi - b.lo) / 2 : b.lo;
}

// The report's largest ratio, rounded correctly, without an exact square root on every face.
// Every face has rigorous bounds lo <= ratio <= hi from its filter (or rational) stage. A
// face whose hi is below the largest lo cannot hold the maximum, so it keeps its estimate.
// The others, by decreasing hi, are compared exactly with the best rounded ratio so far and
// rounded exactly only when they exceed it; the first hi at or below it ends the scan.
// Then every face's ratio is at most the best one, which is the correctly rounded maximum.
template <int N, class Input>
void round_largest_ratios(const Work<Input>& work, const FaceTable& table,
                          const Lipschitz* lipschitz, const std::vector<RatioBounds>& bounds,
                          FaceDecisions& decisions) {
  double threshold = -1.0;
  for (const RatioBounds& b : bounds) {
    if (std::isfinite(b.lo)) threshold = std::max(threshold, b.lo);
  }
  std::vector<std::size_t> candidates;
  for (std::size_t f = 0; f < bounds.size(); ++f) {
    if (std::isfinite(bounds[f].lo) && bounds[f].hi >= threshold) candidates.push_back(f);
  }
  // By decreasing hi (ties by increasing face index): a heap, popped only as far as the scan
  // goes, which is usually a few faces of millions.
  const auto lower = [&](std::size_t a, std::size_t b) {
    return bounds[a].hi != bounds[b].hi ? bounds[a].hi < bounds[b].hi : a > b;
  };
  std::make_heap(candidates.begin(), candidates.end(), lower);
  double best = -1.0;  // none yet
  for (auto end = candidates.end(); end != candidates.begin(); --end) {
    std::pop_heap(candidates.begin(), end, lower);
    const std::size_t f = *(end - 1);
    if (best >= bounds[f].hi) break;
    double ratio = estimate(bounds[f]);
    if (best >= 1.0 && decisions.face[f].causal) {  // a causal face's ratio is at most 1
      decisions.refined.emplace_back(f, std::min(ratio, best));
      continue;
    }
    const ConeFace<N, Input> face = cone_face<N>(work, table.key(f));
    if (best >= 0.0 && compare_ratio<N>(face, lipschitz, best) <= 0) {
      decisions.refined.emplace_back(f, std::min(ratio, best));
      continue;
    }
    ratio = rounded_ratio<N>(face, lipschitz, bounds[f]);
    decisions.refined.emplace_back(f, ratio);
    best = std::max(best, ratio);
  }
  std::sort(decisions.refined.begin(), decisions.refined.end());
  // Faces not compared have hi < threshold <= best: the largest is among the compared ones.
  decisions.largest_ratio = 0.0;
  for (const auto& [f, ratio] : decisions.refined)
    decisions.largest_ratio = std::max(decisions.largest_ratio, ratio);
}

std::optional<Lipschitz> lipschitz_of(const std::optional<Rational>& constant) {
  return constant ? std::optional<Lipschitz>(Lipschitz(*constant)) : std::nullopt;
}

}  // namespace

template <int N, class Input>
FaceDecisions decide_faces(const Work<Input>& work, const FaceTable& table,
                           const std::vector<signed char>& orientation) {
  const std::optional<Lipschitz> lipschitz = lipschitz_of(work.lipschitz);
  const Lipschitz* l = lipschitz ? &*lipschitz : nullptr;
  FaceDecisions decisions;
  assign_huge(decisions.face, table.interior.size(), FaceDecision{});
  std::vector<RatioBounds> bounds;
  assign_huge(bounds, table.interior.size(), RatioBounds{});
  parallel_chunks(table.interior.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f)
      decisions.face[f] = decide_face<N>(work, table, l, &orientation, f, bounds[f]);
  });
  round_largest_ratios<N>(work, table, l, bounds, decisions);
  return decisions;
}

template <int N, class Input>
double face_ratio(const Work<Input>& work, const FaceTable& table, const FaceDecisions& decisions,
                  std::size_t f) {
  const auto it = std::lower_bound(
      decisions.refined.begin(), decisions.refined.end(), f,
      [](const std::pair<std::size_t, double>& r, std::size_t g) { return r.first < g; });
  if (it != decisions.refined.end() && it->first == f) return it->second;
  // Decided again for a message: not counted again in the report's statistics.
  const FilterStats counted = filter_stats();
  const std::optional<Lipschitz> lipschitz = lipschitz_of(work.lipschitz);
  RatioBounds bounds;
  decide_face<N>(work, table, lipschitz ? &*lipschitz : nullptr, nullptr, f, bounds);
  filter_stats() = counted;
  return estimate(bounds);
}

#define TENTS_INSTANTIATE(N, T)                                                            \
  template FaceDecisions decide_faces<N, T>(const Work<T>&, const FaceTable&,              \
                                            const std::vector<signed char>&);              \
  template double face_ratio<N, T>(const Work<T>&, const FaceTable&, const FaceDecisions&, \
                                   std::size_t);
TENTS_FOR_EACH_DIMENSION_AND_INPUT(TENTS_INSTANTIATE)
#undef TENTS_INSTANTIATE

}  // namespace tents::verify::detail
