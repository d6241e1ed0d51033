#pragma once
// Exact reading of numbers from text: integers, decimals with an optional exponent, and p/q.
// A decimal string denotes the rational it spells; it is never rounded on the way.

#include <optional>
#include <string_view>

#include "tents/number/rational.hpp"

namespace tents {

// Parses the whole of `text` (no surrounding blanks) as an exact rational.
// Accepts: [+-]digits[.digits][(e|E)[+-]digits], [+-].digits..., and [+-]int/[+]int with a
// non-zero denominator. Rejects everything else, NaN and infinity included.
// Decimal exponents beyond +-5000 (after moving the point) are rejected so that hostile input
// cannot exhaust memory.
std::optional<Rational> parse_rational(std::string_view text);

// Parses as above and returns the nearest double; nullopt if not a number or if the value
// is outside the finite double range.
std::optional<double> parse_double(std::string_view text);

}  // namespace tents
