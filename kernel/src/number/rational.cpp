#include "tents/number/rational.hpp"

#include <algorithm>
#include <boost/multiprecision/gmp.hpp>
#include <cmath>
#include <stdexcept>

#include "tents/number/sign.hpp"

namespace tents {

Rational to_rational(double value) {
  // NaN and infinity are not rationals; GMP would trap (SIGFPE) or invent a value.
  if (!std::isfinite(value)) throw std::domain_error("to_rational: the value is not finite");
  return Rational(value);  // mpq_set_d is exact
}

double nearest_double(const Rational& value) {
  if (value.is_zero()) return 0.0;
  const double sign = value.sign() < 0 ? -1.0 : 1.0;
  const Integer num = abs(numerator(value));
  const Integer& den = denominator(value);
  // e with 2^e <= |value| < 2^(e+1): the bit lengths give e or e + 1, so the far ranges are
  // decided before any shift by it.
  long e = static_cast<long>(msb(num)) - static_cast<long>(msb(den));
  if (e > 1024) return sign * HUGE_VAL;
  if (e < -1076) return sign * 0.0;  // below a quarter of the smallest subnormal
  if (e >= 0 ? num < Integer(den << static_cast<unsigned>(e))
             : Integer(num << static_cast<unsigned>(-e)) < den) {
    --e;
  }
  if (e > 1023) return sign * HUGE_VAL;
  // The grid the result lives on: 53 significant bits for normal numbers, but a fixed
  // spacing of 2^-1074 below 2^-1022. Rounding at this unit (and not at the 53rd bit of a
  // renormalised value) is what puts subnormal ties on the even subnormal.
  const long unit = std::max(e - 52, -1074L);
  Integer scaled_num = num;
  Integer scaled_den = den;
  if (unit < 0) {
    scaled_num <<= static_cast<unsigned>(-unit);
  } else {
    scaled_den <<= static_cast<unsigned>(unit);
  }
  Integer q;
  Integer r;
  divide_qr(scaled_num, scaled_den, q, r);
  const int half = Integer(2 * r).compare(scaled_den);  // r against half the divisor
  if (half > 0 || (half == 0 && bit_test(q, 0))) ++q;
  // q <= 2^53 is exact as a double; ldexp is exact on the grid and gives infinity when the
  // rounding carries past DBL_MAX (a tie above DBL_MAX goes to the even 2^1024: infinity).
  return sign * std::ldexp(q.convert_to<double>(), static_cast<int>(unit));
}

bool exactly_double(const Rational& value, double* out) {
  const double nearest = nearest_double(value);
  if (!std::isfinite(nearest) || Rational(nearest) != value) return false;
  if (out != nullptr) *out = nearest;
  return true;
}

std::string approximate_decimal(const Rational& value, int digits) {
  if (value.is_zero()) return "0";
  // Integer arithmetic only: Boost's float-to-string trips GCC 12's -Wrestrict at -O3.
  const Integer num = abs(numerator(value));
  const Integer den = denominator(value);
  // Decimal exponent estimate from the bit lengths, corrected below.
  const long bits = static_cast<long>(msb(num)) - static_cast<long>(msb(den));
  long exponent = static_cast<long>(std::floor(static_cast<double>(bits) * 0.30102999566398120));
  auto scaled_digits = [&](long e) {
    // round(|value| * 10^(digits - 1 - e)) as an integer
    const long shift = digits - 1 - e;
    Integer ten(1);
    mpz_ui_pow_ui(ten.backend().data(), 10, static_cast<unsigned long>(std::labs(shift)));
    Integer n = shift >= 0 ? Integer(num * ten) : num;
    Integer d = shift >= 0 ? den : Integer(den * ten);
    return Integer((2 * n + d) / (2 * d));
  };
  Integer mantissa = scaled_digits(exponent);
  Integer limit(1);
  mpz_ui_pow_ui(limit.backend().data(), 10, static_cast<unsigned long>(digits));
  while (mantissa >= limit) mantissa = scaled_digits(++exponent);
  while (mantissa * 10 < limit) mantissa = scaled_digits(--exponent);
  std::string text = mantissa.str();
  while (text.size() > 1 && text.back() == '0') text.pop_back();
  std::string out = value.sign() < 0 ? "-" : "";
  if (exponent >= 0 && exponent < digits) {
    // plain notation: ddd.ddd
    if (static_cast<long>(text.size()) <= exponent + 1) {
      return out + text +
             std::string(static_cast<std::size_t>(exponent + 1 - static_cast<long>(text.size())),
                         '0');
    }
    return out + text.substr(0, static_cast<std::size_t>(exponent + 1)) + "." +
           text.substr(static_cast<std::size_t>(exponent + 1));
  }
  if (exponent < 0 && exponent > -5) {
    return out + "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + text;
  }
  out += text.substr(0, 1);
  if (text.size() > 1) out += "." + text.substr(1);
  return out + "e" + std::to_string(exponent);
}

std::string exact_text(const Rational& value) {
  return value.str();
}

FilterStats& filter_stats() {
  thread_local FilterStats stats;
  return stats;
}

}  // namespace tents
