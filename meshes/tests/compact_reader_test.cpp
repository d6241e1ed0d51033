// The fast compact .stm reader (read_spacetime_native_compact) against the exact reader
// (read_spacetime_native): the same exact numbers and lines on hostile numbers, and the
// same InputError (line and text) on malformed files.

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "../src/fast_numbers.hpp"
#include "../src/numbers.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::read_text;

// The numbers the fast path must take, exactly.
const char* const kExactDoubles[] = {"0",
                                     "-0",
                                     "+0.000",
                                     "0.0078125",
                                     "-0.5",
                                     "1e3",
                                     "1E+3",
                                     "2.5e-1",
                                     ".5",
                                     "5.",
                                     "+.25",
                                     "9007199254740992",
                                     "1e22",
                                     "0x1p-1074",
                                     "-0x0p0",
                                     "0x1.8p-3",
                                     "0X1P+0",
                                     "0x.8p1",
                                     "0x1p1023",
                                     "0x1.fffffffffffffp1023",
                                     "0x0.0000000000001p-1022",
                                     "0.000000000000000000000000000000000000000001e42"};

// Numbers the fast path must leave to the exact route: not doubles, or not its subset.
const char* const kNotFast[] = {"0.1",
                                "1/3",
                                "-2/6",
                                "1e400",
                                "1e-400",
                                "0x1p1024",
                                "0x1p-1075",
                                "0x1.1p-1074",
                                "1e1000",
                                "0.30000000000000000000001",
                                "nan",
                                "inf",
                                "abc",
                                "1e",
                                "0x",
                                "0x1p",
                                "--1",
                                "1.2.3",
                                "",
                                "0x1.00000000000001p0",
                                "1e23",
                                "9007199254740993",
                                "4.9406564584124654e-324"};

TEST(FastNumbers, ExactDoublesAreTakenWithTheirExactValue) {
  for (const char* token : kExactDoubles) {
    const std::string text(token);
    double value = 1.0;
    const bool fast = detail::fast_double(text.data(), text.data() + text.size(), &value);
    ASSERT_TRUE(fast) << token;
    EXPECT_EQ(Rational(value), detail::parse_number(text, "number", "test", 1)) << token;
    if (value == 0.0) {
      EXPECT_FALSE(std::signbit(value)) << token << ": the exact zero is +0";
    }
  }
}

TEST(FastNumbers, OthersGoTheExactRoute) {
  for (const char* token : kNotFast) {
    const std::string text(token);
    double value = 0.0;
    EXPECT_FALSE(detail::fast_double(text.data(), text.data() + text.size(), &value)) << token;
  }
}

// The decimal digits of the mantissa, leading zeros aside.
int significant_digits(const std::string& text) {
  int count = 0;
  for (const char c : text) {
    if (c == 'e') break;
    if (c >= '1' && c <= '9') ++count;
    if (c == '0' && count > 0) ++count;
  }
  return count;
}

// Random doubles of every exponent, as to_chars prints them: the fast path takes every hex
// float and every shortest decimal that is exact, with the exact value.
TEST(FastNumbers, AgreeWithTheExactRouteOnRandomDoubles) {
  unsigned long long state = 12345;
  const auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return state >> 11;  // 53 bits
  };
  int exact_decimals = 0;
  for (int i = 0; i < 20000; ++i) {
    char buffer[64];
    const int exponent = static_cast<int>(next() % 2200) - 1150;
    const double x = std::ldexp(static_cast<double>(next() >> (next() % 53)), exponent);
    if (!std::isfinite(x)) continue;
    const bool hex = i % 2 == 0;
    const auto end = hex ? std::to_chars(buffer, buffer + 64, x, std::chars_format::hex).ptr
                         : std::to_chars(buffer, buffer + 64, x).ptr;
    const std::string text = (hex ? "0x" : "") + std::string(buffer, end);
    double value = 0.0;
    const bool fast = detail::fast_double(text.data(), text.data() + text.size(), &value);
    // Integers printed in full (up to 22 digits) exceed the fast path's 19 digits.
    const bool exact = hex || (detail::shortest_is_exact(x, std::string(buffer, end)) &&
                               significant_digits(text) <= 19);
    exact_decimals += !hex && exact;
    EXPECT_EQ(fast, exact) << text;
    if (fast) {
      EXPECT_EQ(value, x) << text;
      EXPECT_EQ(Rational(value), detail::parse_number(text, "number", "test", 1)) << text;
    }
  }
  EXPECT_GT(exact_decimals, 100);
}

SpaceTimeMeshData read_compact(const std::string& text) {
  return read_text(read_spacetime_native_compact, text);
}

