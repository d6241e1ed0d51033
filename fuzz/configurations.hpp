#pragma once
// Point sets for the predicate targets. Random doubles are almost never near a decision
// boundary, so most modes build configurations that are degenerate in exact arithmetic
// and then let rounding (or a few ulps) move them off it: that is where a filter with a
// wrong error bound, or an exact stage with a wrong carry, gives the wrong sign.

#include <cmath>
#include <vector>

#include "fuzz_input.hpp"

namespace tents::fuzz {

// rows x cols doubles, row-major.
inline std::vector<double> fuzz_points(FuzzInput& in, int rows, int cols) {
  std::vector<double> p(static_cast<std::size_t>(rows) * cols, 0.0);
  const int mode = in.byte() % 4;
  if (mode == 0) {  // anything, with near repeats of the value above
    for (std::size_t i = 0; i < p.size(); ++i) {
      p[i] = in.any_double(i >= static_cast<std::size_t>(cols) ? p[i - cols] : 0.0);
    }
    return p;
  }
  if (mode == 3) {  // an affine combination of fewer directions than the dimension
    std::vector<double> base(cols), d1(cols), d2(cols);
    for (int j = 0; j < cols; ++j) base[j] = in.any_double();
    for (int j = 0; j < cols; ++j) d1[j] = in.unit_range(-2, 2);
    for (int j = 0; j < cols; ++j) d2[j] = in.unit_range(-2, 2);
    const bool two = in.flag();
    for (int i = 0; i < rows; ++i) {
      const int a = in.range(-3, 3);
      const int b = two ? in.range(-3, 3) : 0;
      for (int j = 0; j < cols; ++j) p[i * cols + j] = base[j] + a * d1[j] + b * d2[j];
    }
  } else {  // a small-integer lattice, scaled by a power of two, maybe translated
    for (double& x : p) x = in.range(-4, 4);
    const int scale = in.range(-1080, 1000);
    const bool translate = mode == 2;
    const double offset = translate ? in.any_double() : 0.0;
    for (double& x : p) x = std::ldexp(x, scale) + offset;
  }
  // Nudge a few coordinates by some ulps.
  const int nudges = in.range(0, 3);
  for (int k = 0; k < nudges; ++k) {
    double& x = p[in.range(0, static_cast<int>(p.size()) - 1)];
    const int steps = in.range(-3, 3);
    for (int s = 0; s < std::abs(steps); ++s)
      x = std::nextafter(x, steps < 0 ? -HUGE_VAL : HUGE_VAL);
  }
  return p;
}

inline bool all_finite(const std::vector<double>& values) {
  for (const double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace tents::fuzz
