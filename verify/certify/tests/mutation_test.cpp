// Mutations of correct tent meshes: each breaks one thing, and the certifier must say what
// and name the simplex. Fixtures in test_meshes.hpp (capped_slab: simplices 0 (0 1 3),
// 1 (1 2 3), 2 (0 3 4), 3 (2 5 3); vertex 3 = (1, 1) is tent 1's apex, vertex 1 = (1, 0) its
// base).

#include <gtest/gtest.h>

#include "test_meshes.hpp"

namespace tents::verify {
namespace {

using namespace testing;

TEST(Mutation, RaisedApexMakesFaceNonCausal) {
  SpaceTimeMeshData mesh = capped_slab();
  set_vertex(mesh, 3, {q("1"), q("1.25")});  // faces 0-3 and 2-3 now have slope 5/4 > 1
  CertifyOptions options = wave_speed_one();
  options.max_group = 2;
  const Certificate c = certify(mesh, options);
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.k_ok, false);
  EXPECT_EQ(c.k, 4);  // all three tents merged into one group
  EXPECT_EQ(c.groups, 1);
  EXPECT_EQ(c.noncausal_faces, 3);
  EXPECT_EQ(c.largest_slope_ratio, 1.25);
  const auto faces = of_kind(c, "non-causal");
  EXPECT_TRUE(names(faces, 0, 2));  // face 0-3 joins tent 1 to the tent at x = 0
  EXPECT_TRUE(names(faces, 1, 3));  // face 2-3 joins it to the tent at x = 2
  EXPECT_EQ(of_kind(c, "group-too-large").size(), 1u);
  EXPECT_EQ(c.zero_volume + c.nonconforming_faces, 0);
  EXPECT_TRUE(c.acyclic);
}

TEST(Mutation, ApexAtBaseTimeGivesZeroVolume) {
  SpaceTimeMeshData mesh = capped_slab();
  set_vertex(mesh, 3, {q("1"), q("0")});  // the apex on its base: tent 1 is flat
  const Certificate c = certify(mesh, wave_speed_one());
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.zero_volume, 2);
  EXPECT_EQ(c.smallest_volume, Rational(0));
  const auto zero = of_kind(c, "zero-volume");
  EXPECT_TRUE(names(zero, 0));
  EXPECT_TRUE(names(zero, 1));
  EXPECT_FALSE(names(zero, 2));
}

TEST(Mutation, DuplicatedSimplexIsNonConforming) {
  SpaceTimeMeshData mesh = capped_slab();
  mesh.simplices.insert(mesh.simplices.end(), {0, 3, 4});  // simplex 4 = a copy of 2
  mesh.simplex_lines.push_back(99);
  const Certificate c = certify(mesh, wave_speed_one());
  EXPECT_FALSE(c.certified);
  // Face 0-3 is in three simplices (0, 2, 4); faces 0-4 and 3-4 in two whose opposite
  // vertices coincide (so they are not strictly on opposite sides).
  EXPECT_EQ(c.nonconforming_faces, 3);
  const auto bad = of_kind(c, "non-conforming");
  EXPECT_TRUE(names(bad, 2, 4));
  EXPECT_TRUE(names(bad, 0, 2));
  EXPECT_EQ(c.zero_volume, 0);
}

TEST(Mutation, DeletedSimplexBreaksVolume) {
  SpaceTimeMeshData mesh = capped_slab();
  mesh.simplices.resize(9);  // drop simplex 3 (the tent at x = 2)
  mesh.simplex_lines.resize(3);
  CertifyOptions options = wave_speed_one();
  options.domain_volume = Rational(2);
  const Certificate c = certify(mesh, options);
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.volume_ok, false);
  EXPECT_EQ(c.total_volume, Rational(3, 2));
  // The missing simplex cannot be named; the report gives both volumes, and the face it
  // shared with simplex 1 (2-3) is now on the boundary.
  const auto mismatch = of_kind(c, "volume-mismatch");
  ASSERT_EQ(mismatch.size(), 1u);
  EXPECT_NE(mismatch[0].value.find("total 3/2, expected 2"), std::string::npos);
  EXPECT_EQ(c.boundary_faces, 5);  // 6 - 2 (simplex 3's) + 1 (face 2-3)
  EXPECT_EQ(c.interior_faces, 2);
}

