#pragma once
// A double with a rigorous bound on its distance to the exact value of the expression that
// produced it (running error analysis). This is the filter of every exact predicate: a
// predicate is written once as a template over the number type and run first with
// Filtered; only when the sign is uncertain is it run again with Rational.
//
// Model: IEEE binary64, round to nearest, each operation rounded separately (the project
// compiles with -ffp-contract=off, so no FMA fuses a product into a sum). For a sum,
// |x - fl(x)| <= u |fl(x)| with u = 2^-53 (sums never underflow inexactly); for a product,
// |x - fl(x)| <= u |fl(x)| + eta with eta = 2^-1074 for underflow. The error terms are
// non-negative and computed in floating point, each of their k operations can lose a factor
// (1 - u); the final factor (1 + 2^-49) covers k <= 8 such losses. Overflow gives inf or NaN,
// and then no sign is certain.

#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>

namespace tents {

struct Filtered {
  double value = 0.0;
  double error = 0.0;  // |exact - value| <= error

  Filtered() = default;
  Filtered(double v) : value(v), error(0.0) {}  // NOLINT: doubles are exact inputs
  Filtered(double v, double e) : value(v), error(e) {}
};

namespace filtered_detail {
inline constexpr double kUnitRoundoff = 0x1p-53;
inline constexpr double kUnderflow = 0x1p-1074;
inline constexpr double kInflate = 1.0 + 0x1p-49;
}  // namespace filtered_detail

inline Filtered operator+(const Filtered& a, const Filtered& b) {
  using namespace filtered_detail;
  const double v = a.value + b.value;
  return {v, ((a.error + b.error) + kUnitRoundoff * std::fabs(v)) * kInflate};
}
inline Filtered operator-(const Filtered& a, const Filtered& b) {
  using namespace filtered_detail;
  const double v = a.value - b.value;
  return {v, ((a.error + b.error) + kUnitRoundoff * std::fabs(v)) * kInflate};
}
inline Filtered operator-(const Filtered& a) {
  return {-a.value, a.error};
}
inline Filtered operator*(const Filtered& a, const Filtered& b) {
  using namespace filtered_detail;
  // A factor that is exactly zero makes the product exactly zero (no rounding, no underflow)
  // when the other factor is finite. A NaN or infinite factor falls through to NaN, which
  // leaves the sign undecided: non-finite inputs are rejected by the exact stages, never
  // decided, and an overflowed intermediate is then recomputed exactly.
  if ((a.value == 0.0 && a.error == 0.0 && std::isfinite(b.value)) ||
      (b.value == 0.0 && b.error == 0.0 && std::isfinite(a.value))) {
    return {0.0, 0.0};
  }
  const double v = a.value * b.value;
  const double propagated =
      std::fabs(a.value) * b.error + std::fabs(b.value) * a.error + a.error * b.error;
  return {v, (propagated + (kUnitRoundoff * std::fabs(v) + 8 * kUnderflow)) * kInflate};
}
inline Filtered& operator+=(Filtered& a, const Filtered& b) {
  return a = a + b;
}
inline Filtered& operator-=(Filtered& a, const Filtered& b) {
  return a = a - b;
}
inline Filtered& operator*=(Filtered& a, const Filtered& b) {
  return a = a * b;
}

// The sign of the exact value when the filter is sure of it; nullopt when it is not
// (including overflow, NaN and infinite inputs). A value computed without any rounding
// (error exactly 0) that is 0 is certainly 0.
inline std::optional<int> certain_sign(const Filtered& x) {
  if (x.value > x.error) return 1;
  if (-x.value > x.error) return -1;
  if (x.value == 0.0 && x.error == 0.0) return 0;
  return std::nullopt;
}

}  // namespace tents
