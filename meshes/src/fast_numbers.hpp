#pragma once
// The fast path for numbers whose exact value is a double (or a small integer): no Rational
// and no allocation. Each function takes a strict subset of what parse_number /
// parse_integer accept and, on it, gives exactly their value; on anything else it returns
// false and the caller takes the exact route (parse_number, parse_integer), which decides
// and words the message. So a decimal that is not a double (0.1, 1/3) is still read exactly.

#include <cstdint>

namespace tents::detail {

// [+-]D[.D][(e|E)[+-]D] with at most 19 significant digits and at most 3 exponent digits,
// whose value is exactly a double: D x 10^k = m x 2^e with m < 2^53 odd. The exact zero
// gives +0 ("-0" included), as the exact route does.
bool fast_decimal(const char* first, const char* last, double* out);

// [+-]0xH[.H][p[+-]D] with at most 16 significant hex digits and at most 4 exponent
// digits, whose value is exactly a double (at most 53 significant bits, inside the doubles,
// subnormals whose low bits fit included).
bool fast_hex_float(const char* first, const char* last, double* out);

// Either of the above (a hex float when the token starts [+-]0x).
bool fast_double(const char* first, const char* last, double* out);

// 1 to 18 decimal digits, no sign.
bool fast_unsigned(const char* first, const char* last, std::uint64_t* out);

}  // namespace tents::detail
