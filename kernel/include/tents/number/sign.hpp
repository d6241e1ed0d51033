#pragma once
// Signs of exact numbers, so that a predicate template can end with the same call for
// every number type.

#include "tents/number/double_word.hpp"
#include "tents/number/dyadic.hpp"
#include "tents/number/filtered.hpp"
#include "tents/number/rational.hpp"

namespace tents {

inline int exact_sign(const Rational& x) {
  return x.sign();
}

// Lifting a double input into a predicate's number type.
template <class Number>
Number lift(double v);
template <>
inline double lift<double>(double v) {
  return v;
}
template <>
inline Filtered lift<Filtered>(double v) {
  return Filtered(v);
}
template <>
inline DoubleWord lift<DoubleWord>(double v) {
  return DoubleWord(v);
}
template <>
inline Dyadic lift<Dyadic>(double v) {
  return Dyadic(v);
}
template <>
inline Rational lift<Rational>(double v) {
  return to_rational(v);
}

// Statistics of the filter, for benchmarks and reports: how many decisions needed the
// exact fallback. Thread-local counters, cheap to bump. decided_by_filter + needed_exact is
// every decision on double inputs; the filters are Filtered and, after it, DoubleWord.
struct FilterStats {
  unsigned long long decided_by_filter = 0;  // by a filter: no exact arithmetic
  unsigned long long needed_exact = 0;       // decided by the exact stages (dyadic or rational)
  unsigned long long needed_rational = 0;    // of those, the dyadic stage overflowed
  unsigned long long decided_by_double_word = 0;  // of decided_by_filter, the second filter's
};
FilterStats& filter_stats();

}  // namespace tents
