#include "tents/number/rational.hpp"

#include <boost/multiprecision/gmp.hpp>
#include <cfloat>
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
  const Rational magnitude = abs(value);
  const double sign = value.sign() < 0 ? -1.0 : 1.0;
  // Beyond DBL_MAX + half an ulp everything rounds to infinity.
  static const Rational overflow = Rational(DBL_MAX) + Rational(std::ldexp(1.0, 970));
  if (magnitude >= overflow) return sign * HUGE_VAL;
  double low = mpq_get_d(magnitude.backend().data());  // truncates toward zero
  if (low > DBL_MAX) low = DBL_MAX;
  const double high = std::nextafter(low, HUGE_VAL);
  const Rational to_low = magnitude - Rational(low);
  if (to_low.is_zero() || !std::isfinite(high)) return sign * low;
  const Rational to_high = Rational(high) - magnitude;
  if (to_low < to_high) return sign * low;
  if (to_high < to_low) return sign * high;
  // A tie goes to the double with an even last mantissa bit.
  int exponent = 0;
  const double mantissa = std::frexp(low, &exponent);
  const auto bits = static_cast<long long>(std::ldexp(mantissa, 53));
  return sign * ((bits % 2 == 0) ? low : high);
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
      return out + text + std::string(static_cast<std::size_t>(exponent + 1 - static_cast<long>(text.size())), '0');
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
