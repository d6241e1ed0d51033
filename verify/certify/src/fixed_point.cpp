// The double path's fixed-point coordinates (fixed_point.hpp).

#include "fixed_point.hpp"

#include <algorithm>
#include <cmath>

namespace tents::verify::detail {

long fixed_point_exponent(const std::vector<double>& coordinates) {
  long exponent = 0;
  for (const double x : coordinates) {
    if (x == 0.0 || !std::isfinite(x)) continue;
    int e = 0;
    const auto mantissa = static_cast<std::int64_t>(std::ldexp(std::frexp(x, &e), 53));
    // The fraction bits of x = mantissa * 2^(e - 53): 53 - e less the trailing zero bits.
    long fraction_bits = 53 - e;
    for (std::int64_t m = mantissa; m % 2 == 0; m /= 2) --fraction_bits;
    exponent = std::max(exponent, fraction_bits);
  }
  return exponent;
}

std::optional<std::vector<std::int64_t>> small_fixed_point(const std::vector<double>& coordinates,
                                                           long exponent) {
  if (exponent > 1100) return std::nullopt;
  for (const double x : coordinates) {
    if (!std::isfinite(x)) return std::nullopt;
    int e = 0;
    std::frexp(x, &e);  // |x| < 2^e
    if (x != 0.0 && e + exponent > 61) return std::nullopt;
  }
  std::vector<std::int64_t> out;
  out.reserve(coordinates.size());
  // x * 2^E is an integer (E >= x's fraction bits) of at most 53 significant bits below
  // 2^61: ldexp is exact and so is the conversion.
  for (const double x : coordinates)
    out.push_back(static_cast<std::int64_t>(std::ldexp(x, static_cast<int>(exponent))));
  return out;
}

}  // namespace tents::verify::detail
