// Hexadecimal floats in every text reader, and the exact number styles of the writers.

#include "../src/numbers.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "tents/meshes/readers.hpp"
#include "tents/number/parse.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::expect_input_error;
using testing::q;

Rational number(const std::string& token) {
  return detail::parse_number(token, "coordinate", "test", 7);
}

Rational power_of_two(int exponent) {
  Integer one(1);
  if (exponent >= 0) return Rational(Integer(one << static_cast<unsigned>(exponent)));
  return Rational(one, Integer(one << static_cast<unsigned>(-exponent)));
}

TEST(HexFloat, IsReadExactly) {
  EXPECT_EQ(number("0x1.8p-3"), q(3, 16));
  EXPECT_EQ(number("-0X1P+0"), q(-1));
  EXPECT_EQ(number("+0x1.8"), q(3, 2));  // strtod takes hex without an exponent
  EXPECT_EQ(number("0x.8p1"), q(1));
  EXPECT_EQ(number("0x10"), q(16));
  EXPECT_EQ(number("0xA.bp0"), q(171, 16));
  EXPECT_EQ(number("-0x0p+0"), q(0));
  EXPECT_EQ(number("0x0.000p-99999"), q(0));  // zero never overflows
  EXPECT_EQ(number("0x1p-1074"), power_of_two(-1074));
  EXPECT_EQ(number("0x1.fffffffffffffp+1023"), Rational(std::numeric_limits<double>::max()));
  EXPECT_EQ(number("0x0.0000000000001p-1022"), power_of_two(-1074));
  EXPECT_EQ(number("0x0001.000p0"), q(1));
}

// More bits than a double holds: still the exact dyadic rational, not the nearest double.
TEST(HexFloat, MoreThanFiftyThreeBitsAreExact) {
  EXPECT_EQ(number("0x1.00000000000000001p0"), q(1) + power_of_two(-68));
  EXPECT_EQ(number("0x3.00000000000000000000001p-2"), q(3, 4) + power_of_two(-94));
  EXPECT_NE(number("0x1.00000000000000001p0"), q(1));
}

TEST(HexFloat, BadOnesAreInputErrors) {
  for (const char* bad : {"0x", "-0x", "0x.", "0xp3", "0x1.g", "0x1p", "0x1p+", "0x1.8q", "0x1p3.5",
                          "0x1..2", "0x1p-", "0xx1"}) {
    expect_input_error([&] { number(bad); }, 7, "bad hexadecimal float");
  }
  expect_input_error([] { number("0x1p1024"); }, 7, "overflows");
  expect_input_error([] { number("0x1p99999999999999999999999"); }, 7, "overflows");
  expect_input_error([] { number("-0x2p1023"); }, 7, "overflows");
  expect_input_error([] { number("0x1p-1075"); }, 7, "underflows");
  expect_input_error([] { number("0x0.1p-1071"); }, 7, "underflows");
}

// The readers all take their numbers through parse_number; one per format family.
TEST(HexFloat, ReadersTakeThem) {
  const auto mesh = testing::read_text(read_space_native,
                                       "tents-space 1\ndimension 1\nvertices 2\n0x0p0\n"
                                       "0x1.8p-3\nsimplices 1\n0 1\n");
  EXPECT_EQ(mesh.coordinates[1], q(3, 16));
  expect_input_error(
      [] {
        testing::read_text(
            read_space_native,
            "tents-space 1\ndimension 1\nvertices 2\n0\n0x1.gp0\nsimplices 1\n0 1\n");
      },
      5, "bad hexadecimal float '0x1.gp0'");
}

TEST(HexFloat, OffAndSlopeFilesTakeThem) {
  const auto mesh =
      testing::read_text(read_space_off, "OFF\n3 1 0\n0 0 0\n0x1p0 0 0\n0 0x1.8p-1 0\n3 0 1 2\n");
  EXPECT_EQ(mesh.coordinates[2], q(1));
  EXPECT_EQ(mesh.coordinates[5], q(3, 4));
  std::istringstream slopes("0x1p-2\n0.5\n");
  EXPECT_EQ(read_slope_stream(slopes, "slopes", 2), (std::vector<Rational>{q(1, 4), q(1, 2)}));
}

