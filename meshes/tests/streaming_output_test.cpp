// Issue 14 (pitch end to end): the writers format into their own buffers (file_output.hpp),
// the .stm writer takes repeated doubles from a cache (exact_text_cache.hpp) and writes the
// metrics section only once it is needed, and finished parts are copied by the kernel.
// Each must leave the bytes of the output as they were.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <vector>

#include "../src/exact_text_cache.hpp"
#include "../src/file_output.hpp"
#include "../src/numbers.hpp"
#include "../src/streaming_writer.hpp"
#include "tents/meshes/spacetime_writer.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using detail::ExactTextCache;
using detail::FileOutput;
using testing::ScratchDir;

std::string content(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string exact(double value, NumberStyle style) {
  std::string out;
  detail::append_exact(out, value, style);
  return out;
}

TEST(FileOutput, FormattedBytesAndStreamOutputStayInOrder) {
  ScratchDir dir;
  const std::string path = dir.file("out.txt");
  FileOutput file(path);
  ASSERT_TRUE(file.is_open());
  std::ostream stream(&file);
  std::string expected;
  for (int i = 0; i < 50000; ++i) {  // several buffers' worth
    char* at = file.reserve(8);
    at[0] = 'a';
    at[1] = static_cast<char>('0' + i % 10);
    file.commit(at + 2);
    stream << ' ' << i << '\n';
    file.put('|');
    expected += "a" + std::to_string(i % 10) + " " + std::to_string(i) + "\n|";
  }
  const std::string large(FileOutput::kBufferBytes + 17, 'z');  // written around the buffer
  file.write(large.data(), large.size());
  expected += large;
  ASSERT_TRUE(file.close());
  EXPECT_EQ(content(path), expected);
}

TEST(FileOutput, AppendedFilesFollowTheBufferedBytes) {
  ScratchDir dir;
  std::string part(3 * FileOutput::kBufferBytes + 5, '\0');
  std::mt19937 random(14);
  for (char& c : part) c = static_cast<char>(random());
  const std::string part_path = dir.write("part", part);
  const std::string empty_path = dir.write("empty", "");
  const std::string path = dir.file("out");
  FileOutput file(path);
  std::ostream stream(&file);
  stream << "header\n";
  EXPECT_EQ(file.append_file(part_path), FileOutput::Appended::appended);
  stream << "middle\n";
  EXPECT_EQ(file.append_file(empty_path), FileOutput::Appended::appended);
  EXPECT_EQ(file.append_file(part_path), FileOutput::Appended::appended);
  stream << "end\n";
  ASSERT_TRUE(file.close());
  EXPECT_EQ(content(path), "header\n" + part + "middle\n" + part + "end\n");
}

TEST(FileOutput, AMissingPartIsReportedAndFailsTheOutput) {
  ScratchDir dir;
  FileOutput file(dir.file("out"));
  EXPECT_EQ(file.append_file(dir.file("missing")), FileOutput::Appended::cannot_open);
  EXPECT_TRUE(file.failed());
  EXPECT_FALSE(file.close());
}

TEST(FileOutput, AFullDeviceFailsTheOutput) {
  if (!std::ifstream("/dev/full")) GTEST_SKIP() << "no /dev/full";
  FileOutput file("/dev/full");
  ASSERT_TRUE(file.is_open());
  const std::string line(1000, 'x');
  for (int i = 0; i < 1000; ++i) file.write(line.data(), line.size());
  EXPECT_FALSE(file.close());
  EXPECT_TRUE(file.failed());
}

// copy_file_range refuses devices: the bytes then go through user space, and a failure
// there (the full device) still fails the output.
TEST(FileOutput, AppendingToADeviceGoesThroughUserSpace) {
  if (!std::ifstream("/dev/null") || !std::ifstream("/dev/full")) GTEST_SKIP() << "no devices";
  ScratchDir dir;
  const std::string part_path = dir.write("part", std::string(3 * FileOutput::kBufferBytes, 'p'));
  FileOutput sink("/dev/null");
  EXPECT_EQ(sink.append_file(part_path), FileOutput::Appended::appended);
  EXPECT_TRUE(sink.close());
  FileOutput full("/dev/full");
  EXPECT_EQ(full.append_file(part_path), FileOutput::Appended::failed);
  EXPECT_FALSE(full.close());
}

TEST(FileOutput, AnUncreatableFileIsNotOpenAndFailed) {
  FileOutput file("/nonexistent-directory/out");
  EXPECT_FALSE(file.is_open());
  EXPECT_TRUE(file.failed());
  EXPECT_FALSE(file.close());
}

// Hits, misses, colliding slots, both zeros and both styles: always append_exact's text.
TEST(ExactTextCache, TextIsAppendExactsForEveryValue) {
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.1,
                                0.5,
                                1e-300,
                                std::numeric_limits<double>::denorm_min(),
                                -std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::min(),
                                1.0 / 3.0,
                                0.0078125,
                                123456789012345678.0};
  std::mt19937_64 random(14);
  for (int i = 0; i < 20000; ++i) {
    values.push_back(
        std::ldexp(static_cast<double>(random() % 100000), -(static_cast<int>(random() % 40))));
    values.push_back(std::uniform_real_distribution<double>(-2, 2)(random));
  }
  for (const NumberStyle style : {NumberStyle::hex, NumberStyle::decimal}) {
    ExactTextCache cache(style);
    for (int pass = 0; pass < 3; ++pass) {  // the second and third passes hit where they can
      for (const double value : values) {
        ASSERT_EQ(std::string(cache.text(value)), exact(value, style)) << value;
      }
    }
  }
}

