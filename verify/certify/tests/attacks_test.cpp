// Attacks the certifier withstands, kept so that they stay withstood. Each builds a mesh by
// hand that breaks (or only seems to break) one decision, and asserts the verdict and the
// counter or violation that decides it. Attacks already kept elsewhere are not repeated:
// a duplicated simplex and an overlap across a tent's shared faces in 1D (mutation_test),
// 10^-30 above a cone of slope 1/3 and rounding to doubles (rational_test), welding a
// corner into a zero-volume triangle (dimensions_test).
//
// capped_slab (test_meshes.hpp): simplices 0 (0 1 3), 1 (1 2 3), 2 (0 3 4), 3 (2 5 3) over
// [0, 2] x [0, 1]; vertex 3 = (1, 1) is tent 1's apex, 1-3 its pole, faces 0-3 and 2-3
// exactly on the cone of wave speed 1.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tents/number/rational.hpp"
#include "tents/predicates/orientation.hpp"
#include "test_meshes.hpp"

namespace tents::verify {
namespace {

using namespace testing;

void add_simplex(SpaceTimeMeshData& mesh, const std::vector<int>& ids) {
  mesh.simplices.insert(mesh.simplices.end(), ids.begin(), ids.end());
  mesh.simplex_lines.push_back(100 + static_cast<long>(mesh.simplex_lines.size()));
}

int add_vertex(SpaceTimeMeshData& mesh, const std::vector<Rational>& point) {
  mesh.coordinates.insert(mesh.coordinates.end(), point.begin(), point.end());
  mesh.vertex_lines.push_back(200 + static_cast<long>(mesh.vertex_lines.size()));
  return static_cast<int>(mesh.vertex_lines.size()) - 1;
}

// Every coordinate (space and time) times s: the cone of slope 1 sees the same faces.
SpaceTimeMeshData scaled(SpaceTimeMeshData mesh, const Rational& s) {
  for (Rational& x : mesh.coordinates) x *= s;
  return mesh;
}

// t -> -t for every vertex.
SpaceTimeMeshData time_reversed(SpaceTimeMeshData mesh) {
  const std::size_t width = static_cast<std::size_t>(mesh.space_dimension) + 1;
  for (std::size_t i = width - 1; i < mesh.coordinates.size(); i += width) {
    mesh.coordinates[i] = -mesh.coordinates[i];
  }
  return mesh;
}

// The prism of dimensions_test: the triangle (0,0) (1,0) (0,1) extruded from t = 0 to
// t = 1/4, tetrahedra 0 (0 1 2 3) below 1 (1 2 3 4) below 2 (2 3 4 5), both shared faces
// causal under wave speed 1; volume 1/8.
SpaceTimeMeshData prism() {
  return make_mesh(2,
                   {{q("0"), q("0"), q("0")},
                    {q("1"), q("0"), q("0")},
                    {q("0"), q("1"), q("0")},
                    {q("0"), q("0"), q("1/4")},
                    {q("1"), q("0"), q("1/4")},
                    {q("0"), q("1"), q("1/4")}},
                   {{0, 1, 2, 3}, {1, 2, 3, 4}, {2, 3, 4, 5}});
}

// The single 2D tent of dimensions_test: base 0 = (0, 0, 0), apex 1 = (0, 0, 1/2) over the
// square with corners 2 = (1, 0), 3 = (0, 1), 4 = (-1, 0), 5 = (0, -1); four tetrahedra
// around the pole 0-1.
SpaceTimeMeshData tent_2d() {
  return make_mesh(2,
                   {{q("0"), q("0"), q("0")},
                    {q("0"), q("0"), q("1/2")},
                    {q("1"), q("0"), q("0")},
                    {q("0"), q("1"), q("0")},
                    {q("-1"), q("0"), q("0")},
                    {q("0"), q("-1"), q("0")}},
                   {{0, 1, 2, 3}, {0, 1, 3, 4}, {0, 1, 4, 5}, {0, 1, 5, 2}});
}

// The orientation sign of simplex s (exact).
int orientation_of(const SpaceTimeMeshData& mesh, int s) {
  constexpr int D = 3;  // 2D x TIME only
  SimplexPoints<D, Rational> p;
  for (int i = 0; i <= D; ++i) {
    const int v = mesh.simplices[static_cast<std::size_t>(s) * (D + 1) + i];
    for (int j = 0; j < D; ++j) p[i][j] = mesh.coordinates[static_cast<std::size_t>(v) * D + j];
  }
  return orientation_sign<D>(p);
}

// 1. A face in more than two simplices. Two distinct fins on face 0-3 of the capped slab
// (apexes 6 and 7, not copies of a simplex): the face is in four simplices, an even count
// that pairing copies two by two would take for two interior faces. It is one
// non-conforming face and no interior face; everything else is untouched.
TEST(Attacks, FaceInFourSimplicesIsNonConforming) {
  SpaceTimeMeshData mesh = capped_slab();
  const int a = add_vertex(mesh, {q("2"), q("1/2")});
  const int b = add_vertex(mesh, {q("-1"), q("1/2")});
  add_simplex(mesh, {0, 3, a});  // simplex 4
  add_simplex(mesh, {3, 0, b});  // simplex 5
  const Certificate c = certify(mesh, wave_speed_one());
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.nonconforming_faces, 1);
  const auto bad = of_kind(c, "non-conforming");
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad[0].vertices, (std::vector<long>{0, 3}));
  EXPECT_EQ(bad[0].value, "face in 4 simplices");
  EXPECT_EQ(c.interior_faces, 2);   // the pole 1-3 and face 2-3
  EXPECT_EQ(c.boundary_faces, 10);  // the slab's 6 and the fins' other 4
  EXPECT_EQ(c.zero_volume, 0);
}

