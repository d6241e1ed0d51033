// Decision 1 (every simplex has non-zero volume, the smallest volume) and the exact
// volumes decision 6 compares with the region's (coverage.cpp).
//
// The volume of a simplex with points p_0..p_D in R^D (D = n + 1, time last) is
// |det[p_1 - p_0; ...; p_D - p_0]| / D!. Its sign is the orientation; either sign is fine
// (other tools do not normalise orientation), zero is a violation. The total volume is
// needed exactly, so the sign is read off the exact determinant rather than the filter.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <type_traits>

#include "fixed_point.hpp"
#include "huge_pages.hpp"
#include "instantiate.hpp"
#include "internal.hpp"
#include "parallel.hpp"
#include "tents/predicates/linear_algebra.hpp"
#include "wide_integer.hpp"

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
  out.exponent = fixed_point_exponent(coordinates);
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

// The exact determinants of every simplex, in units that make them cheap: fixed-point
// integers for doubles, rationals otherwise; `unit` converts a determinant to a volume.
template <int N, class Input>
struct ExactDeterminants {
  static constexpr int D = N + 1;
  using Exact = std::conditional_t<std::is_same_v<Input, double>, Integer, Rational>;
  FixedPoint fixed;
  Rational unit{1};
  const std::vector<Exact>* coordinates = nullptr;
  Matrix<Exact, D> rows;

  explicit ExactDeterminants(const Work<Input>& work) {
    if constexpr (std::is_same_v<Input, double>) {
      fixed = to_fixed_point(work.coordinates);
      Integer power(1);
      power <<= static_cast<unsigned>(fixed.exponent * D);
      unit = Rational(Integer(1), power * factorial(D));
      coordinates = &fixed.values;
    } else {
      unit = Rational(1, factorial(D));
      coordinates = &work.coordinates;
    }
  }
  Exact operator()(const int* ids) { return simplex_determinant<D>(*coordinates, ids, rows); }
};

// The fast exact path (doubles in): the fixed-point coordinates (fixed_point.hpp) and
// determinants in WideInteger, with no allocation, on every core. The total of at most 2^31
// determinants below 2^253 (simplex ids are int) is below 2^284: WideInteger<5>. The
// determinant is exact, so its sign is the orientation without a filter.
// What one chunk of simplices adds up: the smallest and total |det|, the time range.
struct VolumePart {
  WideInteger<5> total;
  WideInteger<4> smallest;
  double t_min = 0.0, t_max = 0.0;
};

template <int N>
bool fast_volumes(const Work<double>& work, Certificate& out,
                  std::vector<signed char>& orientation) {
  constexpr int D = N + 1;
  const long simplices = work.simplex_count();
  if (simplices == 0) return false;
  if (work.fixed.empty()) return false;
  const long exponent = work.fixed_exponent;
  const std::vector<std::int64_t>* fixed = &work.fixed;
  constexpr long chunk = 1 << 14;
  const long chunks = (simplices + chunk - 1) / chunk;
  std::vector<VolumePart> parts(static_cast<std::size_t>(chunks));
  assign_huge(orientation, static_cast<std::size_t>(simplices), static_cast<signed char>(0));
  const std::vector<int>& ids_of = work.simplices();
  parallel_chunks(
      static_cast<std::size_t>(chunks),
      [&](std::size_t first_chunk, std::size_t end_chunk) {
        for (std::size_t c = first_chunk; c < end_chunk; ++c) {
          VolumePart& part = parts[c];
          const long begin = static_cast<long>(c) * chunk;
          const long end = std::min(simplices, begin + chunk);
          for (long s = begin; s < end; ++s) {
            const int* ids = ids_of.data() + s * (N + 2);
            WideInteger<4> det = fixed_point_determinant<D>(*fixed, ids);
            orientation[s] = static_cast<signed char>(det.sign());
            if (det.negative()) det = -det;
            if (s == begin || det < part.smallest) part.smallest = det;
            part.total += det.template widen<5>();
            for (int i = 0; i < N + 2; ++i) {
              const double t = work.coordinate(ids[i], N);
              if ((s == begin && i == 0) || t < part.t_min) part.t_min = t;
              if ((s == begin && i == 0) || part.t_max < t) part.t_max = t;
            }
          }
        }
      },
      1);
  WideInteger<5> total;
  WideInteger<4> smallest = parts[0].smallest;
  double t_min = parts[0].t_min, t_max = parts[0].t_max;
  for (const VolumePart& part : parts) {
    total += part.total;
    if (part.smallest < smallest) smallest = part.smallest;
    t_min = std::min(t_min, part.t_min);
    t_max = std::max(t_max, part.t_max);
  }
  Integer power(1);
  power <<= static_cast<unsigned>(exponent * D);
  const Rational unit(Integer(1), power * factorial(D));
  out.total_volume = Rational(total.to_integer()) * unit;
  out.smallest_volume = Rational(smallest.to_integer()) * unit;
  out.slab_height = Rational(t_max) - Rational(t_min);
  return true;
}

}  // namespace

template <int N, class Input>
void decide_volumes(const Work<Input>& work, const CertifyOptions& options, Certificate& out,
                    std::vector<signed char>& orientation) {
  if constexpr (std::is_same_v<Input, double>) {
    if (fast_volumes<N>(work, out, orientation)) {
      // The zero volumes in simplex order, as the serial loop below lists them.
      for (long s = 0; s < work.simplex_count(); ++s) {
        if (orientation[s] != 0) continue;
        ++out.zero_volume;
        if (out.zero_volume <= options.max_reported) {
          const int* ids = work.simplices().data() + s * (N + 2);
          out.violations.push_back(
              {"zero-volume", s, -1, std::vector<long>(ids, ids + N + 2), "0"});
        }
      }
      return;
    }
  }
  ExactDeterminants<N, Input> determinants(work);
  using Exact = typename ExactDeterminants<N, Input>::Exact;
  Exact total(0), smallest(0);
  Input t_min = 0, t_max = 0;
  bool first = true;
  const long simplices = work.simplex_count();
  assign_huge(orientation, static_cast<std::size_t>(simplices), static_cast<signed char>(0));
  for (long s = 0; s < simplices; ++s) {
    const int* ids = work.simplices().data() + s * (N + 2);
    Exact det = determinants(ids);
    orientation[s] = static_cast<signed char>(det.sign());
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
  out.total_volume = Rational(total) * determinants.unit;
  out.smallest_volume = Rational(smallest) * determinants.unit;
  out.slab_height = Rational(t_max) - Rational(t_min);
}

#define TENTS_INSTANTIATE(N, T)                                                           \
  template void decide_volumes<N, T>(const Work<T>&, const CertifyOptions&, Certificate&, \
                                     std::vector<signed char>&);
TENTS_FOR_EACH_DIMENSION_AND_INPUT(TENTS_INSTANTIATE)
#undef TENTS_INSTANTIATE

}  // namespace tents::verify::detail