void expect_same_mesh(const SpaceTimeMeshData& exact, const SpaceTimeMeshData& compact) {
  ASSERT_TRUE(compact.compact);
  ASSERT_EQ(compact.space_dimension, exact.space_dimension);
  ASSERT_EQ(compact.vertex_count(), exact.vertex_count());
  ASSERT_EQ(compact.simplex_count(), exact.simplex_count());
  ASSERT_EQ(compact.coordinate_count(), exact.coordinates.size());
  for (std::size_t i = 0; i < exact.coordinates.size(); ++i)
    ASSERT_EQ(compact.coordinate(i), exact.coordinates[i]) << "coordinate " << i;
  EXPECT_EQ(compact.simplices, exact.simplices);
  for (std::size_t v = 0; v < exact.vertex_count(); ++v)
    ASSERT_EQ(compact.vertex_line(v), exact.vertex_lines[v]) << "vertex " << v;
  for (std::size_t s = 0; s < exact.simplex_count(); ++s)
    ASSERT_EQ(compact.simplex_line(s), exact.simplex_lines[s]) << "simplex " << s;
  ASSERT_EQ(compact.has_slopes(), exact.slopes.has_value());
  for (std::size_t v = 0; exact.slopes && v < exact.slopes->size(); ++v)
    EXPECT_EQ(compact.compact_slopes->exact(v), (*exact.slopes)[v]);
  ASSERT_EQ(compact.has_metrics(), exact.metrics.has_value());
  for (std::size_t i = 0; exact.metrics && i < exact.metrics->size(); ++i)
    EXPECT_EQ(compact.compact_metrics->exact(i), (*exact.metrics)[i]);
}

TEST(CompactReader, HostileNumbersKeepTheirExactValues) {
  const std::string text =
      "tents-spacetime 1\n"
      "dimension 2\n"
      "vertices 5\n"
      "0 0 -0\n"
      "0.1 1/3 0x1p-1074\n"  // not doubles; a subnormal
      "# a comment inside the section\n"
      "\n"
      "1e-400 0x1.8p-3 1e22\r\n"  // CRLF; below every double, read exactly
      "  0x1.1p-1074\t-2/6  123456789012345678901234567890\n"
      "1 1 1\n"
      "simplices 2\n"
      "0 1 2 3\n"
      "#\n"
      "1 2 3 4\n"
      "slopes 5\n"
      "1\n0.5\n1/7\n2\n1\n"
      "metrics 5\n"
      "1 0 1\n1 0.1 1\n2 0 2\n1 0 1\n1 0 1\n"
      "tents 2\n0\n1\n";
  const SpaceTimeMeshData exact = read_text(read_spacetime_native, text);
  const SpaceTimeMeshData compact = read_compact(text);
  expect_same_mesh(exact, compact);
  EXPECT_FALSE(compact.compact_coordinates.all_doubles());
  EXPECT_EQ(compact.compact_coordinates.exceptions.size(), 6u);  // 0.1 1/3 1e-400 ...
  EXPECT_FALSE(std::signbit(compact.compact_coordinates.values[2])) << "-0 is read as +0";
  EXPECT_FALSE(compact.tents.has_value()) << "the compact form keeps no tent ids";
  EXPECT_EQ(compact.compact_vertex_lines.runs(), 2u);  // lines 4-5 and 8-10
}

TEST(CompactReader, MakeCompactGivesTheSameForm) {
  const std::string text =
      "tents-spacetime 1\ndimension 1\nvertices 3\n0 0\n0.1 0\n0 1\nsimplices 1\n0 1 2\n";
  const SpaceTimeMeshData exact = read_text(read_spacetime_native, text);
  expect_same_mesh(exact, make_compact(exact));
  expect_same_mesh(exact, read_compact(text));
}

// A file larger than one block (8 MiB): lines that straddle the blocks, a comment and a
// number that is not a double far from the start.
TEST(CompactReader, FilesLargerThanABlock) {
  const std::size_t vertices = 500000;
  std::string text = "tents-spacetime 1\ndimension 2\nvertices " + std::to_string(vertices) + "\n";
  for (std::size_t v = 0; v < vertices; ++v) {
    if (v == 400000) text += "# half way\n";
    text += v == 450000 ? "0.1 1/3 7\n"
                        : std::to_string(v % 1000) + ".25 0x1.8p-" + std::to_string(v % 50) + " " +
                              std::to_string(v) + "\n";
  }
  text += "simplices 3\n0 1 2 3\n4 5 6 7\n499996 499997 499998 499999\n";
  ASSERT_GT(text.size(), std::size_t{9} << 20);
  const SpaceTimeMeshData exact = read_text(read_spacetime_native, text);
  const SpaceTimeMeshData compact = read_compact(text);
  expect_same_mesh(exact, compact);
  EXPECT_EQ(compact.compact_coordinates.exceptions.size(), 2u);
  EXPECT_EQ(compact.compact_vertex_lines.runs(), 2u);
}