// 1 in 2D x TIME: a third tetrahedron on the pole face 0-1-3 of the 2D tent.
TEST(Attacks, FaceInThreeSimplicesTwoDimensions) {
  SpaceTimeMeshData mesh = tent_2d();
  const int fin = add_vertex(mesh, {q("1/2"), q("1/2"), q("1")});
  add_simplex(mesh, {0, 1, 3, fin});  // simplex 4
  const Certificate c = certify(mesh, wave_speed_one());
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.nonconforming_faces, 1);
  const auto bad = of_kind(c, "non-conforming");
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad[0].vertices, (std::vector<long>{0, 1, 3}));
  EXPECT_EQ(bad[0].value, "face in 3 simplices");
  EXPECT_EQ(c.interior_faces, 3);  // the other three pole faces
  EXPECT_EQ(c.zero_volume, 0);
}

// 2 in 2D x TIME (1D: mutation_test, SwappedTopAndBottomOfTent): two tetrahedra on the
// flat face (0,0,0) (1,0,0) (0,1,0) whose opposite vertices both lie above it. The face is
// causal (gradient 0) but gives no order edge: not conforming, nothing else wrong.
TEST(Attacks, SharedFaceWithBothSimplicesAboveTwoDimensions) {
  const SpaceTimeMeshData mesh = make_mesh(2,
                                           {{q("0"), q("0"), q("0")},
                                            {q("1"), q("0"), q("0")},
                                            {q("0"), q("1"), q("0")},
                                            {q("1/4"), q("1/4"), q("1")},
                                            {q("1/4"), q("1/4"), q("2")}},
                                           {{0, 1, 2, 3}, {0, 1, 2, 4}});
  const Certificate c = certify(mesh, wave_speed_one());
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.interior_faces, 1);
  EXPECT_EQ(c.nonconforming_faces, 1);
  EXPECT_TRUE(names(of_kind(c, "non-conforming"), 0, 1));
  EXPECT_EQ(c.causal_faces, 1);
  EXPECT_EQ(c.zero_volume, 0);
  EXPECT_TRUE(c.acyclic);
  EXPECT_EQ(c.levels, 1);  // no edge across a non-conforming face
}

