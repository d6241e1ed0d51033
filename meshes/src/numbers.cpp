#include "numbers.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include "tents/number/error.hpp"
#include "tents/number/format.hpp"
#include "tents/number/parse.hpp"

namespace tents::detail {
namespace {

std::string lowercase(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool spells_nan(std::string_view token) {
  std::string lower = lowercase(token);
  if (!lower.empty() && (lower[0] == '+' || lower[0] == '-')) lower.erase(0, 1);
  return lower.rfind("nan", 0) == 0;  // nan, nan(...), -nan as printf writes them
}

bool spells_infinity(std::string_view token) {
  std::string lower = lowercase(token);
  if (!lower.empty() && (lower[0] == '+' || lower[0] == '-')) lower.erase(0, 1);
  return lower == "inf" || lower == "infinity" || lower == "1.#inf";
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Multiplies by 5^k; false when the product leaves the 64 bits.
bool times_power_of_five(std::uint64_t* x, long k) {
  for (long i = 0; i < k; ++i) {
    if (*x > std::numeric_limits<std::uint64_t>::max() / 5) return false;
    *x *= 5;
  }
  return true;
}

}  // namespace

std::optional<Rational> parse_hex_float(std::string_view token, const std::string& file,
                                        long line) {
  std::size_t i = 0;
  const bool negative = !token.empty() && token[0] == '-';
  if (!token.empty() && (token[0] == '-' || token[0] == '+')) i = 1;
  if (token.size() < i + 2 || token[i] != '0' || (token[i + 1] != 'x' && token[i + 1] != 'X')) {
    return std::nullopt;
  }
  i += 2;
  const auto bad = [&](const std::string& why) -> InputError {
    return InputError(file, line,
                      "bad hexadecimal float " + quoted(token) + ": " + why +
                          " (expected [+-]0xH.HHH[p[+-]D], as strtod reads it)");
  };
  std::string digits;  // significant hex digits, leading zeros dropped
  long long fraction_digits = 0;
  bool any_digit = false;
  for (; i < token.size() && hex_digit(token[i]) >= 0; ++i) {
    any_digit = true;
    if (!digits.empty() || token[i] != '0') digits.push_back(token[i]);
  }
  if (i < token.size() && token[i] == '.') {
    for (++i; i < token.size() && hex_digit(token[i]) >= 0; ++i) {
      any_digit = true;
      ++fraction_digits;
      if (!digits.empty() || token[i] != '0') digits.push_back(token[i]);
    }
  }
  if (!any_digit) throw bad("no hexadecimal digits");
  long long exponent = 0;
  if (i < token.size() && (token[i] == 'p' || token[i] == 'P')) {
    ++i;
    bool exponent_negative = false;
    if (i < token.size() && (token[i] == '+' || token[i] == '-')) {
      exponent_negative = token[i] == '-';
      ++i;
    }
    const std::size_t first = i;
    for (; i < token.size() && token[i] >= '0' && token[i] <= '9'; ++i) {
      // Far beyond any double; capped so that the arithmetic below cannot overflow.
      if (exponent < 100000000) exponent = exponent * 10 + (token[i] - '0');
    }
    if (i == first) throw bad("no digits in the exponent");
    if (exponent_negative) exponent = -exponent;
  }
  if (i != token.size()) throw bad("unexpected " + quoted(token.substr(i, 1)));
  if (digits.empty()) return Rational(0);
  // value = M * 2^e with M the integer the significant digits spell.
  const long long e = exponent - 4 * fraction_digits;
  int top_bits = 0;  // of the leading (non-zero) digit
  for (int top = hex_digit(digits[0]); top > 0; top >>= 1) ++top_bits;
  const long long bits = 4 * static_cast<long long>(digits.size() - 1) + top_bits;
  const long long leading = bits - 1 + e;  // 2^leading <= |value| < 2^(leading + 1)
  if (leading >= 1024) {
    throw InputError(file, line,
                     "hexadecimal float " + quoted(token) + " overflows (|x| >= 2^1024)");
  }
  if (leading < -1074) {
    throw InputError(file, line,
                     "hexadecimal float " + quoted(token) +
                         " underflows (0 < |x| < 2^-1074, below every double)");
  }
  if (digits.size() <= 13 && leading >= -1022) {
    // At most 52 bits and a normal exponent: a double holds the value exactly.
    std::uint64_t mantissa = 0;
    for (const char c : digits) mantissa = mantissa * 16 + static_cast<std::uint64_t>(hex_digit(c));
    const double value = std::ldexp(static_cast<double>(mantissa), static_cast<int>(e));
    return Rational(negative ? -value : value);
  }
  Integer mantissa;
  mpz_set_str(mantissa.backend().data(), digits.c_str(), 16);
  if (negative) mantissa = -mantissa;
  if (e >= 0) {
    mantissa <<= static_cast<unsigned>(e);
    return Rational(mantissa);
  }
  Integer denominator(1);
  denominator <<= static_cast<unsigned>(-e);
  return Rational(mantissa, denominator);
}

bool shortest_is_exact(double value, std::string_view text) {
  if (value == 0.0) return true;
  // The text is D * 10^k with D an integer without trailing zeros.
  std::uint64_t d = 0;
  long k = 0;
  int significant = 0;
  bool after_point = false;
  std::size_t i = 0;
  if (i < text.size() && text[i] == '-') ++i;
  for (; i < text.size() && text[i] != 'e'; ++i) {
    const char c = text[i];
    if (c == '.') {
      after_point = true;
      continue;
    }
    if (d == 0 && c == '0') {
      if (after_point) --k;
      continue;
    }
    // Only a large integer printed in full (fixed notation is shorter than scientific for
    // up to 22 digits) has this many digits: rare, decided by rationals.
    if (significant == 19) return *parse_rational(text) == Rational(value);
    d = d * 10 + static_cast<std::uint64_t>(c - '0');
    ++significant;
    if (after_point) --k;
  }
  if (i < text.size()) {
    int exponent = 0;
    const char* first = text.data() + i + 1;
    if (*first == '+') ++first;
    std::from_chars(first, text.data() + text.size(), exponent);
    k += exponent;
  }
  if (d == 0) return false;
  while (d % 10 == 0) {
    d /= 10;
    ++k;
  }
  // |value| = m * 2^e with m odd.
  int binary_exponent = 0;
  const double fraction = std::frexp(std::fabs(value), &binary_exponent);
  auto m = static_cast<std::uint64_t>(std::ldexp(fraction, 53));
  long e = binary_exponent - 53;
  while (m % 2 == 0) {
    m /= 2;
    ++e;
  }
  // D = D' * 2^a with D' odd. By unique factorisation, D * 10^k = m * 2^e exactly when
  // (k >= 0) D' * 5^k = m and a + k = e, or (k < 0) D' = m * 5^-k and a = e - k.
  long a = 0;
  while (d % 2 == 0) {
    d /= 2;
    ++a;
  }
  if (k >= 0) {
    return a + k == e && times_power_of_five(&d, k) && d == m;
  }
  return a == e - k && times_power_of_five(&m, -k) && d == m;
}

void append_exact(std::string& out, double value, NumberStyle style) {
  char buffer[64];
  const auto shortest = std::to_chars(buffer, buffer + sizeof buffer, value);
  const std::string_view text(buffer, static_cast<std::size_t>(shortest.ptr - buffer));
  if (shortest_is_exact(value, text)) {
    out.append(text);
    return;
  }
  if (style == NumberStyle::decimal) {
    out += exact_decimal(value);
    return;
  }
  // std::to_chars' shortest hex form is the double's exact binary significand (hex digits
  // hold 4 bits each, so no shorter string rounds to the same double): C99 adds "0x".
  const auto hex = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::hex);
  const bool negative = buffer[0] == '-';
  if (negative) out.push_back('-');
  out.append("0x");
  out.append(buffer + (negative ? 1 : 0), hex.ptr);
}

void append_integer(std::string& out, long long value) {
  char buffer[24];
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

std::string quoted(std::string_view token) {
  constexpr std::size_t kShown = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kShown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (std::isprint(c)) {
      out.push_back(static_cast<char>(c));
    } else {
      static const char* digits = "0123456789abcdef";
      out += "\\x";
      out.push_back(digits[c >> 4]);
      out.push_back(digits[c & 15]);
    }
  }
  if (token.size() > kShown) out += "...";
  return out + "'";
}

Rational parse_number(std::string_view token, std::string_view what, const std::string& file,
                      long line) {
  if (auto value = parse_rational(token)) return std::move(*value);
  if (auto value = parse_hex_float(token, file, line)) return std::move(*value);
  if (spells_nan(token)) throw InputError(file, line, "NaN is not a " + std::string(what));
  if (spells_infinity(token)) {
    throw InputError(file, line, "infinity is not a " + std::string(what));
  }
  throw InputError(file, line, "not a number: " + quoted(token));
}

long long parse_integer(std::string_view token, std::string_view what, long long min, long long max,
                        const std::string& file, long line) {
  std::string_view digits = token;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  long long value = 0;
  const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (result.ec == std::errc::result_out_of_range) {
    throw InputError(file, line, std::string(what) + " " + quoted(token) + " is out of range");
  }
  if (result.ec != std::errc() || result.ptr != digits.data() + digits.size() || digits.empty() ||
      (digits.size() != token.size() && digits.front() == '-')) {
    throw InputError(file, line, "not an integer: " + quoted(token));
  }
  if (value < min || value > max) {
    throw InputError(file, line, std::string(what) + " " + std::to_string(value) + " out of range");
  }
  return value;
}

std::size_t parse_count(std::string_view token, std::string_view what, const std::string& file,
                        long line) {
  return static_cast<std::size_t>(
      parse_integer(token, what, 0, std::numeric_limits<long long>::max(), file, line));
}

ByteBudget::ByteBudget(std::optional<std::uintmax_t> bytes_left, bool text)
    : bytes_left_(bytes_left) {
  if (bytes_left_) {
    const bool spare = text && *bytes_left_ < std::numeric_limits<std::uintmax_t>::max();
    room_ = *bytes_left_ + (spare ? 1 : 0);
  }
}

void ByteBudget::take(std::uintmax_t count, std::uintmax_t min_bytes, std::string_view what,
                      const std::string& file, long line) {
  if (!bytes_left_ || min_bytes == 0) return;
  const std::uintmax_t fits = room_ / min_bytes;
  if (count > fits) {
    throw InputError(file, line,
                     "header announces " + std::to_string(count) + " " + std::string(what) +
                         ", but the rest of the file (" + std::to_string(*bytes_left_) +
                         " bytes) holds at most " + std::to_string(fits) + " (at least " +
                         std::to_string(min_bytes) + " bytes each)");
  }
  room_ -= count * min_bytes;
}

void require_positive_slope(const Rational& slope, const std::string& file, long line) {
  if (slope <= 0) throw InputError(file, line, "slope must be positive");
}

void require_zero_coordinate(const Rational& value, std::string_view axis,
                             std::string_view mesh_kind, const std::string& file, long line) {
  if (value != 0) {
    throw InputError(file, line,
                     std::string(axis) + " = " + exact_text(value) + " must be 0 in a " +
                         std::string(mesh_kind) + " mesh");
  }
}

}  // namespace tents::detail