// Every malformed file: the compact reader's InputError is the exact reader's.
TEST(CompactReader, MalformedFilesGiveTheExactReadersError) {
  const std::string head = "tents-spacetime 1\ndimension 1\nvertices 3\n";
  const std::string body = "0 0\n1 0\n0 1\nsimplices 1\n0 1 2\n";
  const std::vector<std::string> files = {
      "",
      "# only a comment\n",
      "tents-space 1\n",
      "tents-spacetime 2\n",
      "tents-spacetime 1\ndimension 4\n",
      "tents-spacetime 1\ndimension +1\nvertices 3\n" + body,  // taken by the exact reader
      head + "0 0\n1 nan\n0 1\nsimplices 1\n0 1 2\n",
      head + "0 0\n1 inf\n0 1\nsimplices 1\n0 1 2\n",
      head + "0 0\n1 abc\n0 1\nsimplices 1\n0 1 2\n",
      head + "0 0\n1 0x1p1024\n0 1\nsimplices 1\n0 1 2\n",
      head + "0 0\n1 0x1p-1075\n0 1\nsimplices 1\n0 1 2\n",
      head + "0 0\n1 1e6000\n0 1\nsimplices 1\n0 1 2\n",
      head + "0 0\n1 1/0\n0 1\nsimplices 1\n0 1 2\n",
      head + "0 0\n1 0 0\n0 1\nsimplices 1\n0 1 2\n",
      head + "0 0\n1\n0 1\nsimplices 1\n0 1 2\n",
      head + "0 0\n1 0\nsimplices 1\n0 1 2\n",
      head + "0 0\n1 0\n",
      head + body.substr(0, body.size() - 6) + "0 1 3\n",
      head + body.substr(0, body.size() - 6) + "0 1 -1\n",
      head + body.substr(0, body.size() - 6) + "0 +1 2\n",
      head + body.substr(0, body.size() - 6) + "0 1 99999999999999999999\n",
      head + body.substr(0, body.size() - 6) + "0 1\n",
      head + body + "slopes 3\n1\n0\n1\n",
      head + body + "slopes 3\n1\n-0.5\n1\n",
      head + body + "slopes 3\n1\n-1/3\n1\n",
      head + body + "slopes 2\n1\n1\n",
      head + body + "slopes 3\n1\n1\n1\nslopes 3\n1\n1\n1\n",
      head + body + "slopes 3\n1\n1\n",
      head + body + "tents 1\n-1\n",
      head + body + "tents 1\n0 1\n",
      head + body + "tents 1\nx\n",
      head + body + "metrics 3\n1\n1\n",
      head + body + "unknown 3\n",
      head + body + "vertices 3\n",
      "tents-spacetime 1\ndimension 1\nvertices 99999999\n0 0\n",
      "tents-spacetime 1\ndimension 1\nvertices 3\n0 0\nsimplices 1\n0 1 2\n",
      head + body + "slopes 3\n1\n1\n1\ntents 1\n0\ntents 1\n0\n",
  };
  for (const std::string& text : files) {
    std::string expected = "(no error)";
    long expected_line = -1;
    try {
      read_text(read_spacetime_native, text);
    } catch (const InputError& e) {
      expected = e.what();
      expected_line = e.line();
    }
    std::string got = "(no error)";
    long got_line = -1;
    try {
      read_compact(text);
    } catch (const InputError& e) {
      got = e.what();
      got_line = e.line();
    }
    EXPECT_EQ(got, expected) << "file:\n" << text;
    EXPECT_EQ(got_line, expected_line) << "file:\n" << text;
  }
}

TEST(CompactReader, PipesAreReadByTheExactReader) {
  // A stream that cannot seek (as a pipe): one pass, through the exact reader.
  std::stringbuf buffer(
      "tents-spacetime 1\ndimension 1\nvertices 3\n0 0\n0.1 0\n0 1\n"
      "simplices 1\n0 1 2\n");
  struct NoSeek : std::streambuf {
    explicit NoSeek(std::streambuf* source) : source(source) {}
    int underflow() override { return source->sgetc(); }
    int uflow() override { return source->sbumpc(); }
    std::streambuf* source;
  } no_seek(&buffer);
  std::istream in(&no_seek);
  const SpaceTimeMeshData mesh = read_spacetime_native_compact(in, "pipe");
  ASSERT_TRUE(mesh.compact);
  EXPECT_EQ(mesh.coordinate(2), Rational(1, 10));
  EXPECT_EQ(mesh.vertex_line(1), 5);
}

}  // namespace
}  // namespace tents