// 3. A fold over a tent pole: tent 1 of the capped slab alone, with simplex 1 flipped
// across the vertical pole 1-3 (its base corner moved from (2, 0) to (1/2, 0)), so both
// triangles lie left of the pole and overlap. The pole is vertical, so it is decided
// non-causal without arithmetic; the conformity test must still run on it.
TEST(Attacks, FoldOverTentPoleIsNonConforming) {
  const SpaceTimeMeshData valid =
      make_mesh(1, {{q("0"), q("0")}, {q("1"), q("0")}, {q("2"), q("0")}, {q("1"), q("1")}},
                {{0, 1, 3}, {1, 2, 3}});
  ASSERT_TRUE(certify(valid, wave_speed_one()).certified);
  SpaceTimeMeshData folded = valid;
  set_vertex(folded, 2, {q("1/2"), q("0")});
  const Certificate c = certify(folded, wave_speed_one());
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.zero_volume, 0);
  EXPECT_EQ(c.interior_faces, 1);
  EXPECT_EQ(c.noncausal_faces, 1);
  // The folded triangles overlap: their bottom faces overlap too (a crack).
  EXPECT_EQ(c.cracked_faces, 1);
  EXPECT_EQ(c.nonconforming_faces, 2);
  const auto bad = of_kind(c, "non-conforming");
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_TRUE(names(bad, 0, 1));
  EXPECT_EQ(bad[0].vertices, (std::vector<long>{1, 3}));
  EXPECT_EQ(c.k, 2);
}

// 3 in 2D x TIME: tetrahedron 1 of the 2D tent (0 1 3 4) flipped across the pole face
// 0-1-3 (the plane x = 0): corner 4 moved from (-1, 0) to (1/2, 1), on the side of 2.
// Only the two tetrahedra 0 and 1 are kept.
TEST(Attacks, FoldOverTentPoleTwoDimensions) {
  SpaceTimeMeshData mesh = tent_2d();
  mesh.simplices.resize(8);
  mesh.simplex_lines.resize(2);
  ASSERT_TRUE(certify(mesh, wave_speed_one()).certified);
  set_vertex(mesh, 4, {q("1/2"), q("1"), q("0")});
  const Certificate c = certify(mesh, wave_speed_one());
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.zero_volume, 0);
  EXPECT_EQ(c.interior_faces, 1);
  EXPECT_GE(c.cracked_faces, 1);  // the overlapping tetrahedra's boundary faces overlap
  EXPECT_EQ(c.nonconforming_faces - c.cracked_faces, 1);
  const auto bad = of_kind(c, "non-conforming");
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_TRUE(names(bad, 0, 1));
  EXPECT_EQ(bad[0].vertices, (std::vector<long>{0, 1, 3}));
}

// 4. A simplex naming the same vertex id twice (no welding involved): zero volume, and it
// contributes no faces (so face 0-3 is not "in three simplices").
TEST(Attacks, RepeatedVertexIdIsZeroVolume) {
  SpaceTimeMeshData mesh = capped_slab();
  add_simplex(mesh, {0, 3, 3});  // simplex 4
  const Certificate c = certify(mesh, wave_speed_one());
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.zero_volume, 1);
  EXPECT_EQ(c.smallest_volume, Rational(0));
  const auto zero = of_kind(c, "zero-volume");
  ASSERT_EQ(zero.size(), 1u);
  EXPECT_EQ(zero[0].simplex, 4);
  EXPECT_EQ(zero[0].vertices, (std::vector<long>{0, 3, 3}));
  EXPECT_EQ(c.nonconforming_faces, 0);
  EXPECT_EQ(c.interior_faces, 3);  // as in the capped slab
  EXPECT_EQ(c.boundary_faces, 6);
  EXPECT_EQ(c.total_volume, Rational(2));
}

TEST(Attacks, RepeatedVertexIdIsZeroVolumeTwoDimensions) {
  SpaceTimeMeshData mesh = tent_2d();
  add_simplex(mesh, {0, 2, 1, 2});  // simplex 4
  const Certificate c = certify(mesh, wave_speed_one());
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.zero_volume, 1);
  EXPECT_TRUE(names(of_kind(c, "zero-volume"), 4));
  EXPECT_EQ(c.nonconforming_faces, 0);
  EXPECT_EQ(c.interior_faces, 4);
  EXPECT_EQ(c.boundary_faces, 8);
}

