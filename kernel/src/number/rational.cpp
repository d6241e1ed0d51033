#include "tents/number/rational.hpp"

#include <boost/multiprecision/gmp.hpp>
#include <cfloat>
#include <cmath>

#include "tents/number/sign.hpp"

namespace tents {

Rational to_rational(double value) {
  return Rational(value);
}  // mpq_set_d is exact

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
  double as_double = 0.0;
  if (exactly_double(value, &as_double) && std::fabs(as_double) < 1e15 &&
      as_double == std::floor(as_double)) {
    return Integer(numerator(value)).str();
  }
  const boost::multiprecision::mpf_float_100 approx(value);
  return approx.str(digits, std::ios_base::fmtflags(0));
}

std::string exact_text(const Rational& value) {
  return value.str();
}

FilterStats& filter_stats() {
  thread_local FilterStats stats;
  return stats;
}

}  // namespace tents
