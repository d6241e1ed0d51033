#pragma once
// Exact rational numbers: the number type of every exact fallback and of the certifier.

#include <boost/multiprecision/gmp.hpp>
#include <string>

namespace tents {

using Rational = boost::multiprecision::mpq_rational;
using Integer = boost::multiprecision::mpz_int;

// The exact value of a finite double (every finite double is a dyadic rational).
// Throws std::domain_error for NaN and infinity.
Rational to_rational(double value);

// True when the rational is exactly some finite double; the double is stored in *out.
bool exactly_double(const Rational& value, double* out);

// The double nearest to value (ties to even), as strtod would give for a decimal string.
double nearest_double(const Rational& value);

// A human-readable decimal approximation with `digits` significant digits (for reports).
std::string approximate_decimal(const Rational& value, int digits = 20);

// Exact text: "p/q" or "p" when the denominator is one.
std::string exact_text(const Rational& value);

}  // namespace tents
