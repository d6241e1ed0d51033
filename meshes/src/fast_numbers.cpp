#include "fast_numbers.hpp"

#include <cmath>

namespace tents::detail {
namespace {

constexpr std::uint64_t kTwoTo53 = std::uint64_t{1} << 53;

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

int trailing_zero_bits(std::uint64_t x) {
  return __builtin_ctzll(x);
}

int bit_length(std::uint64_t x) {
  return 64 - __builtin_clzll(x);
}

// m x 2^e as a double when that is exact (m odd, at most 53 bits, inside the doubles with
// subnormals): std::ldexp is then exact.
bool dyadic_to_double(std::uint64_t m, long e, bool negative, double* out) {
  const int zeros = trailing_zero_bits(m);
  m >>= zeros;
  e += zeros;
  if (m >= kTwoTo53 || e < -1074 || e + bit_length(m) - 1 > 1023) return false;
  const double value = std::ldexp(static_cast<double>(m), static_cast<int>(e));
  *out = negative ? -value : value;
  return true;
}

}  // namespace

bool fast_decimal(const char* p, const char* last, double* out) {
  bool negative = false;
  if (p < last && (*p == '+' || *p == '-')) negative = *p++ == '-';
  std::uint64_t d = 0;  // the significant digits
  int significant = 0;
  long k = 0;  // value = d x 10^k
  int digits = 0;
  for (; p < last && is_digit(*p); ++p, ++digits) {
    if (d == 0 && *p == '0') continue;
    if (significant == 19) return false;
    d = d * 10 + static_cast<std::uint64_t>(*p - '0');
    ++significant;
  }
  if (p < last && *p == '.') {
    for (++p; p < last && is_digit(*p); ++p, ++digits) {
      --k;
      if (d == 0 && *p == '0') continue;
      if (significant == 19) return false;
      d = d * 10 + static_cast<std::uint64_t>(*p - '0');
      ++significant;
    }
  }
  if (digits == 0) return false;
  if (p < last && (*p == 'e' || *p == 'E')) {
    ++p;
    bool exponent_negative = false;
    if (p < last && (*p == '+' || *p == '-')) exponent_negative = *p++ == '-';
    long exponent = 0;
    int exponent_digits = 0;
    for (; p < last && is_digit(*p); ++p) {
      if (++exponent_digits > 3) return false;
      exponent = exponent * 10 + (*p - '0');
    }
    if (exponent_digits == 0) return false;
    k += exponent_negative ? -exponent : exponent;
  }
  if (p != last) return false;
  if (d == 0) {
    *out = 0.0;
    return true;
  }
  while (d % 10 == 0) {
    d /= 10;
    ++k;
  }
  // d x 10^k = (d x 5^k) x 2^k for k >= 0; = (d / 5^-k) x 2^k for k < 0, a dyadic only when
  // 5^-k divides d (d < 2^64 < 5^28 bounds -k).
  if (k >= 0) {
    const int zeros = trailing_zero_bits(d);
    d >>= zeros;  // the odd part, times 5^k below
    for (long i = 0; i < k; ++i) {
      if (d >= kTwoTo53) return false;  // already more than 53 bits
      d *= 5;
    }
    return dyadic_to_double(d, k + zeros, negative, out);
  } else {
    if (k < -27) return false;
    std::uint64_t five = 1;
    for (long i = 0; i < -k; ++i) five *= 5;
    if (d % five != 0) return false;
    d /= five;
  }
  return dyadic_to_double(d, k, negative, out);
}

bool fast_hex_float(const char* p, const char* last, double* out) {
  bool negative = false;
  if (p < last && (*p == '+' || *p == '-')) negative = *p++ == '-';
  if (last - p < 2 || p[0] != '0' || (p[1] != 'x' && p[1] != 'X')) return false;
  p += 2;
  std::uint64_t m = 0;
  int significant = 0;
  long fraction_digits = 0;
  bool any_digit = false;
  for (; p < last && hex_value(*p) >= 0; ++p) {
    any_digit = true;
    if (m == 0 && *p == '0') continue;
    if (++significant > 16) return false;  // 64 bits
    m = m * 16 + static_cast<std::uint64_t>(hex_value(*p));
  }
  if (p < last && *p == '.') {
    for (++p; p < last && hex_value(*p) >= 0; ++p) {
      any_digit = true;
      ++fraction_digits;
      if (m == 0 && *p == '0') continue;
      if (++significant > 16) return false;  // 64 bits
      m = m * 16 + static_cast<std::uint64_t>(hex_value(*p));
    }
  }
  if (!any_digit) return false;
  long exponent = 0;
  if (p < last && (*p == 'p' || *p == 'P')) {
    ++p;
    bool exponent_negative = false;
    if (p < last && (*p == '+' || *p == '-')) exponent_negative = *p++ == '-';
    int exponent_digits = 0;
    for (; p < last && is_digit(*p); ++p) {
      if (++exponent_digits > 4) return false;
      exponent = exponent * 10 + (*p - '0');
    }
    if (exponent_digits == 0) return false;
    if (exponent_negative) exponent = -exponent;
  }
  if (p != last) return false;
  if (m == 0) {
    *out = 0.0;
    return true;
  }
  return dyadic_to_double(m, exponent - 4 * fraction_digits, negative, out);
}

bool fast_double(const char* first, const char* last, double* out) {
  const char* p = first;
  if (p < last && (*p == '+' || *p == '-')) ++p;
  if (last - p >= 2 && p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
    return fast_hex_float(first, last, out);
  }
  return fast_decimal(first, last, out);
}

bool fast_unsigned(const char* p, const char* last, std::uint64_t* out) {
  if (p == last || last - p > 18) return false;
  std::uint64_t value = 0;
  for (; p < last; ++p) {
    if (!is_digit(*p)) return false;
    value = value * 10 + static_cast<std::uint64_t>(*p - '0');
  }
  *out = value;
  return true;
}

}  // namespace tents::detail
