// The cones the certifier decides with: metrics must be positive definite, welded points
// must agree on their cone, `--field` evaluates pitch's named fields exactly (or bounds them
// on the safe side), and `--lipschitz` decides each face against the smallest slope the
// field can reach on it.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "field_options.hpp"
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
  CertifyOptions apart;
  apart.weld = false;  // welding is on by default
  EXPECT_NO_THROW(certify(tent_soup({"1", "1", "1", "1", "1", "1/2"}), apart));
}

// ---- certify --field: pitch's named fields, evaluated at each vertex.

SpaceTimeMeshData points_1d(const std::vector<std::pair<std::string, std::string>>& xt) {
  std::vector<std::vector<Rational>> points;
  for (const auto& [x, t] : xt) points.push_back({q(x), q(t)});
  return make_mesh(1, points, {});
}

TEST(NamedField, RampIsExact) {
  const auto cones = cli::named_field_cones("ramp:0.1,1/3", points_1d({{"0", "0"}, {"0.2", "5"}}));
  ASSERT_EQ(cones.size(), 2u);
  EXPECT_EQ(cones[0].slope, q("1/10"));  // the decimal is the rational it spells
  EXPECT_EQ(cones[1].slope, q("1/10") + q("1/3") * q("1/5"));
  EXPECT_TRUE(cones[1].isotropic);
}

TEST(NamedField, LayeredIsExact) {
  const auto cones = cli::named_field_cones(
      "layered:1,2,0,1", points_1d({{"-1", "0"}, {"0", "0"}, {"1/4", "0"}, {"3", "0"}}));
  ASSERT_EQ(cones.size(), 4u);
  EXPECT_EQ(cones[0].slope, q("1"));
  EXPECT_EQ(cones[1].slope, q("3/2"));             // s = 1/2: s^2 (3 - 2s) = 1/2
  EXPECT_EQ(cones[2].slope, q("1") + q("27/32"));  // s = 3/4: 9/16 x 3/2
  EXPECT_EQ(cones[3].slope, q("2"));
}

TEST(NamedField, RampThatTurnsNegativeNamesTheVertex) {
  try {
    (void)cli::named_field_cones("ramp:1,-1", points_1d({{"0", "0"}, {"2", "0"}}));
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(mentions(e.what(), "gives slope -1 at vertex 1")) << e.what();
    EXPECT_EQ(e.line(), 6);
  }
}

TEST(NamedField, BadSpecIsInputErrorAsForPitch) {
  EXPECT_THROW(cli::named_field_cones("ramp:1", points_1d({{"0", "0"}})), InputError);
  EXPECT_THROW(cli::named_field_cones("sine:1,1.5,1", points_1d({{"0", "0"}})), InputError);
  EXPECT_THROW(cli::named_field_cones("wave:1", points_1d({{"0", "0"}})), InputError);
}

// sin(2 pi K x) at points where it is known exactly: the bound is below the value, by less
// than 2 ulps, and a double.
TEST(NamedField, SineIsARigorousLowerBound) {
  const auto cones = cli::named_field_cones(
      "sine:1,0.5,1", points_1d({{"1/4", "0"}, {"1/12", "0"}, {"0", "0"}, {"1000001/4", "7"}}));
  const double expected[] = {1.5, 1.25, 1.0, 1.5};  // sin = 1, 1/2, 0, 1
  for (int v = 0; v < 4; ++v) {
    double d = 0;
    ASSERT_TRUE(exactly_double(cones[v].slope, &d)) << v;
    EXPECT_LE(d, expected[v]) << v;
    EXPECT_GE(d, std::nextafter(std::nextafter(expected[v], 0.0), 0.0)) << v;
  }
}

TEST(NamedField, SineInTwoDimensionsSumsTheCoordinates) {
  SpaceTimeMeshData mesh = make_mesh(2, {{q("1/8"), q("1/8"), q("3")}}, {});
  const auto cones = cli::named_field_cones("sine:2,-0.25,1", mesh);  // sin(pi/2) = 1
  EXPECT_LE(cones[0].slope, q("1.5"));
  EXPECT_GT(cones[0].slope, q("1.5") - q("1e-15"));
}

