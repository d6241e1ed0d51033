#pragma once
// A double-word number (hi + lo, about 106 bits) with a rigorous bound on its distance to the
// exact value of the expression that produced it: the second stage of the exact predicates,
// between Filtered (53 bits, running error) and Dyadic (exact). A decision that sits at the
// last bit of a double (an apex probe next to the root of a face's margin) is out of
// Filtered's reach but some 2^50 times above this stage's bound, so it ends here instead of
// in Dyadic's limb arithmetic.
//
// Model: IEEE binary64, round to nearest, each operation rounded separately (-ffp-contract=off:
// no FMA, so the exact product is Dekker's, with Veltkamp's split). Every rounding obeys
// fl(x) = x (1 + d) + e with |d| <= u = 2^-53 and |e| <= eta = 2^-1075, e = 0 for sums
// (Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed., section 2.2 and 2.1:
// sums and differences with a subnormal result are exact); |x - fl(x)| <= u |fl(x)| also
// holds for sums. The error-free transforms used:
//   two_sum (Knuth, TAOCP vol. 2, 4.2.2, Thm B; Moller): s + t = a + b exactly for any finite
//     a, b whose sum does not overflow, subnormals included;
//   two_product (Dekker 1971, with Veltkamp's split; the conditions as in Boldo, "Pitfalls of a
//     full floating-point proof", IJCAR 2006): p + t = a b exactly when |a|, |b| <= 2^990 (no
//     overflow in the split), |a|, |b| >= 2^-1000 (the split sees no subnormal) and |a b| lies
//     in [2^-900, 2^900] (no underflow in the partial products, whose lowest bits lie near
//     |a b| 2^-106; no overflow).
// Outside those ranges a product is given a crude magnitude bound (or an infinite one), so the
// number stays sound and the sign merely uncertain.
//
// The bounds are this file's own running error analysis (absolute, so that cancellation is
// harmless), not the relative double-word bounds of Joldes, Muller and Popescu (ACM TOMS 44(2),
// 2017), which do not survive the cancellation a sign test is about. Each bound is a sum of at
// most 12 non-negative floating-point terms, each computed with at most 3 roundings; the factor
// 1 + 2^-46 covers that (every rounding of the bound loses at most a factor 1 + u, and
// (1 + u)^48 < 1 + 2^-46), and kTiny = 2^-1060 covers every underflow of a bound's term or of a
// rounded partial product (at most 16 of eta = 2^-1075 each, far less than 2^-1060).

#include <cmath>
#include <optional>

namespace tents {

struct DoubleWord {
  double hi = 0.0;
  double lo = 0.0;     // |lo| <= u |hi| after every operation (the sum is renormalised)
  double error = 0.0;  // |exact - (hi + lo)| <= error, hi + lo taken exactly

