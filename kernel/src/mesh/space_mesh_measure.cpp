#include "space_mesh_measure.hpp"

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "space_mesh_validation.hpp"
#include "tents/mesh/dimension.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents::mesh_measure {
namespace {

Integer to_integer(Wide value) {
  const auto high = static_cast<long long>(value >> 64);  // arithmetic: value = high 2^64 + low
  const auto low = static_cast<unsigned long long>(value & ~static_cast<unsigned long long>(0));
  return (Integer(high) << 64) + Integer(low);
}

// value = sign * 2^exponent * odd, for a nonzero double: the exponent of its lowest set bit.
int lowest_bit_exponent(double value) {
  int k = 0;
  const double fraction = std::frexp(value, &k);  // |fraction| in [1/2, 1), value = f 2^k
  const auto significand = static_cast<std::int64_t>(std::ldexp(fraction, 53));
  return k - 53 + std::countr_zero(static_cast<std::uint64_t>(std::llabs(significand)));
}

Rational times_power_of_two(Rational value, long exponent) {
  const Integer power = Integer(1) << static_cast<unsigned>(std::labs(exponent));
  if (exponent >= 0) return value * power;
  return value / power;
}

Rational factorial(int dim) {
  return dim == 1 ? 1 : dim == 2 ? 2 : 6;
}

}  // namespace

void WideSum::add(Wide term) {
  Wide sum = 0;
  if (__builtin_add_overflow(partial_, term, &sum)) {
    total_ += to_integer(partial_);
    partial_ = term;
  } else {
    partial_ = sum;
  }
}

Integer WideSum::total() const {
  return total_ + to_integer(partial_);
}

namespace {

// The lowest-bit exponent E over the nonzero coordinates, and a bound 2^highest on their
// magnitudes (both 0 when every coordinate is 0).
struct Scale {
  int lowest = 0;
  int highest = 0;
};

Scale coordinate_scale(const SpaceMesh& mesh) {
  int lowest = INT_MAX;
  int highest = INT_MIN;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    for (const double x : mesh.point(v)) {
      if (x == 0) continue;
      int k = 0;
      std::frexp(x, &k);
      highest = std::max(highest, k);
      lowest = std::min(lowest, lowest_bit_exponent(x));
    }
  }
  if (lowest == INT_MAX) return {};
  return {lowest, highest};
}

// x 2^-lowest, an integer: x = +-odd 2^e with e >= lowest, so odd shifted left by e - lowest.
Integer scaled_integer(double x, int lowest) {
  if (x == 0) return 0;
  int k = 0;
  const double fraction = std::frexp(x, &k);
  const auto significand = static_cast<std::int64_t>(std::ldexp(fraction, 53));
  const auto magnitude = static_cast<std::uint64_t>(std::llabs(significand));
  const int zeros = std::countr_zero(magnitude);
  const Integer odd(static_cast<unsigned long long>(magnitude >> zeros));
  const Integer scaled = odd << static_cast<unsigned>(k - 53 + zeros - lowest);
  if (significand < 0) return -scaled;
  return scaled;
}

}  // namespace

std::optional<Rational> measure_by_small_integers(const SpaceMesh& mesh) {
  const int dim = mesh.dimension();
  const Scale scale = coordinate_scale(mesh);
  if (scale.highest - scale.lowest > 31) return std::nullopt;
  // x = X 2^E with |X| < 2^31: X is an integer, and ldexp by a power of two is exact.
  std::vector<std::int64_t> scaled(static_cast<std::size_t>(mesh.vertex_count()) * dim);
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    for (int j = 0; j < dim; ++j) {
      scaled[static_cast<std::size_t>(v) * dim + j] =
          static_cast<std::int64_t>(std::ldexp(mesh.point(v)[j], -scale.lowest));
    }
  }
  WideSum total;
  for (int s = 0; s < mesh.simplex_count(); ++s) {
    const auto ids = mesh.simplex(s);
    Wide d[3][3] = {};  // rows p_{i+1} - p_0, each entry below 2^32 in magnitude
    for (int i = 0; i < dim; ++i) {
      for (int j = 0; j < dim; ++j) {
        d[i][j] = scaled[static_cast<std::size_t>(ids[i + 1]) * dim + j] -
                  scaled[static_cast<std::size_t>(ids[0]) * dim + j];
      }
    }
    if (dim == 1) {
      total.add(d[0][0]);
    } else if (dim == 2) {
      total.add(d[0][0] * d[1][1] - d[0][1] * d[1][0]);
    } else {
      total.add(d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) -
                d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
                d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]));
    }
  }
  return times_power_of_two(Rational(total.total()), static_cast<long>(dim) * scale.lowest) /
         factorial(dim);
}

Rational measure_by_integers(const SpaceMesh& mesh) {
  const int dim = mesh.dimension();
  const Scale scale = coordinate_scale(mesh);
  std::vector<Integer> scaled(static_cast<std::size_t>(mesh.vertex_count()) * dim);
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    for (int j = 0; j < dim; ++j) {
      scaled[static_cast<std::size_t>(v) * dim + j] =
          scaled_integer(mesh.point(v)[j], scale.lowest);
    }
  }
  // Every operation below writes into a variable of its own, so GMP reuses their limbs
  // and the loop allocates nothing once they have grown.
  Integer total = 0;
  Integer d[3][3];
  Integer product, other, cofactor;
  for (int s = 0; s < mesh.simplex_count(); ++s) {
    const auto ids = mesh.simplex(s);
    for (int i = 0; i < dim; ++i) {
      for (int j = 0; j < dim; ++j) {
        d[i][j] = scaled[static_cast<std::size_t>(ids[i + 1]) * dim + j] -
                  scaled[static_cast<std::size_t>(ids[0]) * dim + j];
      }
    }
    if (dim == 1) {
      total += d[0][0];
    } else if (dim == 2) {
      product = d[0][0] * d[1][1];
      other = d[0][1] * d[1][0];
      total += product;
      total -= other;
    } else {
      // Expansion along the first row: d0j times the minor of the other two rows.
      const int columns[3][2] = {{1, 2}, {0, 2}, {0, 1}};
      for (int j = 0; j < 3; ++j) {
        const int a = columns[j][0], b = columns[j][1];
        product = d[1][a] * d[2][b];
        other = d[1][b] * d[2][a];
        product -= other;
        cofactor = d[0][j] * product;
        if (j == 1) {
          total -= cofactor;
        } else {
          total += cofactor;
        }
      }
    }
  }
  return times_power_of_two(Rational(total), static_cast<long>(dim) * scale.lowest) /
         factorial(dim);
}

Rational measure_by_rationals(const SpaceMesh& mesh) {
  Rational sum = 0;
  with_dimension(mesh.dimension(), [&](auto d) {
    constexpr int Dim = decltype(d)::value;
    for (int s = 0; s < mesh.simplex_count(); ++s) {
      sum += orientation_determinant<Rational, Dim>(mesh_validation::simplex_points<Dim>(mesh, s));
    }
  });
  return sum / factorial(mesh.dimension());
}

Rational exact_measure(const SpaceMesh& mesh) {
  if (auto measure = measure_by_small_integers(mesh)) return *std::move(measure);
  return measure_by_integers(mesh);
}

}  // namespace tents::mesh_measure
