#pragma once
// Per space simplex T and vertex i of T, a "reach": how far above the other vertices of T
// the rule lets i rise. The element-box rule and Erickson et al.'s rule are both of this
// form (docs/progress-rules.md); the numbers are fixed before pitching, from the rule cones,
// and every one is the largest double at or below a real number decided exactly.
//
// Notation (all exact, in rationals of the double inputs): g_i the barycentric gradients of
// T; a front gradient g is causal at vertex cone c_j iff speed_j^2 g^T M_j g <= slope_j^2;
// load(g) = max over the distinct cones of T's vertices of speed_j^2 g^T M_j g / slope_j^2,
// so g is causal on T iff load(g) <= 1. The cone height of i over its opposite facet is
// h_i = 1 / sqrt(load(g_i)): raising i alone by h_i makes the front exactly as steep as the
// strictest cone allows.

#include <span>
#include <vector>

#include "tents/mesh/space_mesh.hpp"
#include "tents/number/rational.hpp"
#include "tents/predicates/cone.hpp"

namespace tents {

inline constexpr double kNoReach = __builtin_huge_val();  // the rule does not bound i on T

// The element-box rule: with r_i a double near h_i (any positive numbers would do; these
// make the box as tall at each vertex as its cone alone allows), m_T = the largest
// load(sum over S of r_i g_i) over the nonempty proper vertex subsets S, theta_T^2 =
// 1 / m_T (the largest theta with every corner of the box causal), reach(i, T) = the largest
// double kappa with kappa <= theta_T r_i. With skip_acute: kNoReach on the elements that are
// acute (exactly) and whose rule cones are all isotropic (the hybrid rule).
std::vector<double> box_reaches(const SpaceMesh& mesh, std::span<const Cone> cones,
                                bool skip_acute);

// The hybrid's guarantee on the elements box_reaches(..., true) leaves unboxed (acute, with
// isotropic cones): when i is the lowest vertex of T and the front is causal on T, raising i
// alone by any amount up to eps(i, T) = s_T h_i 2c / sqrt(1 + 4c^2) keeps T causal, s_T the
// smallest slope of T's cones and c = min over j != i of -g_i.g_j / (|g_i| |g_j|) > 0
// (docs/progress-rules.md, "The hybrid"). Per element vertex: the largest double <= eps on
// those elements, 0 on the others.
std::vector<double> acute_rises(const SpaceMesh& mesh, std::span<const Cone> cones);

// Erickson et al.: reach(i, T) = the largest double eta with eta <= (1 - eps) h_i, eps in
// (0, 1) (1 - eps taken exactly).
std::vector<double> erickson_reaches(const SpaceMesh& mesh, std::span<const Cone> cones,
                                     double eps);

// The largest double <= a + b (exact: two-sum), a and b finite or b = +inf (then +inf).
double add_rounded_down(double a, double b);

}  // namespace tents
