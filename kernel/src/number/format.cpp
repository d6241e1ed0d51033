#include "tents/number/format.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "tents/number/parse.hpp"
#include "tents/number/rational.hpp"

namespace tents {

std::string exact_decimal(double value) {
  if (!std::isfinite(value)) throw std::domain_error("exact_decimal: the value is not finite");
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string shortest(buffer, result.ptr);
  const auto reread = parse_rational(shortest);
  if (reread && *reread == Rational(value)) return shortest;

  // value = mantissa * 2^exponent with an integer mantissa; for exponent < 0 it is
  // mantissa * 5^-exponent / 10^-exponent, a finite decimal.
  int binary_exponent = 0;
  const double fraction = std::frexp(std::fabs(value), &binary_exponent);
  auto mantissa = static_cast<long long>(std::ldexp(fraction, 53));
  long exponent = binary_exponent - 53;
  while (mantissa % 2 == 0 && mantissa != 0) {
    mantissa /= 2;
    ++exponent;
  }
  std::string sign = value < 0 ? "-" : "";
  if (exponent >= 0) {
    Integer integer(mantissa);
    integer <<= static_cast<unsigned>(exponent);
    return sign + integer.str();
  }
  Integer scaled(mantissa);
  Integer five(1);
  mpz_ui_pow_ui(five.backend().data(), 5, static_cast<unsigned long>(-exponent));
  scaled *= five;
  std::string digits = scaled.str();
  const auto places = static_cast<std::size_t>(-exponent);
  if (places < 80) {
    if (digits.size() <= places) digits.insert(0, places - digits.size() + 1, '0');
    digits.insert(digits.size() - places, ".");
    return sign + digits;
  }
  return sign + digits + "e-" + std::to_string(places);
}

}  // namespace tents