// 5. Mixed orientation. The capped slab lists every triangle counter-clockwise
// (determinant +1 each); listing simplices 1 and 3 clockwise changes nothing the
// certifier decides: orientation is not normalised by other tools, so either is accepted.
TEST(Attacks, MixedOrientationStillCertified) {
  SpaceTimeMeshData mesh = capped_slab();
  std::swap(mesh.simplices[3], mesh.simplices[4]);   // simplex 1: (2 1 3)
  std::swap(mesh.simplices[9], mesh.simplices[10]);  // simplex 3: (5 2 3)
  CertifyOptions options = wave_speed_one();
  options.domain_volume = Rational(2);
  options.max_group = 2;
  const Certificate c = certify(mesh, options);
  EXPECT_TRUE(c.certified);
  EXPECT_TRUE(c.violations.empty());
  EXPECT_EQ(c.nonconforming_faces, 0);
  EXPECT_EQ(c.total_volume, Rational(2));
  EXPECT_EQ(c.k, 2);
  EXPECT_EQ(c.levels, 2);
  EXPECT_EQ(c.group_of, (std::vector<int>{0, 0, 1, 2}));
  EXPECT_EQ(c.level_of, (std::vector<int>{0, 0, 1, 1}));
}

// 5 in 2D x TIME: the prism with tetrahedron 1 reversed (checked mixed here).
TEST(Attacks, MixedOrientationStillCertifiedTwoDimensions) {
  SpaceTimeMeshData mesh = prism();
  const int before = orientation_of(mesh, 1);
  std::swap(mesh.simplices[4], mesh.simplices[5]);  // simplex 1: (2 1 3 4)
  ASSERT_EQ(orientation_of(mesh, 1), -before);
  ASSERT_TRUE(orientation_of(mesh, 0) != orientation_of(mesh, 1) ||
              orientation_of(mesh, 2) != orientation_of(mesh, 1));
  const Certificate c = certify(mesh, wave_speed_one());
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.nonconforming_faces, 0);
  EXPECT_EQ(c.causal_faces, 2);
  EXPECT_EQ(c.levels, 3);
  EXPECT_EQ(c.level_of, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(c.total_volume, Rational(1, 8));
}

// 6. Time reversed (t -> -t everywhere). The cone is symmetric in time, conformity and
// volumes are invariant under the reflection, so a valid mesh stays valid with the same
// k and number of levels; only the direction of every causal face flips, so the group
// graph's edges reverse: tent 1 (simplices 0, 1), first before, is now solved last.
TEST(Attacks, TimeReversedReversesTheOrder) {
  CertifyOptions options = wave_speed_one();
  options.domain_volume = Rational(2);
  options.max_group = 2;
  const Certificate forward = certify(capped_slab(), options);
  const Certificate c = certify(time_reversed(capped_slab()), options);
  EXPECT_TRUE(c.certified);
  EXPECT_TRUE(c.violations.empty());
  EXPECT_EQ(c.causal_faces, forward.causal_faces);
  EXPECT_EQ(c.groups, forward.groups);
  EXPECT_EQ(c.k, forward.k);
  EXPECT_EQ(c.levels, forward.levels);
  EXPECT_EQ(c.total_volume, forward.total_volume);
  EXPECT_EQ(c.slab_height, Rational(1));
  EXPECT_EQ(forward.level_of, (std::vector<int>{0, 0, 1, 1}));
  EXPECT_EQ(c.level_of, (std::vector<int>{1, 1, 0, 0}));
  EXPECT_EQ(c.group_of, (std::vector<int>{2, 2, 0, 1}));
}

