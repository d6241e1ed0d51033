// Tents in 2D x TIME and 3D x TIME (4-simplices), and welding a soup of simplices.

#include <gtest/gtest.h>

#include "test_meshes.hpp"

namespace tents::verify {
namespace {

using namespace testing;

// One tent over the star of p = (0, 0): the square with corners (+-1, 0), (0, +-1), apex
// (0, 0, 1/2) under slope 1. Each top face lies in the plane t = (1 - |x| - |y|) / 2 of
// gradient length sqrt(2)/2 < 1: causal. The four faces through the pole project to
// segments: not causal, so the tent is one group of four. Volume: 4 x (1/2 x 1/2 / 3) = 1/3.
TEST(Dimensions, SingleTentInTwoDimensions) {
  const SpaceTimeMeshData mesh =
      make_mesh(2,
                {{q("0"), q("0"), q("0")},
                 {q("0"), q("0"), q("1/2")},
                 {q("1"), q("0"), q("0")},
                 {q("0"), q("1"), q("0")},
                 {q("-1"), q("0"), q("0")},
                 {q("0"), q("-1"), q("0")}},
                {{0, 1, 2, 3}, {0, 1, 3, 4}, {0, 1, 4, 5}, {0, 1, 5, 2}});
  const Certificate c = certify(mesh, wave_speed_one());
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.interior_faces, 4);
  EXPECT_EQ(c.boundary_faces, 8);
  EXPECT_EQ(c.noncausal_faces, 4);
  EXPECT_EQ(c.k, 4);
  EXPECT_EQ(c.groups, 1);
  EXPECT_EQ(c.levels, 1);
  EXPECT_EQ(c.total_volume, Rational(1, 3));
  EXPECT_EQ(c.smallest_volume, Rational(1, 12));
  EXPECT_EQ(c.largest_slope_ratio, 0.0);  // no interior face with a 2D projection
}

// A slab of two tetrahedra layers in 2D x TIME: the unit square's two triangles extruded
// from t = 0 to t = 1/4 with the standard 3-tetrahedra split of a prism; the slab's
// interior faces are the splitting ones. Used to check directions across causal faces.
TEST(Dimensions, OneDirectionPerCausalFaceInTwoDimensions) {
  // Prism over triangle (0,0) (1,0) (0,1): bottom 0 1 2, top 3 4 5. Tetrahedra
  // (0 1 2 3), (1 2 3 4), (2 3 4 5) share faces 1-2-3 and 2-3-4.
  const SpaceTimeMeshData mesh = make_mesh(2,
                                           {{q("0"), q("0"), q("0")},
                                            {q("1"), q("0"), q("0")},
                                            {q("0"), q("1"), q("0")},
                                            {q("0"), q("0"), q("1/4")},
                                            {q("1"), q("0"), q("1/4")},
                                            {q("0"), q("1"), q("1/4")}},
                                           {{0, 1, 2, 3}, {1, 2, 3, 4}, {2, 3, 4, 5}});
  const Certificate c = certify(mesh, wave_speed_one());
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.interior_faces, 2);
  EXPECT_EQ(c.causal_faces, 2);  // gradients of length sqrt(2)/4 and 1/4
  EXPECT_EQ(c.k, 1);
  EXPECT_EQ(c.levels, 3);  // 0 below 1 below 2
  EXPECT_EQ(c.level_of, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(c.total_volume, Rational(1, 8));  // the prism: 1/2 x 1/4
}

// One tent in 3D x TIME over the octahedron star of p = 0 (eight tetrahedra (0, +-e1, +-e2,
// +-e3)), apex (0, 0, 0, 1/2): eight 4-simplices, top faces of gradient length
// sqrt(3)/2 < 1. Volume 8 x (1/6 x 1/2 / 4) = 1/6.
TEST(Dimensions, SingleTentInThreeDimensions) {
  std::vector<std::vector<Rational>> points = {{q("0"), q("0"), q("0"), q("0")},
                                               {q("0"), q("0"), q("0"), q("1/2")}};
  for (int axis = 0; axis < 3; ++axis) {
    for (const char* sign : {"1", "-1"}) {
      std::vector<Rational> p(4, Rational(0));
      p[axis] = q(sign);
      points.push_back(p);  // ids 2 + 2 axis (+) and 3 + 2 axis (-)
    }
  }
  std::vector<std::vector<int>> simplices;
  for (int sx = 0; sx < 2; ++sx) {
    for (int sy = 0; sy < 2; ++sy) {
      for (int sz = 0; sz < 2; ++sz) simplices.push_back({0, 1, 2 + sx, 4 + sy, 6 + sz});
    }
  }
  const Certificate c = certify(make_mesh(3, points, simplices), wave_speed_one());
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.interior_faces, 12);  // the pole faces (0, 1, a, b): one per octahedron edge
  EXPECT_EQ(c.noncausal_faces, 12);
  EXPECT_EQ(c.boundary_faces, 16);
  EXPECT_EQ(c.k, 8);
  EXPECT_EQ(c.levels, 1);
  EXPECT_EQ(c.total_volume, Rational(1, 6));
  EXPECT_EQ(c.smallest_volume, Rational(1, 48));
}

// A soup: the split square of slope 1/4 with every triangle carrying its own copies of
// the points (as ngstents writes VTK files). Welding joins the shared diagonal.
TEST(Dimensions, WeldingJoinsASoup) {
  SpaceTimeMeshData soup = make_mesh(1,
                                     {{q("0"), q("0")},
                                      {q("1"), q("0")},
                                      {q("1"), q("1/4")},
                                      {q("0"), q("0")},
                                      {q("1"), q("1/4")},
                                      {q("0"), q("1")}},
                                     {{0, 1, 2}, {3, 4, 5}});
  CertifyOptions options = wave_speed_one();
  options.weld = false;
  const Certificate unwelded = certify(soup, options);
  EXPECT_EQ(unwelded.interior_faces, 0);
  EXPECT_EQ(unwelded.levels, 1);
  options.weld = true;
  const Certificate c = certify(soup, options);
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.welded_points, 2);
  EXPECT_EQ(c.interior_faces, 1);
  EXPECT_EQ(c.causal_faces, 1);
  EXPECT_EQ(c.levels, 2);
  // A triangle whose two corners weld into one point becomes degenerate: zero volume.
  soup.coordinates.insert(soup.coordinates.end(), {q("5"), q("0"), q("5"), q("0"), q("6"), q("1")});
  soup.vertex_lines.insert(soup.vertex_lines.end(), {20, 21, 22});
  soup.simplices.insert(soup.simplices.end(), {6, 7, 8});
  soup.simplex_lines.push_back(30);
  const Certificate degenerate = certify(soup, options);
  EXPECT_FALSE(degenerate.certified);
  EXPECT_EQ(degenerate.welded_points, 3);
  EXPECT_TRUE(names(of_kind(degenerate, "zero-volume"), 2));
}

}  // namespace
}  // namespace tents::verify
