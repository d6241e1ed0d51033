#pragma once
// A plain-double reference pitcher, for `tents bench pitch` only: what tent pitching costs
// with no exactness at all, to measure the exact kernel against (issue 14).
//
// Lowest front vertex first (a binary heap of (time, vertex)), apex = the largest t at
// which every face (e, p') of the base's star has |grad t| <= min(slope / speed) over its
// vertices (a quadratic in t per element, solved in double), capped at T; isotropic cones
// fixed per vertex; no progress rule beyond causality (the paper's mode), no output.
// NOT a pitcher to use: nothing it decides is confirmed, so its apexes may lie an ulp or
// so outside the cones. It exists so that the benchmark compares like with like on the
// same mesh in the same run.

#include <span>

#include "tents/mesh/space_mesh.hpp"
#include "tents/predicates/cone.hpp"

namespace tents {

struct DoubleReferenceResult {
  bool completed = false;  // false: some base could not rise (a front rounding error)
  long tents = 0;
  long simplices = 0;
  double apex_sum = 0.0;  // the sum of the apex times: a checksum the run must produce
};

// initial_times: one per vertex, or empty for a flat front at start_time. cones: one per
// vertex, isotropic (std::invalid_argument otherwise, or on a wrong count).
DoubleReferenceResult pitch_double_reference(const SpaceMesh& mesh,
                                             std::span<const double> initial_times,
                                             double start_time, double end_time,
                                             std::span<const Cone> cones);

}  // namespace tents
