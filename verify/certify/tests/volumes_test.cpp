// The volume stage's fixed-width exact path (volumes.cpp, wide_integer.hpp) against rational
// determinants, at the edge of the range it claims and just beyond it (the GMP path).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "internal.hpp"
#include "wide_integer.hpp"

namespace tents::verify::detail {
namespace {

// |det[p_1 - p_0; ...; p_D - p_0]| summed, smallest, and the signs: the definition, in
// rationals.
template <int D>
void rational_volumes(const std::vector<double>& coordinates, const std::vector<int>& simplices,
                      Rational* total, Rational* smallest, std::vector<int>* signs) {
  *total = 0;
  const long count = static_cast<long>(simplices.size()) / (D + 1);
  long factorial = 1;
  for (int d = 2; d <= D; ++d) factorial *= d;
  for (long s = 0; s < count; ++s) {
    const int* ids = simplices.data() + s * (D + 1);
    std::vector<std::vector<Rational>> m(D, std::vector<Rational>(D));
    for (int i = 0; i < D; ++i) {
      for (int j = 0; j < D; ++j)
        m[i][j] =
            to_rational(coordinates[ids[i + 1] * D + j]) - to_rational(coordinates[ids[0] * D + j]);
    }
    Rational det = 1;  // Gaussian elimination, exact
    for (int c = 0; c < D && det.sign() != 0; ++c) {
      int pivot = c;
      while (pivot < D && m[pivot][c].sign() == 0) ++pivot;
      if (pivot == D) {
        det = 0;
        break;
      }
      if (pivot != c) {
        std::swap(m[pivot], m[c]);
        det = -det;
      }
      det *= m[c][c];
      for (int r = c + 1; r < D; ++r) {
        const Rational f = m[r][c] / m[c][c];
        for (int j = c; j < D; ++j) m[r][j] -= f * m[c][j];
      }
    }
    signs->push_back(det.sign());
    const Rational volume = (det.sign() < 0 ? Rational(-det) : det) / Rational(factorial);
    if (s == 0 || volume < *smallest) *smallest = volume;
    *total += volume;
  }
}

template <int N>
void expect_exact_volumes(const std::vector<double>& coordinates,
                          const std::vector<int>& simplices) {
  Work<double> work;
  work.n = N;
  work.coordinates = coordinates;
  work.input_simplices = &simplices;
  CertifyOptions options;
  Certificate out;
  std::vector<signed char> orientation;
  decide_volumes<N>(work, options, out, orientation);
  Rational total, smallest;
  std::vector<int> signs;
  rational_volumes<N + 1>(coordinates, simplices, &total, &smallest, &signs);
  EXPECT_EQ(out.total_volume, total);
  EXPECT_EQ(out.smallest_volume, smallest);
  ASSERT_EQ(orientation.size(), signs.size());
  long zeros = 0;
  for (std::size_t s = 0; s < signs.size(); ++s) {
    EXPECT_EQ(orientation[s], signs[s]) << "simplex " << s;
    zeros += signs[s] == 0 ? 1 : 0;
  }
  EXPECT_EQ(out.zero_volume, zeros);
}

TEST(Volumes, WideIntegerAgreesWithGmpOnRandomSumsOfProducts) {
  std::mt19937_64 random(14);
  for (int trial = 0; trial < 2000; ++trial) {
    WideInteger<4> wide = WideInteger<4>::from(static_cast<std::int64_t>(random()) >> 2);
    Integer exact =
        Integer(wide.limb[0] >> 63 ? -Integer(~wide.limb[0] + 1) : Integer(wide.limb[0]));
    for (int k = 0; k < 3; ++k) {
      const auto x = static_cast<std::int64_t>(random()) >> 2;  // |x| < 2^62
      wide = wide.times(x);
      exact *= x;
      const auto y = static_cast<std::int64_t>(random()) >> 2;
      wide -= WideInteger<4>::from(y);
      exact -= y;
    }
    ASSERT_EQ(wide.to_integer(), exact) << "trial " << trial;
    EXPECT_EQ(wide.sign(), exact.sign());
  }
}

// Coordinates of 53 significant bits just below 2^61 (E = 0): entries near 2^62 and 4 x 4
// determinants near 2^250, the edge of the fixed-width range.
TEST(Volumes, FixedWidthPathIsExactAtTheEdgeOfItsRange) {
  const double big = std::ldexp(1.0, 61) - std::ldexp(1.0, 8);
  const double odd = std::ldexp(1.0, 60) + std::ldexp(1.0, 8) * 3;
  const std::vector<double> coordinates = {
      -big, -big, -big, -big,  //
      big,  -big, -big, -big,  //
      -big, big,  -big, odd,   //
      -big, -odd, big,  -big,  //
      big,  big,  big,  big,   //
      -odd, odd,  -big, big,
  };
  expect_exact_volumes<3>(coordinates, {0, 1, 2, 3, 4, 5, 4, 3, 2, 1, 1, 0, 3, 2, 4});
}

// One coordinate too large for the fixed-width path: the GMP path decides, with the same
// answers (and so the same report) as the definition.
TEST(Volumes, BeyondTheRangeTheGmpPathDecides) {
  const double h = 0.0078125;
  for (const double far : {0.75, 1.5, 3.0, 6.0}) {
    const std::vector<double> coordinates = {
        0, 0, 0, h, 0, 0, 0, h, 0, 0, 0, std::ldexp(1.0, -60) * 3, far, far, far, 2 * h, 0, 0,
    };
    // 3: a zero volume (vertices 0, 1, 5 collinear); the last is negatively oriented.
    expect_exact_volumes<2>(coordinates, {0, 1, 2, 3, 0, 1, 2, 4, 0, 1, 5, 2, 1, 0, 2, 3});
  }
}

}  // namespace
}  // namespace tents::verify::detail