// pulse is time-dependent: sin(W t) at each vertex's own t, with W t large as well.
TEST(NamedField, PulseIsARigorousLowerBoundAtEachTime) {
  const std::vector<std::string> times = {"0", "1", "0.5", "123456.75", "-3"};
  std::vector<std::pair<std::string, std::string>> xt;
  for (const auto& t : times) xt.push_back({"0", t});
  const auto cones = cli::named_field_cones("pulse:1,0.75,3", points_1d(xt));
  for (std::size_t v = 0; v < times.size(); ++v) {
    const long double t = std::stold(times[v]);
    const long double value = 1.0L + 0.75L * std::sin(3.0L * t);
    const long double bound = nearest_double(cones[v].slope);
    EXPECT_LE(bound, value + 1e-17L) << times[v];
    EXPECT_GT(bound, value - 1e-15L) << times[v];
  }
  EXPECT_EQ(cones[0].slope, q("1"));  // sin(0) = 0 exactly enclosed: 1 is the double below
}

// aniso: the metric is rounded up (a stricter cone), by very little, and stays definite.
TEST(NamedField, AnisoMetricIsRoundedUp) {
  const auto cones = cli::named_field_cones("aniso:2,0.5,0.3", points_1d({{"0", "0"}}));
  ASSERT_EQ(cones.size(), 1u);
  const ExactCone& c = cones[0];
  EXPECT_FALSE(c.isotropic);
  EXPECT_EQ(c.slope, q("2"));
  const long double cs = std::cos(0.3L), sn = std::sin(0.3L), across = 4.0L;
  const long double m00 = cs * cs + across * sn * sn, m01 = cs * sn * (1 - across),
                    m11 = sn * sn + across * cs * cs;
  const long double d00 = nearest_double(c.metric[0]), d01 = nearest_double(c.metric[1]),
                    d11 = nearest_double(c.metric[2]);
  EXPECT_NEAR(d00, m00, 1e-14L);
  EXPECT_NEAR(d01, m01, 1e-14L);
  EXPECT_NEAR(d11, m11, 1e-14L);
  // D - M dominated by its diagonal: positive semi-definite.
  EXPECT_GE(d00 - m00, std::fabs(d01 - m01) - 1e-18L);
  EXPECT_GE(d11 - m11, std::fabs(d01 - m01) - 1e-18L);
  EXPECT_EQ(c.metric[5], q("1"));
  EXPECT_EQ(c.metric[3], q("0"));
}

TEST(NamedField, CertifyTakesTheFieldThroughTheOptions) {
  cli::FieldOptions field;
  field.named = "ramp:1,0";
  const SpaceTimeMeshData mesh = two_tents();
  CertifyOptions options;
  options.cones = cli::certify_cones(field, mesh);
  ASSERT_EQ(options.cones.size(), 5u);
  EXPECT_TRUE(certify(mesh, options).certified);
}

// ---- --lipschitz L: the smallest slope the field can reach on the face.

// 1D x TIME: the face from (0, 0) to (1, 1/2) between a simplex below and one above, slope 1.
SpaceTimeMeshData rising_face_1d() {
  return make_mesh(1, {{q("0"), q("0")}, {q("1"), q("1/2")}, {q("1"), q("-1")}, {q("0"), q("2")}},
                   {{0, 1, 2}, {0, 1, 3}});
}

CertifyOptions slope_one_lipschitz(const std::string& l) {
  CertifyOptions options;
  options.cones = {ExactCone::from_slope(Rational(1))};
  options.lipschitz = q(l);
  return options;
}

TEST(Lipschitz, FaceOnTheReducedSlopeIsCausal) {
  // s_face = 1 - 1/2 x 1 = 1/2 = the face's slope: exactly on the cone, ratio exactly 1.
  const Certificate c = certify(rising_face_1d(), slope_one_lipschitz("1/2"));
  EXPECT_EQ(c.causal_faces, 1);
  EXPECT_EQ(c.largest_slope_ratio, 1.0);
}

TEST(Lipschitz, FaceJustAboveTheReducedSlopeIsNot) {
  const Certificate c = certify(rising_face_1d(), slope_one_lipschitz("0.5000000000000000001"));
  EXPECT_EQ(c.causal_faces, 0);
  EXPECT_EQ(c.noncausal_faces, 1);
}

TEST(Lipschitz, ZeroConstantIsThePlainTest) {
  const Certificate c = certify(rising_face_1d(), slope_one_lipschitz("0"));
  EXPECT_EQ(c.causal_faces, 1);
  EXPECT_EQ(c.largest_slope_ratio, 0.5);
}

TEST(Lipschitz, NoSlopeLeftMeansNotCausal) {
  // s_face = 1 - 1 x 1 = 0: not causal, even for a flat face; the ratio is capped.
  SpaceTimeMeshData mesh = rising_face_1d();
  set_vertex(mesh, 1, {q("1"), q("0")});
  const Certificate c = certify(mesh, slope_one_lipschitz("1"));
  EXPECT_EQ(c.causal_faces, 0);
  EXPECT_EQ(c.largest_slope_ratio, std::numeric_limits<double>::max());
}