// 6 in 2D x TIME: the prism's chain 0 below 1 below 2 becomes 2 below 1 below 0; and the
// cyclic mesh of mutation_test (CausalityCycleBetweenGroups) stays cyclic.
TEST(Attacks, TimeReversedTwoDimensionsAndCycle) {
  const Certificate c = certify(time_reversed(prism()), wave_speed_one());
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.levels, 3);
  EXPECT_EQ(c.level_of, (std::vector<int>{2, 1, 0}));
  EXPECT_EQ(c.total_volume, Rational(1, 8));

  const SpaceTimeMeshData cyclic = make_mesh(1,
                                             {{q("0"), q("0")},
                                              {q("2"), q("-1/2")},
                                              {q("2"), q("1/2")},
                                              {q("-1/8"), q("-1")},
                                              {q("-1/8"), q("1")}},
                                             {{0, 1, 3}, {0, 1, 2}, {0, 2, 4}, {0, 3, 4}});
  ASSERT_FALSE(certify(cyclic, wave_speed_one()).acyclic);
  const Certificate reversed = certify(time_reversed(cyclic), wave_speed_one());
  EXPECT_FALSE(reversed.certified);
  EXPECT_FALSE(reversed.acyclic);
  EXPECT_EQ(reversed.levels, 0);
  EXPECT_EQ(of_kind(reversed, "cycle").size(), 2u);
}

// 7. Tent 1's apex 10^-40 above its cone position (1, 1): faces 0-3 and 2-3 have slope
// 1 + 10^-40 > 1, not causal, all four simplices one group (k = 4 > K = 2). 10^-40 below:
// slope 1 - 10^-40, causal, the capped slab's verdict. Neither is a double: decided on
// rationals. The slope ratio reported (a double, for messages) is 1 in both cases.
TEST(Attacks, ApexTenToTheMinusFortyAboveAndBelowTheCone) {
  CertifyOptions options = wave_speed_one();
  options.max_group = 2;
  SpaceTimeMeshData above = capped_slab();
  set_vertex(above, 3, {q("1"), q("1") + q("1e-40")});
  const Certificate up = certify(above, options);
  EXPECT_EQ(up.arithmetic, "rationals");
  EXPECT_FALSE(up.certified);
  EXPECT_EQ(up.noncausal_faces, 3);
  EXPECT_EQ(up.causal_faces, 0);
  EXPECT_EQ(up.k, 4);
  EXPECT_EQ(up.k_ok, false);
  const auto faces = of_kind(up, "non-causal");
  EXPECT_TRUE(names(faces, 0, 2));
  EXPECT_TRUE(names(faces, 1, 3));
  EXPECT_EQ(of_kind(up, "group-too-large").size(), 1u);
  EXPECT_EQ(up.largest_slope_ratio, 1.0);

  SpaceTimeMeshData below = capped_slab();
  set_vertex(below, 3, {q("1"), q("1") - q("1e-40")});
  const Certificate down = certify(below, options);
  EXPECT_EQ(down.arithmetic, "rationals");
  EXPECT_TRUE(down.certified);
  EXPECT_EQ(down.causal_faces, 2);
  EXPECT_EQ(down.noncausal_faces, 1);  // the pole
  EXPECT_EQ(down.k, 2);
  EXPECT_EQ(down.levels, 2);
  EXPECT_EQ(down.level_of, (std::vector<int>{0, 0, 1, 1}));
  EXPECT_EQ(down.largest_slope_ratio, 1.0);
}

