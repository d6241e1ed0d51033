#pragma once
// The exact search for the highest causal apex over the doubles, apart from the pitcher so
// that the kernel's tests can drive it with any predicate and any span of times.

#include <algorithm>
#include <cstdint>
#include <optional>

#include "tents/pitch/apex_guess.hpp"

namespace tents {

// The largest double t in [floor, ceiling] with causal(t), or nullopt when there is none.
// `causal` must hold on an interval of times (apex_guess.hpp: one convex quadratic
// condition per face and cone); `guess` is a construction and only decides where the search
// looks: every answer is causal's, and the bisection is exact because of the interval shape.
template <class Causal>
std::optional<double> highest_causal_time(double floor, double ceiling, const ApexWindow& window,
                                          Causal&& causal) {
  double start = window.high;
  if (!(start >= floor)) start = floor;
  if (start > ceiling) start = ceiling;
  std::int64_t lo;  // feasible
  std::int64_t hi;  // infeasible, or one past the ceiling
  const std::int64_t top = ordered_bits(ceiling);
  auto climb = [&](std::int64_t from) {  // from is feasible: find the first infeasible above
    lo = from;
    if (lo == top) return true;
    std::int64_t step = 1;
    for (;;) {
      const std::int64_t probe = std::min(lo + step, top);
      if (!causal(from_ordered_bits(probe))) {
        hi = probe;
        return false;
      }
      lo = probe;
      if (probe == top) return true;
      step *= 2;
    }
  };
  if (causal(start)) {
    if (climb(ordered_bits(start))) return ceiling;
  } else {
    hi = ordered_bits(start);
    const std::int64_t bottom = ordered_bits(floor);
    std::int64_t step = 1;
    bool found = false;
    for (;;) {
      const std::int64_t probe = std::max(hi - step, bottom);
      if (causal(from_ordered_bits(probe))) {
        lo = probe;
        found = true;
        break;
      }
      if (probe == bottom) break;
      hi = probe;
      step *= 2;
    }
    if (!found) {
      // Not even the floor: the interval, if any, lies strictly above it. Probe inside the
      // guessed window, then climb from the first causal probe to the interval's top.
      const double low = std::max(window.low, floor);
      const double high = std::min(window.high, ceiling);
      if (!(low <= high)) return std::nullopt;
      constexpr int kProbes = 16;
      std::optional<std::int64_t> inside;
      for (int k = 0; k <= kProbes && !inside; ++k) {
        const double t = low + (high - low) * ((k + 0.5) / (kProbes + 1));
        if (t > floor && t <= ceiling && causal(t)) inside = ordered_bits(t);
      }
      if (!inside) return std::nullopt;
      if (climb(*inside)) return ceiling;
    }
  }
  while (hi - lo > 1) {
    const std::int64_t mid = lo + (hi - lo) / 2;
    if (causal(from_ordered_bits(mid))) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return from_ordered_bits(lo);
}

}  // namespace tents
