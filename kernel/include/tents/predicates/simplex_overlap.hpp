#pragma once
// Do two non-degenerate simplices in R^Dim (Dim = 1..3) have overlapping interiors? Decided
// exactly, by orientation signs only. Used by the kernel (the space mesh must be embedded)
// and by the certifier (a domain mesh, cracks between boundary faces).
//
// Two convex polytopes have disjoint interiors iff a hyperplane H has one in each closed
// half-space. The set of such (normal, offset) pairs is a pointed polyhedral cone (it holds
// no line: both halves would then lie in H, impossible for full-dimensional simplices), so
// when it is not empty it has an extreme ray, which is tight at Dim affinely independent
// vertices of the two simplices. Hence it suffices to try the hyperplanes through Dim of the
// 2 (Dim + 1) vertices. The facet hyperplanes come first: they separate most neighbouring
// pairs of a mesh, and the general search is then rare.

#include <array>

#include "tents/predicates/orientation.hpp"

namespace tents {
namespace simplex_overlap_detail {

// Signs of every vertex of a and b against the hyperplane through `through`.
template <int Dim, class Input>
bool separates(const std::array<const std::array<Input, Dim>*, Dim>& through,
               const SimplexPoints<Dim, Input>& a, const SimplexPoints<Dim, Input>& b) {
  SimplexPoints<Dim, Input> probe;
  for (int i = 0; i < Dim; ++i) probe[i] = *through[i];
  bool a_below = true, a_above = true, b_below = true, b_above = true, any = false;
  const auto side = [&](const std::array<Input, Dim>& q) {
    probe[Dim] = q;
    const int s = orientation_sign<Dim>(probe);
    any = any || s != 0;
    return s;
  };
  for (const auto& q : a) {
    const int s = side(q);
    a_below = a_below && s <= 0;
    a_above = a_above && s >= 0;
    if (!a_below && !a_above) return false;
  }
  for (const auto& q : b) {
    const int s = side(q);
    b_below = b_below && s <= 0;
    b_above = b_above && s >= 0;
  }
  return any && ((a_below && b_above) || (a_above && b_below));
}

}  // namespace simplex_overlap_detail

template <int Dim, class Input>
bool simplex_interiors_overlap(const SimplexPoints<Dim, Input>& a,
                               const SimplexPoints<Dim, Input>& b) {
  if constexpr (Dim == 1) {
    const auto& lo_a = a[0][0] < a[1][0] ? a[0][0] : a[1][0];
    const auto& hi_a = a[0][0] < a[1][0] ? a[1][0] : a[0][0];
    const auto& lo_b = b[0][0] < b[1][0] ? b[0][0] : b[1][0];
    const auto& hi_b = b[0][0] < b[1][0] ? b[1][0] : b[0][0];
    const auto& lo = lo_a < lo_b ? lo_b : lo_a;
    const auto& hi = hi_a < hi_b ? hi_a : hi_b;
    return lo < hi;
  } else {
    std::array<const std::array<Input, Dim>*, 2 * (Dim + 1)> all{};
    for (int i = 0; i <= Dim; ++i) {
      all[i] = &a[i];
      all[Dim + 1 + i] = &b[i];
    }
    std::array<const std::array<Input, Dim>*, Dim> through{};
    // Facets of a, then of b.
    for (int base = 0; base <= Dim + 1; base += Dim + 1) {
      for (int skip = 0; skip <= Dim; ++skip) {
        for (int i = 0, j = 0; i <= Dim; ++i) {
          if (i != skip) through[j++] = all[base + i];
        }
        if (simplex_overlap_detail::separates<Dim>(through, a, b)) return false;
      }
    }
    // Every Dim-subset of the 2 (Dim + 1) vertices (a bitmask walk: at most C(8, 3) = 56).
    constexpr int kPoints = 2 * (Dim + 1);
    for (int mask = 0; mask < (1 << kPoints); ++mask) {
      if (__builtin_popcount(static_cast<unsigned>(mask)) != Dim) continue;
      for (int i = 0, j = 0; i < kPoints; ++i) {
        if (mask & (1 << i)) through[j++] = all[i];
      }
      if (simplex_overlap_detail::separates<Dim>(through, a, b)) return false;
    }
    return true;
  }
}

}  // namespace tents