  DoubleWord() = default;
  DoubleWord(double v) : hi(v) {}  // NOLINT: doubles are exact inputs
  DoubleWord(double h, double l, double e) : hi(h), lo(l), error(e) {}
};

namespace double_word_detail {

inline constexpr double kUnitRoundoff = 0x1p-53;
inline constexpr double kTiny = 0x1p-1060;
inline constexpr double kInflate = 1.0 + 0x1p-46;
inline constexpr double kSplitter = 0x1p27 + 1.0;  // Veltkamp: 2^ceil(53/2) + 1

struct Pair {
  double high;
  double low;
};

inline Pair two_sum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

inline Pair split(double a) {
  const double c = kSplitter * a;
  const double high = c - (c - a);
  return {high, a - high};
}

inline Pair two_product(double a, double b) {
  const double p = a * b;
  const Pair x = split(a);
  const Pair y = split(b);
  const double t = ((x.high * y.high - p) + x.high * y.low + x.low * y.high) + x.low * y.low;
  return {p, t};
}

inline bool exactly_zero(const DoubleWord& x) {
  return x.hi == 0.0 && x.lo == 0.0 && x.error == 0.0;
}

// |exact| <= magnitude(x), in floating point (the caller inflates).
inline double magnitude(const DoubleWord& x) {
  return (std::fabs(x.hi) + std::fabs(x.lo)) + x.error;
}

}  // namespace double_word_detail

// hi + lo = (a.hi + b.hi) + fl(e + fl(a.lo + b.lo)) exactly, e the error of the leading sum;
// the two roundings are at most u |fl(a.lo + b.lo)| and u |fl(e + ...)|, none when both low
// parts are zero (then the sum of the high parts is exact).
inline DoubleWord operator+(const DoubleWord& a, const DoubleWord& b) {
  using namespace double_word_detail;
  const Pair s = two_sum(a.hi, b.hi);
  const double t = a.lo + b.lo;
  const double e = s.low + t;
  const Pair r = two_sum(s.high, e);
  double bound = a.error + b.error;
  if (a.lo != 0.0 || b.lo != 0.0) bound += kUnitRoundoff * (std::fabs(t) + std::fabs(e)) + kTiny;
  return {r.high, r.low, bound * kInflate};
}
inline DoubleWord operator-(const DoubleWord& a) {
  return {-a.hi, -a.lo, a.error};
}
inline DoubleWord operator-(const DoubleWord& a, const DoubleWord& b) {
  return a + (-b);
}

// With a = ah + al + da, b = bh + bl + db (|da| <= a.error, |db| <= b.error):
// a b = ah bh + (ah bl + al bh) + al bl + (ah + al) db + da (bh + bl) + da db. ah bh is
// exact (two_product), ah bl and al bh are rounded (u |.| + eta each), so is their sum and
// its sum with the product's low part; al bl is left out whole (|al bl| <= u^2 |ah bh|).
inline DoubleWord operator*(const DoubleWord& a, const DoubleWord& b) {
  using namespace double_word_detail;
  // An exactly zero factor gives an exactly zero product when the other is finite; a NaN or
  // infinite factor falls through to a non-finite bound (no sign certain).
  if ((exactly_zero(a) && std::isfinite(b.hi)) || (exactly_zero(b) && std::isfinite(a.hi))) {
    return {};
  }
  const double p = a.hi * b.hi;
  const double ap = std::fabs(p);
  const double aa = std::fabs(a.hi);
  const double ab = std::fabs(b.hi);
  if (!(ap >= 0x1p-900 && ap <= 0x1p900 && aa <= 0x1p990 && ab <= 0x1p990 && aa >= 0x1p-1000 &&
        ab >= 0x1p-1000)) {
    // Out of two_product's range: |a b| <= magnitude(a) magnitude(b), around zero. An
    // overflow makes the bound infinite, a NaN makes it NaN: no sign is then certain.
    const double m = magnitude(a) * magnitude(b);
    return {0.0, 0.0, (m + kTiny) * kInflate};
  }
  const Pair prod = two_product(a.hi, b.hi);
  const double c1 = a.hi * b.lo;
  const double c2 = a.lo * b.hi;
  const double c = c1 + c2;
  const double e = prod.low + c;
  const Pair r = two_sum(prod.high, e);
  const double rounding =
      kUnitRoundoff * (((std::fabs(c1) + std::fabs(c2)) + std::fabs(c)) + std::fabs(e));
  const double dropped = std::fabs(a.lo) * std::fabs(b.lo);
  const double propagated = (std::fabs(a.hi) + std::fabs(a.lo)) * b.error +
                            a.error * (std::fabs(b.hi) + std::fabs(b.lo)) + a.error * b.error;
  return {r.high, r.low, ((rounding + dropped) + (propagated + kTiny)) * kInflate};
}

inline DoubleWord& operator+=(DoubleWord& a, const DoubleWord& b) {
  return a = a + b;
}
inline DoubleWord& operator-=(DoubleWord& a, const DoubleWord& b) {
  return a = a - b;
}
inline DoubleWord& operator*=(DoubleWord& a, const DoubleWord& b) {
  return a = a * b;
}

// The sign of the exact value when the bound makes it certain, else nullopt (NaN, overflow).
// After every operation |lo| <= u |hi| (two_sum renormalises), so |hi + lo| >= |hi| (1 - u),
// which exceeds the bound when |hi| / 2 does (halving is exact but for subnormals, where it
// rounds by at most 2^-1075 and |hi| (1 - u) >= |hi| / 2 + 2^-1075 still holds). The factor
// 2 costs nothing: a decision this stage exists for clears its bound by some 2^45.
inline std::optional<int> certain_sign(const DoubleWord& x) {
  if (0.5 * std::fabs(x.hi) > x.error) return x.hi > 0.0 ? 1 : -1;
  if (x.hi == 0.0 && x.lo == 0.0 && x.error == 0.0) return 0;
  return std::nullopt;
}

// x * factor for factor = power_of_two(k) (filtered.hpp), with a bound that still holds.
// Exact unless a part falls below the normal range (each such part rounds by at most
// 2^-1075: the low part is then folded into the bound, and 2^-1072 more covers the three
// roundings) or overflows (the bound is then infinite: no sign is certain).
inline DoubleWord scaled(const DoubleWord& x, double factor) {
  using namespace double_word_detail;
  constexpr double kSmallestNormal = 0x1p-1022;
  DoubleWord r{x.hi * factor, x.lo * factor, x.error * factor};
  // <=, not <: a product just below 2^-1022 can round (a tie, to even) onto 2^-1022
  // itself (proofs/gappa/DoubleWord.v, dw_scaled_strict_test_unsound).
  const bool rounded = (x.hi != 0.0 && std::fabs(r.hi) <= kSmallestNormal) ||
                       (x.lo != 0.0 && std::fabs(r.lo) <= kSmallestNormal) ||
                       (x.error != 0.0 && r.error <= kSmallestNormal);
  if (rounded) r = {r.hi, 0.0, ((r.error + std::fabs(r.lo)) + 0x1p-1072) * kInflate};
  if (!std::isfinite(r.hi) || !std::isfinite(r.lo)) r.error = HUGE_VAL;
  return r;
}

// The certain sign of a * 2^ea - b * 2^eb, or nullopt: as Filtered's (filtered.hpp), the
// side with the smaller exponent shrunk, never enlarged.
inline std::optional<int> certain_sign_of_difference(const DoubleWord& a, long ea,
                                                     const DoubleWord& b, long eb) {
  using namespace double_word_detail;
  auto shrink = [](const DoubleWord& x, long by) {
    if (by <= 1022) return scaled(x, std::ldexp(1.0, static_cast<int>(-by)));
    return scaled(DoubleWord(0.0, 0.0, magnitude(x) * kInflate), 0x1p-1022);
  };
  if (!std::isfinite(a.hi) || !std::isfinite(b.hi)) return std::nullopt;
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
