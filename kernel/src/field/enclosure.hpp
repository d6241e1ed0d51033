#pragma once
// Rigorous enclosures of pi, sin and cos at rational arguments, and the doubles on either
// side of a rational: what the named fields need where a value cannot be computed exactly,
// so that every bound lands on the safe side. A few microseconds per evaluation.

#include "tents/number/rational.hpp"

namespace tents::field_detail {

// An interval [lo, hi] of rationals known to contain a real number.
struct Enclosure {
  Rational lo;
  Rational hi;
};

Integer floor_of(const Rational& x);
// 2^e, exactly.
Rational power_of_two(long e);

// sin x and cos x (exact at x = 0).
Enclosure sin_enclosure(const Rational& x);
Enclosure cos_enclosure(const Rational& x);
// sin(2 pi r): r reduced modulo 1 exactly (no precision lost to a large r), the quarter
// turns exact.
Enclosure sin_two_pi_enclosure(const Rational& r);

Enclosure times(const Enclosure& a, const Enclosure& b);
Enclosure plus(const Enclosure& a, const Enclosure& b);
Enclosure scaled(const Rational& c, const Enclosure& a);

// The largest double <= x (-infinity below -DBL_MAX) and the smallest double >= x
// (+infinity above DBL_MAX).
double double_below(const Rational& x);
double double_above(const Rational& x);

}  // namespace tents::field_detail
