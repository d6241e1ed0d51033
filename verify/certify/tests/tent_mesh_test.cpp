// Tent meshes made by hand: what a correct pitcher produces must certify, with the exact
// figures worked out in the comments.

#include <gtest/gtest.h>

#include <sstream>

#include "test_meshes.hpp"

namespace tents::verify {
namespace {

using namespace testing;

TEST(TentMesh, TwoTentsCertifyWithKTwo) {
  const Certificate c = certify(two_tents(), wave_speed_one());
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.numbers, "exact");
  EXPECT_EQ(c.arithmetic, "filtered doubles");
  EXPECT_EQ(c.zero_volume, 0);
  EXPECT_EQ(c.interior_faces, 2);  // the pole 1-3 and the tent boundary 0-3
  EXPECT_EQ(c.boundary_faces, 5);
  EXPECT_EQ(c.nonconforming_faces, 0);
  EXPECT_EQ(c.causal_faces, 1);
  EXPECT_EQ(c.noncausal_faces, 1);
  EXPECT_EQ(c.groups, 2);
  EXPECT_EQ(c.k, 2);
  EXPECT_TRUE(c.acyclic);
  EXPECT_EQ(c.levels, 2);
  // Areas 1/2 + 1/2 + 1: exactly 2; the smallest is 1/2; t runs from 0 to 2.
  EXPECT_EQ(c.total_volume, Rational(2));
  EXPECT_EQ(c.smallest_volume, Rational(1, 2));
  EXPECT_EQ(c.slab_height, Rational(2));
  EXPECT_EQ(c.largest_slope_ratio, 1.0);  // face 0-3 lies exactly on the cone
  EXPECT_EQ(c.group_of, (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(c.level_of, (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(c.largest_group, 0);
  // Conformity reads decision 1's exact signs and the pole needs no cone test, and around
  // each interior vertex the wedges' own signs decide the winding: no filtered decision.
  EXPECT_EQ(c.filter_decisions, 0u);
  // Face 0-3 has margin exactly 0: the filter cannot certify a zero that came out of
  // rounded operations, so that one decision falls back to rationals.
  EXPECT_EQ(c.exact_decisions, 1u);
}

TEST(TentMesh, CappedSlabCoversTheDomain) {
  CertifyOptions options = wave_speed_one();
  options.domain_volume = Rational(2);
  options.max_group = 2;
  const Certificate c = certify(capped_slab(), options);
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.volume_ok, true);
  EXPECT_EQ(c.k_ok, true);
  EXPECT_EQ(c.total_volume, Rational(2));
  EXPECT_EQ(c.slab_height, Rational(1));
  EXPECT_EQ(c.groups, 3);
  EXPECT_EQ(c.levels, 2);
  // Solve order: tent 1 first, then the tents at x = 0 and x = 2 (by smallest simplex).
  EXPECT_EQ(c.group_of, (std::vector<int>{0, 0, 1, 2}));
  EXPECT_EQ(c.level_of, (std::vector<int>{0, 0, 1, 1}));
  EXPECT_TRUE(c.violations.empty());
}

// The file's per-vertex slopes are the cone when no field is given; a field overrides them.
TEST(TentMesh, ConesFromTheFileOrTheOptions) {
  SpaceTimeMeshData mesh = two_tents();
  EXPECT_THROW(certify(mesh, CertifyOptions{}), InputError);
  mesh.slopes = std::vector<Rational>(5, Rational(1));
  EXPECT_TRUE(certify(mesh, CertifyOptions{}).certified);
  (*mesh.slopes)[3] = Rational(0);
  try {
    certify(mesh, CertifyOptions{});
    ADD_FAILURE() << "a zero slope was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 8);  // the line of vertex 3
  }
  CertifyOptions wrong_count;
  wrong_count.cones = std::vector<ExactCone>(2, ExactCone::from_slope(Rational(1)));
  EXPECT_THROW(certify(mesh, wrong_count), InputError);
  // Slope 1/2 everywhere: faces 0-3 and 3-4 (slope 1) are now too steep: one group of 3.
  CertifyOptions half;
  half.cones = {ExactCone::from_slope(Rational(1, 2))};
  const Certificate c = certify(mesh, half);
  EXPECT_EQ(c.k, 3);
  EXPECT_EQ(c.groups, 1);
  EXPECT_TRUE(c.certified);  // no K asked
}

}  // namespace
}  // namespace tents::verify