TEST(ExactTextCache, LongExactDecimalsAreGivenWhole) {
  ExactTextCache cache(NumberStyle::decimal);
  const std::string tenth = "0.1000000000000000055511151231257827021181583404541015625";
  EXPECT_EQ(cache.text(0.1), tenth);
  EXPECT_EQ(cache.text(0.1), tenth);
}

// The text of a native slab of one simplex on `points` (space then time, slope 1, speed 1),
// with the metric of each point that has one (empty: isotropic).
std::string one_simplex_slab(int dimension, const std::vector<std::vector<double>>& points,
                             const std::vector<std::vector<double>>& metrics) {
  ScratchDir dir;
  const std::string path = dir.file("slab.stm");
  auto writer = make_spacetime_writer(path, dimension);
  std::vector<long> ids;
  for (std::size_t i = 0; i < points.size(); ++i) {
    writer->add_vertex(points[i], 1.0, 1.0, metrics[i]);
    ids.push_back(static_cast<long>(i));
  }
  writer->add_simplex(ids, 0, 0);
  writer->finish();
  return content(path);
}

// The metrics section appears only when some vertex is anisotropic; the isotropic vertices
// written before the first anisotropic one get identity lines all the same.
TEST(NativeWriter, MetricsFromTheFirstAnisotropicVertexOnBackfillIdentities) {
  EXPECT_EQ(one_simplex_slab(2, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0.5}},
                             {{}, {}, {}, {2, 0.25, 3}}),
            "tents-spacetime 1\ndimension 2\nvertices 4\n0 0 0\n1 0 0\n0 1 0\n0 0 0.5\n"
            "simplices 1\n0 1 2 3\nslopes 4\n1\n1\n1\n1\n"
            "metrics 4\n1 0 1\n1 0 1\n1 0 1\n2 0.25 3\ntents 1\n0\n");
}

TEST(NativeWriter, IsotropicMeshHasNoMetricsSection) {
  EXPECT_EQ(one_simplex_slab(1, {{0, 0}, {1, 0}, {0, 0.5}}, {{}, {}, {}}),
            "tents-spacetime 1\ndimension 1\nvertices 3\n0 0\n1 0\n0 0.5\nsimplices 1\n0 1 2\n"
            "slopes 3\n1\n1\n1\ntents 1\n0\n");
}

// The slope line is reused while (slope, speed) stays the same, bit for bit: -0 is not 0,
// and a new speed with the same slope is a new line.
TEST(NativeWriter, SlopeLinesFollowEveryChange) {
  ScratchDir dir;
  const std::string path = dir.file("slab.stm");
  auto writer = make_spacetime_writer(path, 1);
  const double x[] = {0, 0};
  const double cones[][2] = {{1, 1}, {1, 1}, {0.5, 1}, {0.0, 1}, {-0.0, 1}, {1, 2}, {1, 3}, {1, 3}};
  std::string slopes;
  for (const auto& cone : cones) {
    writer->add_vertex(x, cone[0], cone[1], {});
    detail::append_slope(slopes, cone[0], cone[1], NumberStyle::hex);
    slopes += '\n';
  }
  writer->finish();
  const std::string text = content(path);
  EXPECT_NE(text.find("slopes 8\n" + slopes + "tents 0\n"), std::string::npos) << text;
  EXPECT_NE(slopes.find("\n-0\n"), std::string::npos) << slopes;
}

// A slab larger than the parts' buffers: its file is the one the vertices and simplices
// spell, in order (the kernel copies the parts into place).
TEST(NativeWriter, LargeSlabIsWrittenInOrder) {
  ScratchDir dir;
  const std::string path = dir.file("slab.stm");
  auto writer = make_spacetime_writer(path, 1);
  std::ostringstream vertices, simplices, slopes, tents;
  const long count = 60000;
  for (long v = 0; v < count; ++v) {
    const double point[] = {static_cast<double>(v % 7) / 10, static_cast<double>(v) / 3};
    writer->add_vertex(point, 1.0, 1.0, {});
    vertices << exact(point[0], NumberStyle::hex) << ' ' << exact(point[1], NumberStyle::hex)
             << '\n';
    slopes << "1\n";
  }
  for (long s = 0; s + 2 < count; ++s) {
    const long ids[] = {s, s + 1, s + 2};
    writer->add_simplex(ids, s / 3, 0);
    simplices << s << ' ' << s + 1 << ' ' << s + 2 << '\n';
    tents << s / 3 << '\n';
  }
  writer->finish();
  EXPECT_EQ(content(path), "tents-spacetime 1\ndimension 1\nvertices " + std::to_string(count) +
                               "\n" + vertices.str() + "simplices " + std::to_string(count - 2) +
                               "\n" + simplices.str() + "slopes " + std::to_string(count) + "\n" +
                               slopes.str() + "tents " + std::to_string(count - 2) + "\n" +
                               tents.str());
  EXPECT_EQ(dir.listing().size(), 1u);  // no part left behind
}

}  // namespace
}  // namespace tents
