// An unstructured tetrahedral mesh of [0,1]^2 x [0,1] made by gmsh (data/gmsh-box.geo),
// read as 2D x TIME (t = third coordinate) and judged with wave speed 1. Nobody pitched it:
// the certifier must give an honest verdict, whatever it is.

#include <gtest/gtest.h>

#include <iostream>

#include "tents/meshes/readers.hpp"
#include "test_meshes.hpp"

namespace tents::verify {
namespace {

using namespace testing;

TEST(GmshBox, HonestVerdictWithWaveSpeedOne) {
  const SpaceTimeMeshData mesh = read_spacetime_mesh(TENTS_CERTIFY_DATA_DIR "/gmsh-box.msh");
  CertifyOptions options = wave_speed_one();
  options.domain_volume = Rational(1);
  const Certificate c = certify(mesh, options);
  write_summary(c, std::cout);
  // Recorded verdict (gmsh 4.8.4, the committed .msh): NOT CERTIFIED. 141 vertices, 390
  // tetrahedra; volumes fine (exact total 1 = 1 x 1: the mesh covers the box), conforming;
  // 653 interior faces of which only 182 are causal (471 steeper than slope 1, up to 728
  // times the bound): the simplices fall into 24 groups, the largest of 179, and the group
  // graph has a cycle of two groups (large non-convex groups wrap around each other).
  // The coordinates are 16-digit decimals, not doubles, so everything ran on rationals.
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.arithmetic, "rationals");
  EXPECT_EQ(c.simplices, 390);
  EXPECT_EQ(c.zero_volume, 0);
  EXPECT_EQ(c.nonconforming_faces, 0);
  EXPECT_EQ(c.interior_faces, 653);
  EXPECT_EQ(c.boundary_faces, 254);
  EXPECT_EQ(c.causal_faces, 182);
  EXPECT_EQ(c.groups, 24);
  EXPECT_EQ(c.k, 179);
  EXPECT_FALSE(c.acyclic);
  EXPECT_EQ(c.volume_ok, true);
  EXPECT_EQ(c.total_volume, Rational(1));
  // The reported cycle closes: each entry's upper group is the next entry's lower group.
  const auto cycle = of_kind(c, "cycle");
  ASSERT_GE(cycle.size(), 2u);
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    const Violation& next = cycle[(i + 1) % cycle.size()];
    EXPECT_EQ(c.group_of[cycle[i].other_simplex], c.group_of[next.simplex]);
    EXPECT_NE(c.group_of[cycle[i].simplex], c.group_of[cycle[i].other_simplex]);
  }
}

}  // namespace
}  // namespace tents::verify
