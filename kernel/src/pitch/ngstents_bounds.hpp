#pragma once
// What the two ngstents rules (ngstents_rules.cpp, ngstents_vol_rule.cpp) share: rigorous
// double intervals for their filters, and the exact largest double below a minimum of
// bounds, each bound enclosed by an interval and decided exactly by its own predicate.

#include <algorithm>
#include <cmath>
#include <span>

#include "largest_true_double.hpp"
#include "tents/number/rational.hpp"

namespace tents::ngstents {

// [lo, hi] with every operation rounded to nearest and then moved one double outward: a
// rounded +, -, *, /, sqrt is off by at most half a unit in the last place (subnormals
// included), so the interval holds the exact result. Whatever cannot be enclosed (0 * inf,
// a denominator that may be zero) is the whole line.
struct Interval {
  double lo = -HUGE_VAL;
  double hi = HUGE_VAL;
};

inline double down(double x) {
  return std::nextafter(x, -HUGE_VAL);
}
inline double up(double x) {
  return std::nextafter(x, HUGE_VAL);
}
inline Interval whole() {
  return {};
}
inline Interval around(double x) {
  return std::isnan(x) ? whole() : Interval{down(x), up(x)};
}
inline Interval point(double x) {
  return {x, x};
}  // an exact double
inline Interval enclose(const Rational& q) {
  return around(nearest_double(q));
}

inline Interval checked(double lo, double hi) {
  if (std::isnan(lo) || std::isnan(hi)) return whole();
  return {down(lo), up(hi)};
}
inline Interval operator+(Interval a, Interval b) {
  return checked(a.lo + b.lo, a.hi + b.hi);
}
inline Interval operator-(Interval a, Interval b) {
  return checked(a.lo - b.hi, a.hi - b.lo);
}
inline Interval operator*(Interval a, Interval b) {
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  for (double x : p) {
    if (std::isnan(x)) return whole();
  }
  return checked(std::min({p[0], p[1], p[2], p[3]}), std::max({p[0], p[1], p[2], p[3]}));
}
// Only for a denominator known positive; the whole line otherwise.
inline Interval operator/(Interval a, Interval b) {
  if (!(b.lo > 0.0)) return whole();
  const double q[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
  for (double x : q) {
    if (std::isnan(x)) return whole();
  }
  return checked(std::min({q[0], q[1], q[2], q[3]}), std::max({q[0], q[1], q[2], q[3]}));
}
// The square root of the non-negative part (callers decide what a negative part means).
inline Interval sqrt_of(Interval a) {
  const double lo = std::max(a.lo, 0.0);
  const double hi = std::max(a.hi, 0.0);
  return {std::max(0.0, down(std::sqrt(lo))), up(std::sqrt(hi))};
}
inline double middle(Interval a) {
  return a.lo / 2 + a.hi / 2;
}

// An enclosure of x 2^e (exact unless the result leaves the normal range).
inline Interval scaled(Interval a, int e) {
  return {down(std::ldexp(a.lo, e)), up(std::ldexp(a.hi, e))};
}

// An enclosure of sqrt(q), q >= 0, tight at any magnitude: q is brought near 1 by an even
// power of two first (exactly, in rationals), so that neither q nor its root need be a
// normal double.
inline Interval enclose_sqrt(const Rational& q) {
  if (q <= 0) return {0.0, 0.0};
  const long bits = static_cast<long>(msb(numerator(q))) - static_cast<long>(msb(denominator(q)));
  const long half = bits / 2;
  Rational near_one = q;
  if (half > 0) {
    near_one /= Rational(Integer(1) << static_cast<unsigned>(2 * half));
  } else if (half < 0) {
    near_one *= Rational(Integer(1) << static_cast<unsigned>(-2 * half));
  }
  return scaled(sqrt_of(enclose(near_one)), static_cast<int>(half));
}

// The largest double t <= min(cap, min over atoms a of max(floor, r_a)), for a floor
// below the cap. Each atom's real bound r_a is enclosed: enclosure(a) gives [lo, hi] with
// lo <= r_a <= hi (lo = hi = +inf: the atom sets no bound); exact(a) returns a predicate
// with pred(t) == (t <= floor or t <= r_a), decided exactly (it may hold prepared exact
// data, built once per atom and only for atoms the enclosures do not rule out).
//
// Why it is exact: the answer starts at H = max(floor, min(cap, min hi_a)), which is >= the
// true answer, and only ever drops to an atom's own exact top; an atom with lo_a >= the
// answer so far cannot lower it, and any other is asked exactly.
template <class Enclosure, class Exact>
double exact_min_floor(int atoms, double floor, double cap, Enclosure&& enclosure, Exact&& exact) {
  double answer = cap;
  for (int a = 0; a < atoms; ++a) answer = std::min(answer, enclosure(a).hi);
  answer = std::max(answer, floor);
  for (int a = 0; a < atoms; ++a) {
    const Interval box = enclosure(a);
    if (box.lo >= answer) continue;
    auto holds = exact(a);
    if (holds(answer)) continue;
    const double from = std::max(floor, box.lo);
    const double below = std::nextafter(answer, -HUGE_VAL);
    // holds(from) is true (from <= floor or from <= lo <= r_a) and holds(answer) is false:
    // the top lies in [from, answer).
    const auto top = largest_true_double(holds, from, std::max(from, below), middle(box));
    answer = top ? *top : from;
  }
  return answer;
}

}  // namespace tents::ngstents
