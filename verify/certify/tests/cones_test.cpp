// The cones the certifier decides with: metrics must be positive definite, welded points
// must agree on their cone, `--field` evaluates pitch's named fields exactly (or bounds them
// on the safe side), and `--lipschitz` decides each face against the smallest slope the
// field can reach on it.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_meshes.hpp"

namespace tents::verify {
namespace {

using namespace testing;

bool mentions(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// ---- Metrics: Sylvester's criterion, exactly.

// One 2D x TIME tetrahedron pair sharing the face 0 1 2 (a flat face at t = 0), per-vertex
// slope 1 and the given packed metric at every vertex (vertex v is on line v + 5).
SpaceTimeMeshData flat_face_2d(const std::vector<std::string>& metric) {
  SpaceTimeMeshData mesh = make_mesh(2,
                                     {{q("0"), q("0"), q("0")},
                                      {q("1"), q("0"), q("0")},
                                      {q("0"), q("1"), q("0")},
                                      {q("1/4"), q("1/4"), q("-1")},
                                      {q("1/4"), q("1/4"), q("1")}},
                                     {{0, 1, 2, 3}, {0, 1, 2, 4}});
  mesh.slopes = std::vector<Rational>(5, Rational(1));
  mesh.metrics.emplace();
  for (int v = 0; v < 5; ++v) {
    for (const std::string& m : metric) mesh.metrics->push_back(q(m));
  }
  return mesh;
}

std::string input_error(const SpaceTimeMeshData& mesh, const CertifyOptions& options, long* line) {
  try {
    (void)certify(mesh, options);
  } catch (const InputError& e) {
    *line = e.line();
    return e.what();
  }
  return "";
}

TEST(Metrics, PositiveDefiniteMetricIsAccepted) {
  const Certificate c = certify(flat_face_2d({"2", "1", "2"}), CertifyOptions{});
  EXPECT_EQ(c.causal_faces, 1);  // the flat face: gradient 0
}

TEST(Metrics, ZeroMetricIsInputError) {
  long line = 0;
  const std::string what = input_error(flat_face_2d({"0", "0", "0"}), CertifyOptions{}, &line);
  EXPECT_TRUE(mentions(what, "the metric at vertex 0 (0 0 0) is not positive definite")) << what;
  EXPECT_TRUE(mentions(what, "order 1 is 0")) << what;
  EXPECT_EQ(line, 5);
}

TEST(Metrics, NegativeDefiniteMetricIsInputError) {
  long line = 0;
  const std::string what = input_error(flat_face_2d({"-1", "0", "-1"}), CertifyOptions{}, &line);
  EXPECT_TRUE(mentions(what, "order 1 is -1")) << what;
  EXPECT_EQ(line, 5);
}

TEST(Metrics, IndefiniteMetricAtOneVertexNamesIt) {
  SpaceTimeMeshData mesh = flat_face_2d({"1", "0", "1"});
  (*mesh.metrics)[2 * 3 + 1] = q("2");  // vertex 2: (1 2 1), determinant 1 - 4 = -3
  long line = 0;
  const std::string what = input_error(mesh, CertifyOptions{}, &line);
  EXPECT_TRUE(mentions(what, "the metric at vertex 2 (1 2 1)")) << what;
  EXPECT_TRUE(mentions(what, "order 2 is -3")) << what;
  EXPECT_EQ(line, 7);
}

TEST(Metrics, SemidefiniteMetricIsInputError) {
  long line = 0;
  const std::string what = input_error(flat_face_2d({"1", "1", "1"}), CertifyOptions{}, &line);
  EXPECT_TRUE(mentions(what, "order 2 is 0")) << what;
}

TEST(Metrics, ThreeDimensionalMinorIsChecked) {
  // (1 0 1 0 0 -1): the leading 2 x 2 block is the identity, the determinant is -1.
  SpaceTimeMeshData mesh = make_mesh(3,
                                     {{q("0"), q("0"), q("0"), q("0")},
                                      {q("1"), q("0"), q("0"), q("0")},
                                      {q("0"), q("1"), q("0"), q("0")},
                                      {q("0"), q("0"), q("1"), q("0")},
                                      {q("1/8"), q("1/8"), q("1/8"), q("1")}},
                                     {{0, 1, 2, 3, 4}});
  mesh.slopes = std::vector<Rational>(5, Rational(1));
  mesh.metrics.emplace();
  for (int v = 0; v < 5; ++v) {
    for (const char* m : {"1", "0", "1", "0", "0", v == 4 ? "-1" : "1"})
      mesh.metrics->push_back(q(m));
  }
  long line = 0;
  const std::string what = input_error(mesh, CertifyOptions{}, &line);
  EXPECT_TRUE(mentions(what, "vertex 4")) << what;
  EXPECT_TRUE(mentions(what, "order 3 is -1")) << what;
  EXPECT_EQ(line, 9);
}

TEST(Metrics, OneDimensionalMetricMustBePositive) {
  SpaceTimeMeshData mesh = two_tents();
  mesh.slopes = std::vector<Rational>(5, Rational(1));
  mesh.metrics = std::vector<Rational>{q("1"), q("1"), q("1"), q("-1/2"), q("1")};
  long line = 0;
  const std::string what = input_error(mesh, CertifyOptions{}, &line);
  EXPECT_TRUE(mentions(what, "the metric at vertex 3 (-1/2)")) << what;
  EXPECT_EQ(line, 8);
}

TEST(Metrics, OptionConesAreCheckedToo) {
  CertifyOptions options;
  ExactCone cone;
  cone.isotropic = false;
  cone.metric = {q("1"), q("3"), q("1"), q("0"), q("0"), q("1")};
  options.cones = {cone};
  long line = -1;
  const std::string what = input_error(flat_face_2d({"1", "0", "1"}), options, &line);
  EXPECT_TRUE(mentions(what, "order 2 is -8")) << what;
  EXPECT_EQ(line, 0);  // one cone for every vertex: no line
}

// ---- Welding: equal points must carry equal cones.

// A soup: two 1D x TIME triangles of one tent, each with its own copies of the pole's points
// (ids 1 = 3 = (1, 0) and 2 = 5 = (1, 1)); vertex v is on line v + 5.
SpaceTimeMeshData tent_soup(const std::vector<std::string>& slopes) {
  SpaceTimeMeshData mesh = make_mesh(1,
                                     {{q("0"), q("0")},
                                      {q("1"), q("0")},
                                      {q("1"), q("1")},
                                      {q("1"), q("0")},
                                      {q("2"), q("0")},
                                      {q("1"), q("1")}},
                                     {{0, 1, 2}, {3, 4, 5}});
  mesh.slopes.emplace();
  for (const std::string& s : slopes) mesh.slopes->push_back(q(s));
  return mesh;
}

CertifyOptions welding() {
  CertifyOptions options;
  options.weld = true;
  return options;
}

TEST(Weld, EqualConesWeld) {
  const Certificate c = certify(tent_soup({"1", "1", "1", "1", "1", "1"}), welding());
  EXPECT_EQ(c.welded_points, 2);
  EXPECT_EQ(c.interior_faces, 1);  // the pole
  EXPECT_TRUE(c.certified);
}

TEST(Weld, DifferentConesOnWeldedPointsAreInputError) {
  long line = 0;
  const std::string what =
      input_error(tent_soup({"1", "1", "1", "1", "1", "1/2"}), welding(), &line);
  EXPECT_TRUE(mentions(what, "vertices 2 (line 7) and 5 (line 10)")) << what;
  EXPECT_TRUE(mentions(what, "2 has slope 1, speed 1; 5 has slope 1/2, speed 1")) << what;
  EXPECT_EQ(line, 10);
}

// The verdict must not depend on which copy comes first in the file.
TEST(Weld, TheLowerCopyDoesNotWinEither) {
  long line = 0;
  const std::string what = input_error(tent_soup({"1", "1", "3", "1", "1", "1"}), welding(), &line);
  EXPECT_TRUE(mentions(what, "2 has slope 3, speed 1; 5 has slope 1, speed 1")) << what;
}

TEST(Weld, DoublePathChecksToo) {
  CertifyOptions options = welding();
  options.numbers_as_doubles = true;
  long line = 0;
  const std::string what =
      input_error(tent_soup({"1", "0.5", "1", "0.25", "1", "1"}), options, &line);
  EXPECT_TRUE(mentions(what, "vertices 1 (line 6) and 3 (line 8)")) << what;
}

TEST(Weld, DifferentMetricsAreDifferentCones) {
  SpaceTimeMeshData mesh = tent_soup({"1", "1", "1", "1", "1", "1"});
  mesh.metrics = std::vector<Rational>{q("1"), q("1"), q("1"), q("2"), q("1"), q("1")};
  long line = 0;
  const std::string what = input_error(mesh, welding(), &line);
  EXPECT_TRUE(mentions(what,
                       "1 has slope 1, speed 1, metric (1); 3 has slope 1, speed 1, "
                       "metric (2)"))
      << what;
}

TEST(Weld, WithoutWeldingNothingIsChecked) {
  EXPECT_NO_THROW(certify(tent_soup({"1", "1", "1", "1", "1", "1/2"}), CertifyOptions{}));
}

}  // namespace
}  // namespace tents::verify