// PLY goes through OpenMesh, which reads decimals only: a hex float is one clear error, not
// a misread coordinate.
TEST(HexFloat, PlyRefusesThemClearly) {
  testing::ScratchDir dir;
  const std::string path = dir.file("hex.ply");
  std::ofstream(path) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                         "property float y\nproperty float z\nelement face 1\n"
                         "property list uchar int vertex_indices\nend_header\n"
                         "0 0 0\n0x1p0 0 0\n0 1 0\n3 0 1 2\n";
  expect_input_error([&] { read_space_mesh(path); }, 11, "hexadecimal float '0x1p0' in a PLY file");
}

const double kEdges[] = {0.0,
                         -0.0,
                         std::numeric_limits<double>::denorm_min(),
                         -std::numeric_limits<double>::denorm_min(),
                         std::numeric_limits<double>::min(),
                         0x0.fffffffffffffp-1022,  // the largest subnormal
                         std::numeric_limits<double>::max(),
                         -std::numeric_limits<double>::max(),
                         0.1,
                         1.0 / 3.0,
                         -2.0 / 3.0,
                         0.5,
                         3.0,
                         1e22,
                         1e23,
                         9007199254740993.0,
                         123456789012345680000.0,
                         1e-300,
                         5e-324,
                         3.141592653589793,
                         0.0078125};

TEST(AppendExact, EdgeDoublesInBothStylesAreExact) {
  for (const auto style : {NumberStyle::decimal, NumberStyle::hex}) {
    for (const double value : kEdges) {
      std::string text;
      detail::append_exact(text, value, style);
      EXPECT_EQ(number(text), Rational(value)) << text;
      // strtod reads both styles back to the same double, sign of zero included.
      const double back = std::strtod(text.c_str(), nullptr);
      EXPECT_EQ(std::memcmp(&back, &value, sizeof value), 0) << text;
      if (style == NumberStyle::hex) {
        EXPECT_LE(text.size(), 24u) << text;
      }
    }
  }
}

TEST(AppendExact, StylesSpellDoublesAsDocumented) {
  const auto spell = [](double value, NumberStyle style) {
    std::string text;
    detail::append_exact(text, value, style);
    return text;
  };
  EXPECT_EQ(spell(0.1, NumberStyle::hex), "0x1.999999999999ap-4");
  EXPECT_EQ(spell(-1.0 / 3.0, NumberStyle::hex), "-0x1.5555555555555p-2");
  EXPECT_EQ(spell(std::numeric_limits<double>::denorm_min(), NumberStyle::hex),
            "0x0.0000000000001p-1022");  // 5e-324 is not exactly 2^-1074
  EXPECT_EQ(spell(0x0.fffffffffffffp-1022, NumberStyle::hex), "0x0.fffffffffffffp-1022");
  EXPECT_EQ(spell(0.5, NumberStyle::hex), "0.5");
  EXPECT_EQ(spell(-0.0, NumberStyle::hex), "-0");
  EXPECT_EQ(spell(1e22, NumberStyle::hex), "1e+22");
  EXPECT_EQ(spell(0.1, NumberStyle::decimal),
            "0.1000000000000000055511151231257827021181583404541015625");
  EXPECT_EQ(spell(1e23, NumberStyle::decimal), "99999999999999991611392");
}

// The integer test of shortest_is_exact against the rational comparison it replaces, on
// random bit patterns and on short decimals (which are often exact).
TEST(ShortestIsExact, AgreesWithExactComparison) {
  std::mt19937_64 random(14);
  std::uniform_int_distribution<int> digits(0, 999999);
  std::uniform_int_distribution<int> exponent(-330, 310);
  int exact = 0;
  for (int i = 0; i < 20000; ++i) {
    double value = 0.0;
    if (i % 2 == 0) {
      const std::uint64_t bits = random();
      std::memcpy(&value, &bits, sizeof value);
      if (!std::isfinite(value)) continue;
    } else {
      value = std::ldexp(static_cast<double>(digits(random)), 0) *
              std::pow(10.0, exponent(random) % 40 - 20);
      if (i % 6 == 1) value = static_cast<double>(digits(random)) / 1024.0;
    }
    char buffer[64];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    const std::string text(buffer, end);
    const bool expected = *parse_rational(text) == Rational(value);
    EXPECT_EQ(detail::shortest_is_exact(value, text), expected) << text;
    exact += expected ? 1 : 0;
  }
  EXPECT_GT(exact, 1000);  // both answers were exercised
}

}  // namespace
}  // namespace tents