// 8. Slope 0.1 read as a decimal (exactly 1/10) against double(0.1) =
// 0.1000000000000000055511151231257827021181583404541015625 (a hair above 1/10). The face
// (0,0)-(1,t) of the split square (diagonal of (0,0) (1,0) (1,t) (0,1)) has slope t:
//   t = 1/10,        cone 1/10:        on the cone, causal;
//   t = double(0.1), cone 1/10:        above it, not causal;
//   t = double(0.1), cone double(0.1): on the cone, causal (all doubles: fast path);
//   t = 1/10,        cone double(0.1): below it, causal.
TEST(Attacks, DecimalTenthAgainstDoubleTenth) {
  const Rational tenth = q("0.1");
  const Rational double_tenth = q("0.1000000000000000055511151231257827021181583404541015625");
  ASSERT_EQ(tenth, Rational(1, 10));
  ASSERT_EQ(double_tenth, to_rational(0.1));
  ASSERT_GT(double_tenth, tenth);
  const auto run = [](const Rational& t, const Rational& slope) {
    const SpaceTimeMeshData mesh =
        make_mesh(1, {{q("0"), q("0")}, {q("1"), q("0")}, {q("1"), t}, {q("0"), q("1")}},
                  {{0, 1, 2}, {0, 2, 3}});
    CertifyOptions options;
    options.cones = {ExactCone::from_slope(slope)};
    options.max_group = 1;
    return certify(mesh, options);
  };
  const Certificate exact_exact = run(tenth, tenth);
  EXPECT_EQ(exact_exact.arithmetic, "rationals");
  EXPECT_EQ(exact_exact.causal_faces, 1);
  EXPECT_EQ(exact_exact.levels, 2);
  EXPECT_TRUE(exact_exact.certified);

  const Certificate double_exact = run(double_tenth, tenth);
  EXPECT_EQ(double_exact.arithmetic, "rationals");
  EXPECT_EQ(double_exact.noncausal_faces, 1);
  EXPECT_EQ(double_exact.k, 2);
  EXPECT_FALSE(double_exact.certified);
  EXPECT_TRUE(names(of_kind(double_exact, "non-causal"), 0, 1));

  const Certificate double_double = run(double_tenth, double_tenth);
  EXPECT_EQ(double_double.arithmetic, "filtered doubles");
  EXPECT_EQ(double_double.causal_faces, 1);
  EXPECT_EQ(double_double.levels, 2);
  EXPECT_TRUE(double_double.certified);

  const Certificate exact_double = run(tenth, double_tenth);
  EXPECT_EQ(exact_double.arithmetic, "rationals");
  EXPECT_EQ(exact_double.causal_faces, 1);
  EXPECT_TRUE(exact_double.certified);
}

// 9. The capped slab scaled by s in space and time (face slopes unchanged): the same
// verdict, k, levels and order at 2^-1000 and 2^1000 (exact doubles: the filter's products
// under- and overflow, the exact stages decide) and 10^-300 and 10^300 (rationals).
// Volume 2 s^2, height s.
TEST(Attacks, ScaledCappedSlabKeepsItsVerdict) {
  struct Scale {
    Rational s;
    const char* arithmetic;
  };
  const Scale scales[] = {{to_rational(std::ldexp(1.0, -1000)), "filtered doubles"},
                          {to_rational(std::ldexp(1.0, 1000)), "filtered doubles"},
                          {q("1e-300"), "rationals"},
                          {q("1e300"), "rationals"}};
  for (const Scale& scale : scales) {
    SCOPED_TRACE(approximate_decimal(scale.s, 3));
    CertifyOptions options = wave_speed_one();
    options.domain_volume = Rational(2) * scale.s;
    options.max_group = 2;
    const Certificate c = certify(scaled(capped_slab(), scale.s), options);
    EXPECT_EQ(c.arithmetic, scale.arithmetic);
    EXPECT_TRUE(c.certified);
    EXPECT_TRUE(c.violations.empty());
    EXPECT_EQ(c.causal_faces, 2);
    EXPECT_EQ(c.groups, 3);
    EXPECT_EQ(c.k, 2);
    EXPECT_EQ(c.levels, 2);
    EXPECT_EQ(c.group_of, (std::vector<int>{0, 0, 1, 2}));
    EXPECT_EQ(c.level_of, (std::vector<int>{0, 0, 1, 1}));
    EXPECT_EQ(c.slab_height, scale.s);
    EXPECT_EQ(c.total_volume, Rational(2) * scale.s * scale.s);
    EXPECT_EQ(c.volume_ok, true);
    EXPECT_EQ(c.smallest_volume, scale.s * scale.s / 2);
  }
}

