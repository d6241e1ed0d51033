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

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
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

// Every constant of a bound is proved sound in proofs/gappa (Coq, Flocq, Gappa) under the
// same name; proofs/gappa/constants.txt lists where, and the test proofs.gappa.constants
// fails when a value here differs from the proved one or a new constant has no proof.
namespace filtered_detail {
inline constexpr double kUnitRoundoff = 0x1p-53;
inline constexpr double kUnderflow = 0x1p-1074;
inline constexpr double kInflate = 1.0 + 0x1p-49;
inline constexpr double kProductUnderflow = 8 * kUnderflow;  // operator*: its 4 products
inline constexpr double kScaledUnderflow = 0x1p-1072;        // scaled(): 2 roundings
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
  return {v, (propagated + (kUnitRoundoff * std::fabs(v) + kProductUnderflow)) * kInflate};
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

// Scaling by exact powers of two, so that a homogeneous predicate can be filtered on inputs
// brought near 1 whatever their magnitude: products of numbers near 1 neither overflow nor
// fall into the subnormal range, where the filter's absolute underflow term would swamp them.

// floor(log2 |x|) for a finite non-zero x (subnormals included: -1074 for the smallest).
inline int binary_exponent(double x) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x) & ~(std::uint64_t{1} << 63);
  const int biased = static_cast<int>(bits >> 52);
  if (biased != 0) return biased - 1023;
  return -1074 + (63 - std::countl_zero(bits));  // subnormal: the highest set bit
}

// 2^k exactly, for k in [-1022, 1023] (normal doubles only: a factor that is itself normal
// keeps a product exact whenever the product is normal).
inline double power_of_two(int k) {
  return std::bit_cast<double>(static_cast<std::uint64_t>(k + 1023) << 52);
}

// x * factor with factor = power_of_two(k), and a bound that still holds. The products are
// exact unless one falls below the normal range (or overflows: the value is then infinite or
// NaN, the bound too, and no sign is certain). Below the normal range each of the value and
// the bound is rounded by at most 2^-1075, so 2^-1074 more bound covers both; it is added
// with room (2^-1072, then the factor 1 + 2^-49) so that the rounding of that sum and product
// cannot take it back. A number that is exactly zero stays exactly zero. The tests compare
// the ROUNDED results with 2^-1022 inclusively: a product just below 2^-1022 can round up
// onto it (x = 1 - 2^-53, factor 2^-1022 is such a tie), so a result of exactly 2^-1022 may
// be rounded (proofs/gappa/FilteredScaled.v, scaled_strict_test_unsound).
inline Filtered scaled(const Filtered& x, double factor) {
  using namespace filtered_detail;
  constexpr double kSmallestNormal = 0x1p-1022;
  Filtered r{x.value * factor, x.error * factor};
  const bool value_rounded = x.value != 0.0 && std::fabs(r.value) <= kSmallestNormal;
  const bool error_rounded = x.error != 0.0 && r.error <= kSmallestNormal;
  if (value_rounded || error_rounded) r.error = (r.error + kScaledUnderflow) * kInflate;
  if (!std::isfinite(r.value)) r.error = HUGE_VAL;
  return r;
}

// x = mantissa * 2^exponent with |mantissa| in [1, 2) (in [2, 4) from 2^1023 on), exactly,
// for a finite non-zero x (subnormals included).
struct PowerOfTwoSplit {
  double mantissa = 0.0;
  int exponent = 0;
};
inline PowerOfTwoSplit split_power_of_two(double x) {
  if (std::fabs(x) >= 0x1p-1022) {
    // 2^-1023 is not a normal factor: x of at least 2^1023 keeps a mantissa in [2, 4).
    const int e = std::min(binary_exponent(x), 1022);
    return {x * power_of_two(-e), e};
  }
  const double normal = x * 0x1p64;  // exact: a subnormal enlarged
  const int e = binary_exponent(normal);
  return {normal * power_of_two(-e), e - 64};
}

// The exponent k of a largest magnitude m (finite, non-zero) such that the normal factor
// power_of_two(-k) brings m to [1, 2): floor(log2 m), clamped to [-1023, 1022] so that the
// factor stays normal (an m of at least 2^1023 then lands in [2, 4), a subnormal m in
// [2^-51, 1)).
inline int scale_exponent(double largest) {
  const int k = binary_exponent(largest);
  return k > 1022 ? 1022 : (k < -1023 ? -1023 : k);
}

// The certain sign of a * 2^ea - b * 2^eb (a, b with their bounds), or nullopt. Otherwise
// the side with the smaller exponent is shrunk (never enlarged: nothing can overflow);
// shrunk by more than 2^-1022 it is at most (|value| + bound) * 2^-1022, a bound around zero.
inline std::optional<int> certain_sign_of_difference(const Filtered& a, long ea, const Filtered& b,
                                                     long eb) {
  using namespace filtered_detail;
  auto shrink = [](const Filtered& x, long by) {
    if (by <= 1022) return scaled(x, power_of_two(static_cast<int>(-by)));
    const double magnitude = (std::fabs(x.value) + x.error) * kInflate;
    return scaled(Filtered(0.0, magnitude), 0x1p-1022);
  };
  if (!std::isfinite(a.value) || !std::isfinite(b.value)) return std::nullopt;
  // Signs that decide alone (a side that is certainly zero, or opposite signs) need no
  // shrinking, which would blur a side far smaller than the other into an uncertain zero.
  const std::optional<int> sa = certain_sign(a);
  const std::optional<int> sb = certain_sign(b);
  if (sa && sb) {
    if (*sb == 0) return *sa;
    if (*sa == 0) return -*sb;
    if (*sa != *sb) return *sa;
  }
  return ea >= eb ? certain_sign(a - shrink(b, ea - eb)) : certain_sign(shrink(a, eb - ea) - b);
}

}  // namespace tents
