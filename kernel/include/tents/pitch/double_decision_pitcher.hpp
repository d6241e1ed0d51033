#pragma once
// The kernel's Pitcher (pitcher.hpp) with every causality decision taken in plain double
// (the face margin of causal_face.hpp evaluated in double, no filter, no exact stage): the
// same heap, apex guesses, apex search and bookkeeping as make_pitcher, so that `tents bench
// pitch` measures what exactness alone costs. For that benchmark only: nothing it decides is
// confirmed, so its tents may lie an ulp outside their cones. Only the face causality
// decisions change: the 1D split's orientation and the progress rules (modes other than
// paper) decide as they always do. The Pitcher's number policy
// (ExactDecisions / DoubleDecisions) is a template parameter in pitcher.cpp; make_pitcher
// always takes the exact one.

#include <memory>
#include <span>

#include "tents/pitch/pitcher.hpp"

namespace tents {

// As make_pitcher, with no rule cones (the modes other than paper take their cones from
// initial_cones).
std::unique_ptr<Pitcher> make_double_decision_pitcher(const SpaceMesh& mesh,
                                                      std::span<const double> initial_times,
                                                      std::span<const Cone> initial_cones,
                                                      const PitchOptions& options, TentSink& sink);

}  // namespace tents