// 9 in 2D x TIME: the prism scaled by 2^-1000 and 2^1000 (fourth powers of the scale in the
// cone margins).
TEST(Attacks, ScaledPrismKeepsItsVerdictTwoDimensions) {
  for (const int e : {-1000, 1000}) {
    SCOPED_TRACE(e);
    const Rational s = to_rational(std::ldexp(1.0, e));
    const Certificate c = certify(scaled(prism(), s), wave_speed_one());
    EXPECT_EQ(c.arithmetic, "filtered doubles");
    EXPECT_TRUE(c.certified);
    EXPECT_EQ(c.causal_faces, 2);
    EXPECT_EQ(c.levels, 3);
    EXPECT_EQ(c.level_of, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(c.total_volume, Rational(1, 8) * s * s * s);
  }
}

// 10. One ulp off the cone at extreme exponents. The split square (0,0) (s,0) (s,t) (0,s)
// under wave speed 1, diagonal (0,0)-(s,t): t = s is exactly on the cone (causal), t =
// nextafter(s, inf) one ulp steeper (not causal). s = 2^-1020 (the margin s^2 - t^2 is
// about -2^-2091, far below the smallest double) and s = 2^970 (s^2 overflows). Built as
// doubles and passed exactly.
TEST(Attacks, OneUlpOffTheConeAtExtremeExponents) {
  for (const int e : {-1020, 970}) {
    SCOPED_TRACE(e);
    const double s = std::ldexp(1.0, e);
    const auto run = [s](double t) {
      const SpaceTimeMeshData mesh = make_mesh(1,
                                               {{to_rational(0.0), to_rational(0.0)},
                                                {to_rational(s), to_rational(0.0)},
                                                {to_rational(s), to_rational(t)},
                                                {to_rational(0.0), to_rational(s)}},
                                               {{0, 1, 2}, {0, 2, 3}});
      CertifyOptions options = wave_speed_one();
      options.max_group = 1;
      return certify(mesh, options);
    };
    const Certificate on = run(s);
    EXPECT_EQ(on.arithmetic, "filtered doubles");
    EXPECT_EQ(on.causal_faces, 1);
    EXPECT_EQ(on.levels, 2);
    EXPECT_TRUE(on.certified);
    const Certificate off = run(std::nextafter(s, std::numeric_limits<double>::infinity()));
    EXPECT_EQ(off.arithmetic, "filtered doubles");
    EXPECT_EQ(off.noncausal_faces, 1);
    EXPECT_EQ(off.k, 2);
    EXPECT_FALSE(off.certified);
    EXPECT_TRUE(names(of_kind(off, "non-causal"), 0, 1));
  }
}

// 10 in 2D x TIME: the face (0,0,0) (5s,0,3s) (0,5s,4s) has gradient (3/5, 4/5), of length
// exactly 1: on the cone. Raising the last time by one ulp makes it steeper. Tetrahedra
// below (apex (s, s, -s)) and above (apex (s, s, 10s)) share it. The margin holds fourth
// powers of s: 2^-4080 and 2^3880.
TEST(Attacks, OneUlpOffTheConeAtExtremeExponentsTwoDimensions) {
  for (const int e : {-1020, 970}) {
    SCOPED_TRACE(e);
    const double s = std::ldexp(1.0, e);
    const auto run = [s](double t) {
      const auto r = [](double x) { return to_rational(x); };
      const SpaceTimeMeshData mesh = make_mesh(2,
                                               {{r(0), r(0), r(0)},
                                                {r(5 * s), r(0), r(3 * s)},
                                                {r(0), r(5 * s), r(t)},
                                                {r(s), r(s), r(-s)},
                                                {r(s), r(s), r(10 * s)}},
                                               {{0, 1, 2, 3}, {0, 1, 2, 4}});
      CertifyOptions options = wave_speed_one();
      options.max_group = 1;
      return certify(mesh, options);
    };
    const Certificate on = run(4 * s);
    EXPECT_EQ(on.arithmetic, "filtered doubles");
    EXPECT_EQ(on.nonconforming_faces, 0);
    EXPECT_EQ(on.causal_faces, 1);
    EXPECT_EQ(on.levels, 2);
    EXPECT_EQ(on.level_of, (std::vector<int>{0, 1}));
    EXPECT_TRUE(on.certified);
    const Certificate off = run(std::nextafter(4 * s, std::numeric_limits<double>::infinity()));
    EXPECT_EQ(off.arithmetic, "filtered doubles");
    EXPECT_EQ(off.noncausal_faces, 1);
    EXPECT_EQ(off.k, 2);
    EXPECT_FALSE(off.certified);
    EXPECT_TRUE(names(of_kind(off, "non-causal"), 0, 1));
  }
}

}  // namespace
}  // namespace tents::verify
