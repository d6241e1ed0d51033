#pragma once
// The exact search over the doubles behind every apex: the largest double at which a
// predicate holds, apart from the pitcher so that tests can drive it with any predicate and
// any span of times.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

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

// The midpoint of two keys lo <= hi, rounded down (no wrap: hi - lo fits).
inline OrderedKey middle_key(OrderedKey lo, OrderedKey hi) {
  return lo + (hi - lo) / 2;
}

// The largest double t in [floor, ceiling] with predicate(t), for a predicate that holds on
// an interval I of doubles (possibly empty), or nullopt.
//
// Contract. floor <= ceiling, neither NaN (else nullopt without a call). The answer is
// max(I ∩ [floor, ceiling]) whenever that set contains an anchor: floor, ceiling, or the
// hint clamped into [floor, ceiling]; or, when none of these holds, one of a fixed set of
// probes spread evenly in value and evenly in the ordered keys over [floor, ceiling] (so
// only an interval that is tiny both in value and in keys and lies away from every anchor
// can be missed). Every answer is the predicate's own: whatever the predicate's shape, a
// returned r has predicate(r), and r == ceiling or !predicate(next double above r) (a
// local top), because the search only ever bisects between a true and a false key.
//
// Cost: at most about 3 x 64 + kValueProbes + kKeyProbes evaluations (doubling steps and a
// bisection over at most 2^64 keys). The hint is a construction (a rounded formula): it only
// decides where to look first. A hint that is not finite says nothing, and the search then
// needs no guess: it tests the floor and the ceiling and, between a true floor and a false
// ceiling, bisects the keys (at most 64 evaluations).
template <class Predicate>
std::optional<double> largest_true_double(Predicate&& predicate, double floor, double ceiling,
                                          double hint) {
  if (!(floor <= ceiling)) return std::nullopt;
  constexpr OrderedKey kMaxStep = std::numeric_limits<OrderedKey>::max();
  constexpr int kValueProbes = 17;
  constexpr OrderedKey kKeyProbes = 48;
  const OrderedKey bottom = ordered_key(floor);
  const OrderedKey top = ordered_key(ceiling);
  auto holds = [&](OrderedKey k) { return static_cast<bool>(predicate(from_ordered_key(k))); };
  // lo true, hi false, lo < hi: the top of the true run from lo lies in [lo, hi).
  auto bisect = [&](OrderedKey lo, OrderedKey hi) {
    while (hi - lo > 1) {
      const OrderedKey mid = middle_key(lo, hi);
      if (holds(mid)) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    return from_ordered_key(lo);
  };
  // Saturating doubling: a step never wraps, and a probe is clamped to the end it heads for.
  auto grow = [](OrderedKey step) { return step > kMaxStep / 2 ? kMaxStep : 2 * step; };
  // lo true: the first false key above it by doubling steps, then bisect.
  auto climb = [&](OrderedKey lo) -> double {
    for (OrderedKey step = 1; lo != top; step = grow(step)) {
      const OrderedKey probe = top - lo <= step ? top : lo + step;
      if (!holds(probe)) return bisect(lo, probe);
      lo = probe;
    }
    return ceiling;
  };

  if (!std::isfinite(hint)) {
    if (holds(top)) return ceiling;
    if (holds(bottom)) return bisect(bottom, top);
  } else {
    const OrderedKey start = ordered_key(std::clamp(hint, floor, ceiling));
    if (holds(start)) return climb(start);
    // The hint is false: the interval lies below it or above it. Down first, toward the floor.
    OrderedKey hi = start;
    for (OrderedKey step = 1; hi != bottom; step = grow(step)) {
      const OrderedKey probe = hi - bottom <= step ? bottom : hi - step;
      if (holds(probe)) return bisect(probe, hi);
      hi = probe;
    }
    if (start != top && holds(top)) return ceiling;
  }

  // No anchor holds: the interval, if any, lies strictly inside (floor, ceiling). Probe
  // evenly in value (an interval of the order of the span) and evenly in keys (an interval
  // of any magnitude), then climb from the first true probe.
  auto from_probe = [&](OrderedKey k) -> std::optional<double> {
    if (k > bottom && k < top && holds(k)) return climb(k);
    return std::nullopt;
  };
  for (int i = 0; i < kValueProbes; ++i) {
    const double f = (i + 0.5) / kValueProbes;
    // No overflow even across [-DBL_MAX, DBL_MAX]; the result lies in [floor, ceiling].
    const double t = std::clamp(floor * (1.0 - f) + ceiling * f, floor, ceiling);
    if (auto found = from_probe(ordered_key(t))) return found;
  }
  const OrderedKey stride = (top - bottom) / (kKeyProbes + 1);
  for (OrderedKey i = 1; i <= kKeyProbes && stride > 0; ++i) {
    if (auto found = from_probe(bottom + i * stride)) return found;
  }
  return std::nullopt;
}

}  // namespace tents
