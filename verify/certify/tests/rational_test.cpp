// Exact reading matters at the margin: a face exactly on a cone of slope 1/3 is causal, one
// 10^-30 steeper is not, and rounding both to doubles (as --numbers double does) hides it.

#include <gtest/gtest.h>

#include "tents/meshes/readers.hpp"
#include "test_meshes.hpp"

namespace tents::verify {
namespace {

using namespace testing;

// The quadrilateral (0,0) (1,0) (1,t) (0,1) split along the diagonal (0,0)-(1,t):
// simplices 0 (below) and 1 (above).
SpaceTimeMeshData split_square(const Rational& t) {
  SpaceTimeMeshData mesh =
      make_mesh(1, {{q("0"), q("0")}, {q("1"), q("0")}, {q("1"), t}, {q("0"), q("1")}},
                {{0, 1, 2}, {0, 2, 3}});
  mesh.slopes = std::vector<Rational>(4, q("1/3"));
  return mesh;
}

TEST(RationalInput, SlopeOneThirdExactlyOnTheConeIsCausal) {
  const Certificate c = certify(split_square(q("1/3")), CertifyOptions{});
  EXPECT_EQ(c.arithmetic, "rationals");
  EXPECT_EQ(c.causal_faces, 1);
  EXPECT_EQ(c.k, 1);
  EXPECT_EQ(c.levels, 2);
  EXPECT_EQ(c.level_of, (std::vector<int>{0, 1}));
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.total_volume, Rational(2, 3));  // 1/6 + 1/2
}

TEST(RationalInput, TenToTheMinusThirtyAboveTheConeIsNotCausal) {
  CertifyOptions options;
  options.max_group = 1;
  const Certificate c = certify(split_square(q("1/3") + q("1e-30")), options);
  EXPECT_EQ(c.noncausal_faces, 1);
  EXPECT_EQ(c.k, 2);
  EXPECT_FALSE(c.certified);
  EXPECT_TRUE(names(of_kind(c, "non-causal"), 0, 1));
  // Read as doubles, 1/3 and 1/3 + 1e-30 are the same double: the face looks causal.
  options.numbers_as_doubles = true;
  const Certificate rounded = certify(split_square(q("1/3") + q("1e-30")), options);
  EXPECT_EQ(rounded.numbers, "double");
  EXPECT_EQ(rounded.k, 1);
  EXPECT_TRUE(rounded.certified);
}

// Exactly-double detection decides the path: dyadic numbers within range (subnormals
// included) are doubles, 2^53 + 1 and 1/3 are not.
TEST(RationalInput, FastPathOnlyForExactDoubles) {
  const auto path = [](const Rational& x) {
    SpaceTimeMeshData mesh = split_square(q("1/4"));
    mesh.slopes = std::vector<Rational>(4, Rational(1));
    mesh.coordinates[0] = x;
    return certify(mesh, CertifyOptions{}).arithmetic;
  };
  Rational tiny(1);
  for (int i = 0; i < 1074; ++i) tiny /= 2;
  EXPECT_EQ(path(tiny), "filtered doubles");
  EXPECT_EQ(path(tiny / 2), "rationals");
  EXPECT_EQ(path(q("-0.375")), "filtered doubles");
  EXPECT_EQ(path(q("9007199254740993")), "rationals");  // 2^53 + 1
  EXPECT_EQ(path(q("9007199254740994")), "filtered doubles");
  EXPECT_EQ(path(q("0.1")), "rationals");
}

// The same two meshes read from files (native .stm, slopes in the file).
TEST(RationalInput, SlopeOneThirdFromAFile) {
  const std::string dir = TENTS_CERTIFY_DATA_DIR;
  const Certificate on = certify(read_spacetime_mesh(dir + "/one-third.stm"), CertifyOptions{});
  EXPECT_TRUE(on.certified);
  EXPECT_EQ(on.causal_faces, 1);
  CertifyOptions options;
  options.max_group = 1;
  const Certificate off = certify(read_spacetime_mesh(dir + "/one-third-plus.stm"), options);
  EXPECT_EQ(off.noncausal_faces, 1);
  EXPECT_FALSE(off.certified);
}

}  // namespace
}  // namespace tents::verify
