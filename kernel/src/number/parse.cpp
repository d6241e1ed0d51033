#include "tents/number/parse.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <system_error>

namespace tents {
namespace {

constexpr long kMaxExponent = 5000;

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// Boost reads a leading 0 as an octal prefix: digits are passed on without leading zeros.
Integer integer_from_digits(const std::string& digits) {
  std::size_t first = 0;
  const bool negative = !digits.empty() && digits[0] == '-';
  if (negative) first = 1;
  while (first + 1 < digits.size() && digits[first] == '0') ++first;
  Integer value(digits.substr(first));
  return negative ? Integer(-value) : value;
}

// Scans [+-]digits[.digits][(e|E)[+-]digits]; fills the integer digits, the exponent of ten
// to apply, and the sign. Returns false unless the whole text matches.
bool scan_decimal(std::string_view text, std::string* digits, long* exponent, bool* negative) {
  std::size_t i = 0;
  *negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) *negative = text[i++] == '-';
  std::size_t mantissa_digits = 0;
  digits->clear();
  long fraction_digits = 0;
  while (i < text.size() && is_digit(text[i])) {
    digits->push_back(text[i++]);
    ++mantissa_digits;
  }
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && is_digit(text[i])) {
      digits->push_back(text[i++]);
      ++mantissa_digits;
      ++fraction_digits;
    }
  }
  if (mantissa_digits == 0) return false;
  long exp = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) exp_negative = text[i++] == '-';
    std::size_t exp_digits = 0;
    while (i < text.size() && is_digit(text[i])) {
      if (exp < 10 * kMaxExponent) exp = exp * 10 + (text[i] - '0');
      ++i;
      ++exp_digits;
    }
    if (exp_digits == 0) return false;
    if (exp_negative) exp = -exp;
  }
  if (i != text.size()) return false;
  *exponent = exp - fraction_digits;
  return *exponent >= -kMaxExponent - static_cast<long>(text.size()) && *exponent <= kMaxExponent;
}

bool scan_integer(std::string_view text, bool allow_sign, std::string* digits) {
  std::size_t i = 0;
  digits->clear();
  if (allow_sign && i < text.size() && (text[i] == '+' || text[i] == '-')) {
    if (text[i] == '-') digits->push_back('-');
    ++i;
  }
  const std::size_t first = i;
  while (i < text.size() && is_digit(text[i])) digits->push_back(text[i++]);
  return i == text.size() && i > first;
}

}  // namespace

std::optional<Rational> parse_rational(std::string_view text) {
  const std::size_t slash = text.find('/');
  if (slash != std::string_view::npos) {
    std::string num_digits;
    std::string den_digits;
    if (!scan_integer(text.substr(0, slash), true, &num_digits) ||
        !scan_integer(text.substr(slash + 1), false, &den_digits)) {
      return std::nullopt;
    }
    const Integer den = integer_from_digits(den_digits);
    if (den.is_zero()) return std::nullopt;
    return Rational(integer_from_digits(num_digits), den);
  }
  std::string digits;
  long exponent = 0;
  bool negative = false;
  if (!scan_decimal(text, &digits, &exponent, &negative)) return std::nullopt;
  Integer mantissa = integer_from_digits(digits);
  if (negative) mantissa = -mantissa;
  if (mantissa.is_zero()) return Rational(0);
  Integer power(1);
  mpz_ui_pow_ui(power.backend().data(), 10, static_cast<unsigned long>(std::labs(exponent)));
  if (exponent >= 0) return Rational(mantissa * power);
  return Rational(mantissa, power);
}

std::optional<double> parse_double(std::string_view text) {
  if (text.find('/') == std::string_view::npos) {
    std::string digits;
    long exponent = 0;
    bool negative = false;
    if (!scan_decimal(text, &digits, &exponent, &negative)) return std::nullopt;
    // std::from_chars rounds correctly to nearest and, unlike strtod, ignores the locale
    // (under a locale with a decimal comma strtod reads "1.5" as 1 and stops at the point).
    // It takes no leading '+'. Its end pointer must reach the end of the text.
    const std::string_view number = text.front() == '+' ? text.substr(1) : text;
    double value = 0.0;
    const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), value);
    if (error == std::errc() && end == number.data() + number.size()) {
      if (!std::isfinite(value)) return std::nullopt;
      return value;
    }
    // Out of range, above (rejected below) or below the doubles (the nearest double is 0
    // or a subnormal, as for any other number): the exact value decides.
    if (error != std::errc::result_out_of_range) return std::nullopt;
  }
  const auto exact = parse_rational(text);
  if (!exact) return std::nullopt;
  const double value = nearest_double(*exact);
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace tents
