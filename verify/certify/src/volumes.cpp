// Decision 1 (every simplex has non-zero volume, the smallest volume) and decision 6
// (coverage: the exact total volume against domain volume x slab height).
//
// The volume of a simplex with points p_0..p_D in R^D (D = n + 1, time last) is
// |det[p_1 - p_0; ...; p_D - p_0]| / D!. Its sign is the orientation; either sign is fine
// (other tools do not normalise orientation), zero is a violation. The total volume is
// needed exactly, so the sign is read off the exact determinant rather than the filter.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "internal.hpp"
#include "tents/predicates/linear_algebra.hpp"

namespace tents::verify::detail {
namespace {

// Doubles as fixed-point integers x * 2^E with one E for the whole mesh (the largest number
// of fraction bits of any coordinate): determinants of these integers are exact and cost
// far less than rational arithmetic, and det(real) = det(integer) / 2^(E * D).
struct FixedPoint {
  long exponent = 0;
  std::vector<Integer> values;
};

FixedPoint to_fixed_point(const std::vector<double>& coordinates) {
  FixedPoint out;
  for (const double x : coordinates) {
    if (x == 0.0) continue;
    int e = 0;
    const auto mantissa = static_cast<std::int64_t>(std::ldexp(std::frexp(x, &e), 53));
    long fraction_bits = 53 - e;
    for (std::int64_t m = mantissa; m % 2 == 0; m /= 2) --fraction_bits;
    out.exponent = std::max(out.exponent, fraction_bits);
  }
  out.values.reserve(coordinates.size());
  for (const double x : coordinates) {
    int e = 0;
    const auto mantissa = static_cast<std::int64_t>(std::ldexp(std::frexp(x, &e), 53));
    const long shift = e - 53 + out.exponent;  // x * 2^E = mantissa * 2^shift, an integer
    Integer value(mantissa);
    if (shift >= 0) {
      value <<= static_cast<unsigned>(shift);
    } else {
      value >>= static_cast<unsigned>(-shift);  // exact: the low bits are zero
    }
    out.values.push_back(std::move(value));
  }
  return out;
}

// `rows` is scratch space kept by the caller: reusing it saves allocating D^2 big numbers
// per simplex.
template <int D, class Number>
Number simplex_determinant(const std::vector<Number>& coordinates, const int* ids,
                           Matrix<Number, D>& rows) {
  for (int i = 0; i < D; ++i) {
    for (int j = 0; j < D; ++j) {
      rows[i][j] = coordinates[static_cast<std::size_t>(ids[i + 1]) * D + j] -
                   coordinates[static_cast<std::size_t>(ids[0]) * D + j];
    }
  }
  return determinant<Number, D>(rows);
}

long factorial(int d) {
  return d <= 1 ? 1 : d * factorial(d - 1);
}

}  // namespace

template <int N, class Input>
void decide_volumes(const Work<Input>& work, const CertifyOptions& options, Certificate& out) {
  constexpr int D = N + 1;
  using Exact = std::conditional_t<std::is_same_v<Input, double>, Integer, Rational>;
  FixedPoint fixed;
  Rational unit(1);  // the volume of determinant 1 in Exact's units
  if constexpr (std::is_same_v<Input, double>) {
    fixed = to_fixed_point(work.coordinates);
    Integer power(1);
    power <<= static_cast<unsigned>(fixed.exponent * D);
    unit = Rational(Integer(1), power * factorial(D));
  } else {
    unit = Rational(1, factorial(D));
  }
  const std::vector<Exact>& coordinates = [&]() -> const std::vector<Exact>& {
    if constexpr (std::is_same_v<Input, double>) {
      return fixed.values;
    } else {
      return work.coordinates;
    }
  }();

  Exact total(0), smallest(0);
  Input t_min = 0, t_max = 0;
  bool first = true;
  const long simplices = work.simplex_count();
  Matrix<Exact, D> rows;
  for (long s = 0; s < simplices; ++s) {
    const int* ids = work.simplices.data() + s * (N + 2);
    Exact det = simplex_determinant<D>(coordinates, ids, rows);
    if (det.sign() < 0) det = -det;
    if (det.sign() == 0) {
      ++out.zero_volume;
      if (out.zero_volume <= options.max_reported) {
        out.violations.push_back({"zero-volume", s, -1, std::vector<long>(ids, ids + N + 2), "0"});
      }
    }
    if (s == 0 || det < smallest) smallest = det;
    total += det;
    for (int i = 0; i < N + 2; ++i) {
      const Input& t = work.coordinate(ids[i], N);
      if (first || t < t_min) t_min = t;
      if (first || t_max < t) t_max = t;
      first = false;
    }
  }
  out.total_volume = Rational(total) * unit;
  out.smallest_volume = Rational(smallest) * unit;
  out.slab_height = Rational(t_max) - Rational(t_min);
  if (options.domain_volume) {
    const Rational expected = *options.domain_volume * out.slab_height;
    out.volume_ok = out.total_volume == expected;
    if (!*out.volume_ok) {
      out.violations.push_back({"volume-mismatch",
                                -1,
                                -1,
                                {},
                                "total " + exact_text(out.total_volume) + ", expected " +
                                    exact_text(expected) + " = domain " +
                                    exact_text(*options.domain_volume) + " x height " +
                                    exact_text(out.slab_height)});
    }
  }
}

#define TENTS_INSTANTIATE(N, T) \
  template void decide_volumes<N, T>(const Work<T>&, const CertifyOptions&, Certificate&);
TENTS_INSTANTIATE(1, double)
TENTS_INSTANTIATE(2, double)
TENTS_INSTANTIATE(3, double)
TENTS_INSTANTIATE(1, Rational)
TENTS_INSTANTIATE(2, Rational)
TENTS_INSTANTIATE(3, Rational)
#undef TENTS_INSTANTIATE

}  // namespace tents::verify::detail
