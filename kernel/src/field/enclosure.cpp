#include "enclosure.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace tents::field_detail {

Integer floor_of(const Rational& x) {
  const Integer n = numerator(x), d = denominator(x);  // d > 0
  return n >= 0 ? Integer(n / d) : Integer(-((-n + d - 1) / d));
}

Rational power_of_two(long e) {
  const Integer p = Integer(1) << static_cast<unsigned>(std::labs(e));
  return e >= 0 ? Rational(p) : Rational(Integer(1), p);
}

namespace {

// Fixed point: every truncation below is bounded, so each enclosure is rigorous.

// Bits of the integer part of |x| (0 when |x| < 1).
long integer_bits(const Rational& x) {
  const Integer i = abs(floor_of(abs(Rational(x))));
  return i == 0 ? 0 : static_cast<long>(msb(i)) + 1;
}

// atan(1/m) 2^p as a sum S of truncated terms with |S - atan(1/m) 2^p| < *error. The powers
// p_k = floor(2^p / m^(2k+1)) are short by < 2 (each floor loses < 1, and earlier losses
// shrink by m^2), the terms floor(p_k / (2k+1)) by < 3, and the series is alternating with
// decreasing terms, so what is left after the last non-zero power is below 2.
Integer atan_inverse(long m, long p, Integer* error) {
  const Integer m2 = Integer(m) * m;
  Integer power = (Integer(1) << static_cast<unsigned>(p)) / m, sum = 0;
  long terms = 0;
  for (long k = 0; power != 0; ++k, ++terms) {
    const Integer term = power / (2 * k + 1);
    sum += k % 2 == 0 ? term : Integer(-term);
    power /= m2;
  }
  *error = Integer(3 * terms + 2);
  return sum;
}

// pi within 2^-bits (about), by Machin's pi = 16 atan(1/5) - 4 atan(1/239); kept for the
// largest precision asked so far (per thread: the pitcher may evaluate fields in parallel).
const Enclosure& pi_enclosure(long bits) {
  thread_local long cached_bits = 0;
  thread_local Enclosure cached;
  if (bits <= cached_bits) return cached;
  const long p = bits + 16;
  Integer e5, e239;
  const Integer a5 = atan_inverse(5, p, &e5), a239 = atan_inverse(239, p, &e239);
  const Integer sum = 16 * a5 - 4 * a239, error = 16 * e5 + 4 * e239;
  const Rational unit = power_of_two(-p);
  cached = {Rational(sum - error) * unit, Rational(sum + error) * unit};
  cached_bits = bits;
  return cached;
}

constexpr long kSeriesBits = 128;

// sin (odd = true) or cos over [x.lo, x.hi], |x| <= 4 and x.hi - x.lo tiny: the series at
// X / 2^Q (Q = kSeriesBits, X = x's midpoint truncated: off by < 1 unit), each term from the
// last by one truncated division (off by < 1 unit more, and earlier errors shrink by
// x^2 / ((2k+2)(2k+3)) or x^2 / ((2k+1)(2k+2)), which keeps every term within 3 units); stop
// at the first term 0 after the third, when the terms decrease and alternate: the tail is
// below 3 units. sin and cos are 1-Lipschitz: the half-width and the midpoint's truncation
// add to the error.
Enclosure series(const Enclosure& x, bool odd) {
  const Rational mid = (x.lo + x.hi) / 2, half = (x.hi - x.lo) / 2;
  const Rational scale = power_of_two(kSeriesBits);
  const Rational scaled_mid = mid * scale;
  const Integer big = numerator(scaled_mid) / denominator(scaled_mid);
  const Integer x2 = big * big;
  const Integer shift = Integer(1) << static_cast<unsigned>(2 * kSeriesBits);
  Integer term = odd ? big : Integer(Integer(1) << static_cast<unsigned>(kSeriesBits));
  Integer sum = term;
  long k = 0;
  for (; k < 3 || term != 0; ++k) {
    const long d = odd ? (2 * k + 2) * (2 * k + 3) : (2 * k + 1) * (2 * k + 2);
    term = -(term * x2 / (shift * d));
    sum += term;
  }
  const Rational error = Rational(4 * (k + 2)) / scale + half;
  const Rational value = Rational(sum) / scale;
  return {std::max(Rational(value - error), Rational(-1)),
          std::min(Rational(value + error), Rational(1))};
}

// x - 2 pi k for an integer k, as an interval (pi is an interval), |result| <= pi + tiny.
Enclosure reduce(const Rational& x) {
  const Enclosure& pi = pi_enclosure(120 + integer_bits(x));
  const Integer k = floor_of(x / (2 * pi.lo) + Rational(1, 2));
  const Rational a = x - 2 * Rational(k) * pi.lo, b = x - 2 * Rational(k) * pi.hi;
  return a <= b ? Enclosure{a, b} : Enclosure{b, a};
}

}  // namespace

Enclosure sin_enclosure(const Rational& x) {
  if (x == 0) return {Rational(0), Rational(0)};
  return series(reduce(x), true);
}

Enclosure cos_enclosure(const Rational& x) {
  if (x == 0) return {Rational(1), Rational(1)};
  return series(reduce(x), false);
}

Enclosure sin_two_pi_enclosure(const Rational& r) {
  const Rational f = r - Rational(floor_of(r + Rational(1, 2)));  // in [-1/2, 1/2)
  if (f == 0 || f == Rational(-1, 2)) return {Rational(0), Rational(0)};
  if (f == Rational(1, 4)) return {Rational(1), Rational(1)};
  if (f == Rational(-1, 4)) return {Rational(-1), Rational(-1)};
  const Enclosure& pi = pi_enclosure(140);
  const Rational a = 2 * f * pi.lo, b = 2 * f * pi.hi;
  return series(a <= b ? Enclosure{a, b} : Enclosure{b, a}, true);
}

Enclosure times(const Enclosure& a, const Enclosure& b) {
  const Rational p[] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}

Enclosure plus(const Enclosure& a, const Enclosure& b) {
  return {a.lo + b.lo, a.hi + b.hi};
}

Enclosure scaled(const Rational& c, const Enclosure& a) {
  return c >= 0 ? Enclosure{c * a.lo, c * a.hi} : Enclosure{c * a.hi, c * a.lo};
}

// nearest_double is within half an ulp (or infinite past DBL_MAX): one step corrects it.
double double_below(const Rational& x) {
  const double d = nearest_double(x);
  if (d == HUGE_VAL) return DBL_MAX;
  if (d == -HUGE_VAL) return -HUGE_VAL;
  return to_rational(d) > x ? std::nextafter(d, -HUGE_VAL) : d;
}

double double_above(const Rational& x) {
  const double d = nearest_double(x);
  if (d == -HUGE_VAL) return -DBL_MAX;
  if (d == HUGE_VAL) return HUGE_VAL;
  return to_rational(d) < x ? std::nextafter(d, HUGE_VAL) : d;
}

}  // namespace tents::field_detail
