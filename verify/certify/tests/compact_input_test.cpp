// The compact form of the input (what `tents certify` reads, mesh_data.hpp) certifies
// exactly as the exact form: the same report on the double path, on the rational path (a
// coordinate or slope that is not a double), with --numbers double, and the same errors.

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <utility>

#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "tents/verify/certify.hpp"
#include "test_meshes.hpp"

namespace tents::verify {
namespace {

using testing::capped_slab;
using testing::make_mesh;
using testing::q;
using testing::two_tents;
using testing::wave_speed_one;

std::string report(const SpaceTimeMeshData& mesh, const CertifyOptions& options) {
  std::ostringstream out;
  write_json_report(certify(mesh, options), out);
  return out.str();
}

void expect_same_report(const SpaceTimeMeshData& mesh, const CertifyOptions& options) {
  const SpaceTimeMeshData compact = make_compact(mesh);
  ASSERT_TRUE(compact.compact);
  ASSERT_TRUE(compact.coordinates.empty());
  EXPECT_EQ(report(compact, options), report(mesh, options));
}

TEST(CompactInput, SameReportOnTheDoublePath) {
  expect_same_report(two_tents(), wave_speed_one());
  expect_same_report(capped_slab(), wave_speed_one());
  CertifyOptions k1 = wave_speed_one();
  k1.max_group = 1;  // fails: the report lists the non-causal faces
  expect_same_report(two_tents(), k1);
}

// certify(mesh&&) moves the compact mesh's doubles into the run: the same report.
TEST(CompactInput, TakingTheMeshGivesTheSameReport) {
  SpaceTimeMeshData mesh = make_compact(capped_slab());
  const std::string kept = report(mesh, wave_speed_one());
  std::ostringstream taken;
  write_json_report(certify(std::move(mesh), wave_speed_one()), taken);
  EXPECT_EQ(taken.str(), kept);
  SpaceTimeMeshData exact = capped_slab();  // not compact: nothing is taken
  std::ostringstream from_exact;
  write_json_report(certify(std::move(exact), wave_speed_one()), from_exact);
  EXPECT_EQ(from_exact.str(), kept);
  // The file's slopes are dropped only after the cones are resolved from them.
  SpaceTimeMeshData sloped = read_spacetime_mesh(
      std::string(TENTS_CERTIFY_DATA_DIR) + "/one-third.stm", {.compact = true});
  const std::string sloped_kept = report(sloped, CertifyOptions{});
  std::ostringstream sloped_taken;
  write_json_report(certify(std::move(sloped), CertifyOptions{}), sloped_taken);
  EXPECT_EQ(sloped_taken.str(), sloped_kept);
}

TEST(CompactInput, SameReportOnTheRationalPath) {
  SpaceTimeMeshData mesh = capped_slab();
  mesh.coordinates[7] = q("1/3");  // vertex 3's time: not a double
  CertifyOptions options = wave_speed_one();
  ASSERT_EQ(certify(make_compact(mesh), options).arithmetic, "rationals");
  expect_same_report(mesh, options);
  options.numbers_as_doubles = true;  // rounds the side table's exception
  expect_same_report(mesh, options);
}

TEST(CompactInput, FileSlopesAndMetrics) {
  const std::string dir = TENTS_CERTIFY_DATA_DIR;
  for (const char* name : {"/one-third.stm", "/one-third-plus.stm"}) {
    const SpaceTimeMeshData exact = read_spacetime_mesh(dir + name);
    const SpaceTimeMeshData compact = read_spacetime_mesh(dir + name, {.compact = true});
    ASSERT_TRUE(compact.compact);
    EXPECT_EQ(report(compact, CertifyOptions{}), report(exact, CertifyOptions{})) << name;
  }
  SpaceTimeMeshData mesh = capped_slab();
  mesh.slopes = std::vector<Rational>(6, Rational(1));
  (*mesh.slopes)[4] = q("0.1");  // a slope per vertex, one not a double
  mesh.metrics = std::vector<Rational>(6, Rational(1));
  expect_same_report(mesh, CertifyOptions{});
}

// The same InputError, with the same line, from either form.
void expect_same_error(const SpaceTimeMeshData& mesh, const CertifyOptions& options) {
  std::string exact = "(no error)", compact = "(no error)";
  try {
    certify(mesh, options);
  } catch (const InputError& e) {
    exact = e.located();
  }
  try {
    certify(make_compact(mesh), options);
  } catch (const InputError& e) {
    compact = e.located();
  }
  EXPECT_NE(exact, "(no error)");
  EXPECT_EQ(compact, exact);
}

TEST(CompactInput, SameErrorsWithTheirLines) {
  SpaceTimeMeshData slopes = two_tents();
  slopes.slopes = std::vector<Rational>(5, Rational(1));
  (*slopes.slopes)[3] = Rational(-1);  // the cone at vertex 3 (its line) is not positive
  expect_same_error(slopes, CertifyOptions{});
  SpaceTimeMeshData metric = two_tents();
  metric.slopes = std::vector<Rational>(5, Rational(1));
  metric.metrics = std::vector<Rational>(5, Rational(1));
  (*metric.metrics)[2] = Rational(0);  // not positive definite
  expect_same_error(metric, CertifyOptions{});
  // Welded points with different cones: both vertex lines in the message.
  SpaceTimeMeshData welded = make_mesh(
      1, {{q("0"), q("0")}, {q("1"), q("0")}, {q("0"), q("1")}, {q("1"), q("0")}, {q("1"), q("1")}},
      {{0, 1, 2}, {3, 4, 2}});
  welded.slopes = std::vector<Rational>{q("1"), q("1"), q("1"), q("2"), q("1")};
  expect_same_error(welded, CertifyOptions{});
}

}  // namespace
}  // namespace tents::verify