// Swapping the coordinates of tent 1's base (vertex 1) and apex (vertex 3). Tent 1's own
// triangles are the same point sets, but the neighbouring tents use vertex 3 as their
// lower corner, so simplex 2 becomes (0,0) (1,0) (0,1): it now overlaps simplex 0 from the
// same side of their shared face 0-3 (the segment (0,0)-(1,0)), and simplex 3 does the same
// with simplex 1 across face 2-3. What is decided: conformity fails on exactly those two
// faces. Volumes stay non-zero and even the total (2) still matches domain x height, since
// overlaps count twice: the volume alone cannot see it, the face test does. Causality is
// unchanged (the pole is still vertical, the shared faces are flat), k = 2.
TEST(Mutation, SwappedTopAndBottomOfTent) {
  SpaceTimeMeshData mesh = capped_slab();
  set_vertex(mesh, 1, {q("1"), q("1")});
  set_vertex(mesh, 3, {q("1"), q("0")});
  CertifyOptions options = wave_speed_one();
  options.domain_volume = Rational(2);
  const Certificate c = certify(mesh, options);
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.zero_volume, 0);
  EXPECT_EQ(c.nonconforming_faces - c.cracked_faces, 2);
  const auto bad = of_kind(c, "non-conforming");
  EXPECT_TRUE(names(bad, 0, 2));
  EXPECT_TRUE(names(bad, 1, 3));
  EXPECT_EQ(c.k, 2);
  EXPECT_TRUE(c.acyclic);  // no order edge across a non-conforming face
}

// Can a conforming mesh whose inter-group faces are all causal have a cyclic group graph?
// Yes, as soon as a group is not convex: a C-shaped group wrapping around another one lies
// both below and above it. Five points around vertex 0 = a = (0, 0):
//   b = (2, -1/2), c = (2, 1/2), d = (-1/8, -1), e = (-1/8, 1),
// four triangles filling a neighbourhood of a (a is interior, the mesh is conforming):
//   0 = B (a b d), 1 = M (a b c), 2 = T (a c e), 3 = S (a d e).
// a-d and a-e have slope 8 (non-causal), so B, S, T are one C-shaped group around M; a-b
// (slope -1/4) has M above B, a-c (slope 1/4) has T above M: B -> M -> T, a cycle of two
// groups. A tent mesh never does this (a tent is star-shaped around its pole and the
// pitching order is a topological order), but the certifier cannot assume it was pitched.
TEST(Mutation, CausalityCycleBetweenGroups) {
  const SpaceTimeMeshData mesh = make_mesh(1,
                                           {{q("0"), q("0")},
                                            {q("2"), q("-1/2")},
                                            {q("2"), q("1/2")},
                                            {q("-1/8"), q("-1")},
                                            {q("-1/8"), q("1")}},
                                           {{0, 1, 3}, {0, 1, 2}, {0, 2, 4}, {0, 3, 4}});
  const Certificate c = certify(mesh, wave_speed_one());
  EXPECT_FALSE(c.certified);
  EXPECT_FALSE(c.acyclic);
  EXPECT_EQ(c.levels, 0);
  EXPECT_EQ(c.zero_volume + c.nonconforming_faces, 0);
  EXPECT_EQ(c.interior_faces, 4);
  EXPECT_EQ(c.groups, 2);
  EXPECT_EQ(c.k, 3);
  const auto cycle = of_kind(c, "cycle");
  ASSERT_EQ(cycle.size(), 2u);
  // Each entry: the simplex below, the one above, and the face between them.
  for (const Violation& v : cycle) {
    EXPECT_TRUE(v.simplex == 0 || v.simplex == 1) << v.simplex;
    const long above = v.simplex == 0 ? 1 : 2;
    const std::vector<long> face =
        v.simplex == 0 ? std::vector<long>{0, 1} : std::vector<long>{0, 2};
    EXPECT_EQ(v.other_simplex, above);
    EXPECT_EQ(v.vertices, face);
  }
  EXPECT_EQ(c.level_of, (std::vector<int>{-1, -1, -1, -1}));
}

}  // namespace
}  // namespace tents::verify
