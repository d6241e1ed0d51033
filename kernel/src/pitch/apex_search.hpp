#pragma once
// The exact search for the highest causal apex over the doubles, apart from the pitcher so
// that the kernel's tests can drive it with any predicate and any span of times.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "tents/pitch/apex_guess.hpp"

namespace tents {

// Doubles in their numeric order as unsigned keys: 2^63 + bits(x) for x >= 0 and
// 2^63 - bits(|x|) for x < 0, both zeros at 2^63. The key of every double but NaN lies in
// [2^52, 2^64 - 2^52], so differences, midpoints and clamped steps between keys never wrap,
// even across [-DBL_MAX, DBL_MAX] (a signed difference of bit patterns there needs 65 bits).
using OrderedKey = std::uint64_t;
inline constexpr OrderedKey kZeroKey = OrderedKey{1} << 63;

inline OrderedKey ordered_key(double x) {
  const auto magnitude = std::bit_cast<std::uint64_t>(std::fabs(x));
  return std::signbit(x) ? kZeroKey - magnitude : kZeroKey + magnitude;
}
inline double from_ordered_key(OrderedKey k) {
  return k >= kZeroKey ? std::bit_cast<double>(k - kZeroKey) : -std::bit_cast<double>(kZeroKey - k);
}

// The largest double t in [floor, ceiling] with causal(t), or nullopt when there is none;
// floor and ceiling finite. `causal` must hold on an interval of times (apex_guess.hpp: one
// convex quadratic condition per face and cone). The guessed window is a construction and
// only decides where the search looks: every answer is causal's, and the bisection is exact
// because of the interval shape. A guess that is not finite says nothing about where the
// interval is, so the search then starts at the floor and, if the floor is not causal,
// probes the whole of (floor, ceiling].
template <class Causal>
std::optional<double> highest_causal_time(double floor, double ceiling, const ApexWindow& window,
                                          Causal&& causal) {
  if (!(floor <= ceiling)) return std::nullopt;
  constexpr OrderedKey kMaxStep = std::numeric_limits<OrderedKey>::max();
  const OrderedKey bottom = ordered_key(floor);
  const OrderedKey top = ordered_key(ceiling);
  auto causal_at = [&](OrderedKey k) { return causal(from_ordered_key(k)); };
  // Doubling steps from one key toward an end, clamped to the distance left: a probe stays
  // inside [bottom, top] and a step never wraps.
  auto grow = [](OrderedKey step) { return step > kMaxStep / 2 ? kMaxStep : 2 * step; };
  // lo causal, hi not, lo < hi: the interval's top lies in [lo, hi).
  auto bisect = [&](OrderedKey lo, OrderedKey hi) {
    while (hi - lo > 1) {
      const OrderedKey mid = lo + (hi - lo) / 2;
      if (causal_at(mid)) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    return from_ordered_key(lo);
  };
  // lo causal: the first key above it that is not, by doubling steps, then bisect.
  auto climb = [&](OrderedKey lo) -> double {
    for (OrderedKey step = 1; lo != top; step = grow(step)) {
      const OrderedKey probe = top - lo <= step ? top : lo + step;
      if (!causal_at(probe)) return bisect(lo, probe);
      lo = probe;
    }
    return ceiling;
  };

  const bool guided = std::isfinite(window.high);
  const double start = guided ? std::clamp(window.high, floor, ceiling) : floor;
  if (causal(start)) return climb(ordered_key(start));
  // Not causal at the guess: descend toward the floor by doubling steps.
  OrderedKey hi = ordered_key(start);
  for (OrderedKey step = 1; hi != bottom; step = grow(step)) {
    const OrderedKey probe = hi - bottom <= step ? bottom : hi - step;
    if (causal_at(probe)) return bisect(probe, hi);
    hi = probe;
  }

  // Not even the floor: the interval, if any, lies strictly above it. Probe inside the
  // guessed window, or without one all over (floor, ceiling], evenly in value (an interval
  // of the size of the span) and evenly in the ordered keys (an interval of any magnitude);
  // then climb from the first causal probe to the interval's top.
  std::optional<OrderedKey> inside;
  auto try_value = [&](double t) {
    if (!inside && t > floor && t <= ceiling && causal(t)) inside = ordered_key(t);
  };
  auto by_value = [&](double low, double high, int probes) {
    for (int k = 0; k < probes && !inside; ++k) {
      const double f = (k + 0.5) / probes;
      try_value(low * (1.0 - f) + high * f);  // no overflow even across [-DBL_MAX, DBL_MAX]
    }
  };
  if (guided) {
    const double low = std::isfinite(window.low) ? std::max(window.low, floor) : floor;
    const double high = std::min(window.high, ceiling);
    if (!(low <= high)) return std::nullopt;
    by_value(low, high, 17);
  } else {
    by_value(floor, ceiling, 17);
    constexpr OrderedKey kKeyProbes = 48;
    const OrderedKey stride = (top - bottom) / (kKeyProbes + 1);
    for (OrderedKey k = 1; k <= kKeyProbes && !inside && stride > 0; ++k) {
      try_value(from_ordered_key(bottom + k * stride));
    }
  }
  if (!inside) return std::nullopt;
  return climb(*inside);
}

}  // namespace tents
