// These tests name each bad-input class the fuzzers (fuzz/) reached in the native .sm/.stm
// readers and the slope-file reader, with its error message: one test per class.

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "tents/meshes/readers.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::expect_input_error;
using testing::read_text;

// One triangle (1D x TIME), lines 1 to 8.
const std::string kSpacetime =
    "tents-spacetime 1\ndimension 1\nvertices 3\n0 0\n1 0\n0 1\nsimplices 1\n0 1 2\n";
// One segment (1D), lines 1 to 7.
const std::string kSpace = "tents-space 1\ndimension 1\nvertices 2\n0\n1\nsimplices 1\n0 1\n";

void read_spacetime(const std::string& text) {
  read_text(read_spacetime_native, text);
}

TEST(SlopeFileErrorCatalogue, NanIsNotASlope) {
  expect_input_error(
      [] {
        std::istringstream in("1\nnan\n");
        read_slope_stream(in, "test-input", 2);
      },
      2, "NaN is not a slope");
}

TEST(NativeErrorCatalogue, WrongFirstLine) {
  expect_input_error([] { read_spacetime(kSpace); }, 1,
                     "expected 'tents-spacetime 1' on the first line");
  expect_input_error([] { read_text(read_space_native, kSpacetime); }, 1,
                     "expected 'tents-space 1' on the first line");
}

TEST(NativeErrorCatalogue, EntryLineWithTheWrongNumberCount) {
  expect_input_error([] { read_spacetime(kSpacetime + "slopes 3\n1\n1 2\n1\n"); }, 11,
                     "expected 1 slopes, got 2");
  expect_input_error([] { read_spacetime(kSpacetime + "tents 1\n0 1\n"); }, 10,
                     "expected 1 tent id, got 2");
  expect_input_error([] { read_text(read_space_native, kSpace + "times 2\n0 1\n"); }, 9,
                     "expected 1 times, got 2");
}

TEST(NativeErrorCatalogue, EndOfFileInsideASection) {
  expect_input_error([] { read_spacetime(kSpacetime + "slopes 3\n1\n# padding\n"); }, 11,
                     "unexpected end of file in slopes");
  expect_input_error([] { read_spacetime(kSpacetime + "tents 1\n#\n"); }, 10,
                     "unexpected end of file in tents");
  // Counts the rest of the file cannot hold are refused on their own line.
  expect_input_error(
      [] { read_spacetime(kSpacetime + "slopes 3\n1\n"); }, 9,
      "header announces 3 slopes, but the rest of the file (2 bytes) holds at most 1");
}

}  // namespace
}  // namespace tents