TEST(Lipschitz, NegativeConstantIsInputError) {
  EXPECT_THROW(certify(rising_face_1d(), slope_one_lipschitz("-1")), InputError);
}

// 2D x TIME: face (0,0,0) (1,0,1/4) (0,1,0) has gradient (1/4, 0) and diameter sqrt(2); with
// slope 1 it is causal iff 1/4 + L sqrt(2) <= 1, i.e. L <= 3 sqrt(2) / 8 =
// 0.53033008588991064330...: irrational, decided without a square root.
SpaceTimeMeshData sloped_face_2d() {
  return make_mesh(2,
                   {{q("0"), q("0"), q("0")},
                    {q("1"), q("0"), q("1/4")},
                    {q("0"), q("1"), q("0")},
                    {q("1/4"), q("1/4"), q("-1")},
                    {q("1/4"), q("1/4"), q("1")}},
                   {{0, 1, 2, 3}, {0, 1, 2, 4}});
}

TEST(Lipschitz, IrrationalDiameterIsDecidedExactly) {
  EXPECT_EQ(certify(sloped_face_2d(), slope_one_lipschitz("0.5303300858899106")).causal_faces, 1);
  EXPECT_EQ(certify(sloped_face_2d(), slope_one_lipschitz("0.5303300858899107")).causal_faces, 0);
  // The ratio (1/4) / (1 - L sqrt 2) rounded correctly: for L = 1/4,
  // (1/4) / (1 - sqrt(2)/4) = 0.38672954016950678920...
  const Certificate c = certify(sloped_face_2d(), slope_one_lipschitz("1/4"));
  EXPECT_EQ(c.largest_slope_ratio, 0.3867295401695068);
}

TEST(Lipschitz, SmallestSlopeOfTheFaceDecides) {
  // Per-vertex slopes 2, 1, 2 (vertex 1 is the slow one) and L = 1/2: s_face = 1 - 1/2 sqrt 2
  // = 0.29289321881345247...; the face's slope 1/4 is below it.
  SpaceTimeMeshData mesh = sloped_face_2d();
  mesh.slopes = std::vector<Rational>{q("2"), q("1"), q("2"), q("2"), q("2")};
  CertifyOptions options;
  options.lipschitz = q("1/2");
  EXPECT_EQ(certify(mesh, options).causal_faces, 1);
  options.lipschitz = q("0.6");  // 1 - 0.6 sqrt 2 = 0.1514... < 1/4
  EXPECT_EQ(certify(mesh, options).causal_faces, 0);
}

TEST(Lipschitz, AnisotropicConesApplyItToTheSlope) {
  // Metric diag(4, 1), slope 2, speed 1: sqrt(g^T M g) = sqrt(4/16) = 1/2 against
  // 2 - L sqrt 2: causal iff L <= 3 / (2 sqrt 2) = 1.06066017177982128660...
  SpaceTimeMeshData mesh = sloped_face_2d();
  mesh.slopes = std::vector<Rational>(5, Rational(2));
  mesh.metrics.emplace();
  for (int v = 0; v < 5; ++v) mesh.metrics->insert(mesh.metrics->end(), {q("4"), q("0"), q("1")});
  CertifyOptions options;
  options.lipschitz = q("1.0606601717798212");
  EXPECT_EQ(certify(mesh, options).causal_faces, 1);
  options.lipschitz = q("1.0606601717798213");
  EXPECT_EQ(certify(mesh, options).causal_faces, 0);
}

// An L that is not a double skips only the dyadic stage: the filter takes it with its
// rounding error, the rationals exactly. Both sit just below 3 sqrt(2) / 8.
TEST(Lipschitz, ConstantThatIsNotADouble) {
  CertifyOptions options = slope_one_lipschitz("0.53033008588991064");
  const Certificate decimal = certify(sloped_face_2d(), options);
  EXPECT_EQ(decimal.arithmetic, "filtered doubles");  // the mesh and cones are doubles
  EXPECT_EQ(decimal.causal_faces, 1);
  options.lipschitz = to_rational(0.53033008588991064);  // 0.530330085889910596...
  EXPECT_EQ(certify(sloped_face_2d(), options).causal_faces, 1);
  options.lipschitz = q("0.53033008588991065");
  EXPECT_EQ(certify(sloped_face_2d(), options).causal_faces, 0);
}

}  // namespace
}  // namespace tents::verify
