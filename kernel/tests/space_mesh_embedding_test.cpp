// The space mesh must be embedded (issue 17, item 4), and the manifold check costs
// O(k log k) in the star size k (item 9): regressions for both.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>

#include "tents/mesh/space_mesh.hpp"
#include "tents/number/error.hpp"
#include "tents/support/acute_meshes.hpp"
#include "test_meshes.hpp"

namespace tents {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Reader-like data with file lines: a header line, the vertices from line 2, then the
// simplices.
SpaceMeshData with_lines(int dim, const std::vector<double>& x, const std::vector<int>& s) {
  SpaceMeshData data = testing::mesh_data(dim, x, s);
  data.file = "m.sm";
  const long vertices = static_cast<long>(data.vertex_lines.size());
  for (long v = 0; v < vertices; ++v) data.vertex_lines[v] = 2 + v;
  for (std::size_t t = 0; t < data.simplex_lines.size(); ++t)
    data.simplex_lines[t] = 2 + vertices + static_cast<long>(t);
  return data;
}

struct Refusal {
  std::string message;
  long line = -1;
};

Refusal refusal(const SpaceMeshData& data, bool acute) {
  try {
    SpaceMesh::build(data, MeshOptions{acute});
  } catch (const InputError& e) {
    return {e.what(), e.line()};
  }
  return {"", -1};
}

// A fan around vertex 0 at the origin: rim vertices at the given angles (degrees) and radii,
// triangle k joining rim k and rim k + 1 (closed: the last joins the first).
SpaceMeshData fan(const std::vector<double>& degrees, const std::vector<double>& radii,
                  bool closed) {
  std::vector<double> x{0.0, 0.0};
  for (std::size_t k = 0; k < degrees.size(); ++k) {
    x.push_back(radii[k] * std::cos(degrees[k] * kPi / 180));
    x.push_back(radii[k] * std::sin(degrees[k] * kPi / 180));
  }
  const int rim = static_cast<int>(degrees.size());
  std::vector<int> s;
  for (int k = 0; k < (closed ? rim : rim - 1); ++k) {
    s.insert(s.end(), {0, 1 + k, 1 + (k + 1) % rim});
  }
  return with_lines(2, x, s);
}

TEST(SpaceMeshEmbedding, TwoAcuteTrianglesOverlappingWithoutSharingAnEdgeAreRefused) {
  // Both acute (angles about 58, 58 and 64 degrees); the second's first vertex is inside
  // the first.
  const SpaceMeshData data =
      with_lines(2, {0, 0, 1, 0, 0.5, 0.8, 0.5, 0.3, 1.5, 0.3, 1.0, 1.1}, {0, 1, 2, 3, 4, 5});
  for (const bool acute : {true, false}) {
    const Refusal r = refusal(data, acute);
    EXPECT_EQ(r.message,
              "triangles 0 (line 8) and 1 (line 9) overlap without sharing an edge (the space "
              "mesh must be embedded)");
    EXPECT_EQ(r.line, 9);
  }
}

TEST(SpaceMeshEmbedding, TenAcuteTrianglesWindingTwiceAroundAVertexAreRefused) {
  // Every facet is conforming and every triangle acute (72 degrees at the centre), but the
  // angles at vertex 0 add up to 720 degrees. Radii differ between the turns so that no two
  // vertices coincide.
  std::vector<double> degrees, radii;
  for (int k = 0; k < 10; ++k) {
    degrees.push_back(72.0 * k);
    radii.push_back(k < 5 ? 1.0 : 1.1);
  }
  const SpaceMeshData data = fan(degrees, radii, true);
  for (const bool acute : {true, false}) {
    const Refusal r = refusal(data, acute);
    EXPECT_EQ(r.message,
              "the 10 triangles around vertex 0 (line 2) wind 2 times around it (the space mesh "
              "must be embedded)");
    EXPECT_EQ(r.line, 2);
  }
}

TEST(SpaceMeshEmbedding, FiveTrianglesWindingOnceAreAccepted) {
  const SpaceMesh mesh =
      SpaceMesh::build(fan({0, 72, 144, 216, 288}, {1, 1, 1, 1, 1}, true), MeshOptions{true});
  EXPECT_FALSE(mesh.on_boundary(0));
  EXPECT_EQ(mesh.star(0).size(), 5u);
}

TEST(SpaceMeshEmbedding, OpenFanWrappingPastAFullTurnIsRefused) {
  // The centre is on the boundary, so no winding is asked of it; the first and the last
  // triangles cover the same wedge and share only the centre.
  std::vector<double> degrees, radii;
  for (int k = 0; k <= 7; ++k) {
    degrees.push_back(60.0 * k);
    radii.push_back(1.0 + 0.05 * k);
  }
  const Refusal r = refusal(fan(degrees, radii, false), true);
  EXPECT_NE(r.message.find("triangles 0 (line 11) and 6 (line 17) overlap without sharing an edge"),
            std::string::npos)
      << r.message;
}

TEST(SpaceMeshEmbedding, MeasureOfAnEmbeddedMeshIsItsArea) {
  // The unit square cut into four triangles at its centre (right angles there: not acute).
  const SpaceMesh mesh = SpaceMesh::build(
      with_lines(2, {0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5}, {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4}),
      MeshOptions{false});
  EXPECT_EQ(mesh.measure(), Rational(1));
}

TEST(SpaceMeshEmbedding, OverlappingSegmentsAreRefused) {
  // [0, 1], [1, 2] and, apart from them, [0.5, 1.5].
  const Refusal r = refusal(with_lines(1, {0, 1, 2, 0.5, 1.5}, {0, 1, 1, 2, 3, 4}), true);
  EXPECT_EQ(r.message,
            "segments 0 (line 7) and 2 (line 9) overlap without sharing a vertex (the space mesh "
            "must be embedded)");
  EXPECT_EQ(r.line, 9);
}

TEST(SpaceMeshEmbedding, SegmentsFoldingBackAreRefused) {
  // 0 -> 2 -> 1: the two segments at vertex 2 lie on the same side of it.
  EXPECT_NE(refusal(with_lines(1, {0, 1, 2}, {0, 2, 2, 1}), true).message.find("non-conforming"),
            std::string::npos);
}

TEST(SpaceMeshEmbedding, TwoOverlappingTetrahedraAreRefused) {
  std::vector<double> x{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (int i = 0; i < 12; ++i) x.push_back(x[i] + 0.2);
  const Refusal r = refusal(with_lines(3, x, {0, 1, 2, 3, 4, 5, 6, 7}), false);
  EXPECT_EQ(r.message,
            "tetrahedra 0 (line 10) and 1 (line 11) overlap without sharing a face (the space "
            "mesh must be embedded)");
  EXPECT_EQ(r.line, 11);
}

// Tetrahedra around the edge from (0, 0, -1) to (0, 0, 1) (vertices 0 and 1), their other
// vertices in the plane z = 0 at the given angles and radii, closed around the edge.
SpaceMeshData edge_fan(const std::vector<double>& degrees, const std::vector<double>& radii) {
  std::vector<double> x{0, 0, -1, 0, 0, 1};
  for (std::size_t k = 0; k < degrees.size(); ++k) {
    x.insert(x.end(), {radii[k] * std::cos(degrees[k] * kPi / 180),
                       radii[k] * std::sin(degrees[k] * kPi / 180), 0.0});
  }
  const int rim = static_cast<int>(degrees.size());
  std::vector<int> s;
  for (int k = 0; k < rim; ++k) s.insert(s.end(), {0, 1, 2 + k, 2 + (k + 1) % rim});
  return with_lines(3, x, s);
}

TEST(SpaceMeshEmbedding, TenTetrahedraWindingTwiceAroundAnEdgeAreRefused) {
  std::vector<double> degrees, radii;
  for (int k = 0; k < 10; ++k) {
    degrees.push_back(72.0 * k);
    radii.push_back(k < 5 ? 1.0 : 1.1);
  }
  const Refusal r = refusal(edge_fan(degrees, radii), false);
  EXPECT_EQ(r.message,
            "the 10 tetrahedra around edge 0-1 (vertex lines 2 and 3) wind 2 times around it "
            "(the space mesh must be embedded)");
  EXPECT_EQ(r.line, 2);
}

TEST(SpaceMeshEmbedding, FiveTetrahedraWindingOnceAreAccepted) {
  const SpaceMesh mesh =
      SpaceMesh::build(edge_fan({0, 72, 144, 216, 288}, {1, 1, 1, 1, 1}), MeshOptions{false});
  EXPECT_EQ(mesh.simplex_count(), 5);
}

TEST(SpaceMeshEmbedding, EmbeddedLatticesAndTheIcosahedralStarAreAccepted) {
  EXPECT_EQ(SpaceMesh::build(testing::equilateral_patch(20, 20), {}).simplex_count(), 800);
  EXPECT_EQ(SpaceMesh::build(testing::icosahedral_star(), {}).simplex_count(), 20);
  EXPECT_EQ(SpaceMesh::build(testing::interval(100), {}).simplex_count(), 100);
}

// Fans whose angles add up to a random number of turns: accepted exactly when they turn
// once (closed) or less than once (open); a closed fan turning w times is named with w.
std::vector<double> random_steps(std::mt19937& random, int count, double total) {
  std::uniform_real_distribution<double> step(5.0, 150.0);
  for (;;) {
    std::vector<double> degrees{0.0};
    for (int k = 1; k < count; ++k) degrees.push_back(degrees.back() + step(random));
    const double last = total - degrees.back();
    if (total == 0.0 || (last >= 5.0 && last <= 150.0)) return degrees;
  }
}

TEST(SpaceMeshEmbedding, RandomClosedFansAreAcceptedExactlyWhenTheyWindOnce) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> radius(1.0, 2.0);
  for (int trial = 0; trial < 60; ++trial) {
    const int turns = 1 + trial % 3;
    const int count = 3 * turns + 1 + static_cast<int>(random() % 8);
    const std::vector<double> degrees = random_steps(random, count, 360.0 * turns);
    std::vector<double> radii;
    for (int k = 0; k < count; ++k) radii.push_back(radius(random));
    for (const bool space :
         {false, true}) {  // triangles around a vertex, tetrahedra around an edge
      const SpaceMeshData data = space ? edge_fan(degrees, radii) : fan(degrees, radii, true);
      const std::string message = refusal(data, false).message;
      if (turns == 1) {
        EXPECT_EQ(message, "") << "trial " << trial;
      } else {
        EXPECT_NE(message.find("wind " + std::to_string(turns) + " times"), std::string::npos)
            << "trial " << trial << ": " << message;
      }
    }
  }
}

TEST(SpaceMeshEmbedding, RandomOpenFansAreAcceptedExactlyWhenTheyTurnLessThanOnce) {
  std::mt19937 random(8);
  std::uniform_real_distribution<double> radius(1.0, 2.0);
  int accepted = 0, refused = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const int count = 3 + static_cast<int>(random() % 10);
    const std::vector<double> degrees = random_steps(random, count, 0.0);
    const double total = degrees.back();
    if (std::fabs(total - 360.0) < 1.0 || std::fabs(total - 720.0) < 1.0) continue;
    std::vector<double> radii;
    for (int k = 0; k < count; ++k) radii.push_back(radius(random));
    const std::string message = refusal(fan(degrees, radii, false), false).message;
    if (total < 360.0) {
      EXPECT_EQ(message, "") << "trial " << trial << ", " << total << " degrees";
      ++accepted;
    } else {
      EXPECT_NE(message.find("overlap without sharing an edge"), std::string::npos)
          << "trial " << trial << ", " << total << " degrees: " << message;
      ++refused;
    }
  }
  EXPECT_GT(accepted, 10);
  EXPECT_GT(refused, 10);
}

// The same verdicts at the extremes of the double range (the checks are orientation signs
// and exact comparisons: no scale to get wrong).
SpaceMeshData scaled(SpaceMeshData data, int exponent) {
  for (Rational& x : data.coordinates)
    x *= exponent >= 0 ? Rational(Integer(1) << exponent)
                       : Rational(1) / Rational(Integer(1) << -exponent);
  return data;
}

TEST(SpaceMeshEmbedding, VerdictsHoldAtExtremeScales) {
  const SpaceMeshData overlap =
      with_lines(2, {0, 0, 1, 0, 0.5, 0.8, 0.5, 0.3, 1.5, 0.3, 1.0, 1.1}, {0, 1, 2, 3, 4, 5});
  std::vector<double> degrees, radii;
  for (int k = 0; k < 10; ++k) {
    degrees.push_back(72.0 * k);
    radii.push_back(k < 5 ? 1.0 : 1.1);
  }
  const SpaceMeshData twice = fan(degrees, radii, true);
  const SpaceMeshData once = fan({0, 72, 144, 216, 288}, {1, 1, 1, 1, 1}, true);
  for (const int exponent : {-1000, -500, 500, 1000}) {
    EXPECT_NE(refusal(scaled(overlap, exponent), true).message.find("overlap without sharing"),
              std::string::npos)
        << exponent;
    EXPECT_NE(refusal(scaled(twice, exponent), true).message.find("wind 2 times"),
              std::string::npos)
        << exponent;
    EXPECT_EQ(refusal(scaled(once, exponent), true).message, "") << exponent;
  }
}

TEST(SpaceMeshManifold, LargeShuffledFanIsAccepted) {
  SpaceMeshData data = support::shuffled_fan(4000, 17);
  data.file = "m.sm";
  int centre = 0;
  while (data.coordinates[2 * centre] != 0 || data.coordinates[2 * centre + 1] != 0) ++centre;
  const SpaceMesh mesh = SpaceMesh::build(data, MeshOptions{true});
  EXPECT_EQ(mesh.star(centre).size(), 4000u);
  EXPECT_EQ(mesh.largest_star(), 4000);
  EXPECT_FALSE(mesh.on_boundary(centre));
}

TEST(SpaceMeshManifold, TwoFansTouchingAtTheirCentreAreRefused) {
  // Two closed fans of five triangles around vertex 0, sharing no edge: its star falls into
  // two pieces (checked before the winding, which is 2).
  SpaceMeshData data = fan({0, 72, 144, 216, 288, 36, 108, 180, 252, 324},
                           {1, 1, 1, 1, 1, 1.2, 1.2, 1.2, 1.2, 1.2}, false);
  data.simplices = {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5,  0, 5,  1,
                    0, 6, 7, 0, 7, 8, 0, 8, 9, 0, 9, 10, 0, 10, 6};
  data.simplex_lines.assign(10, 20);
  const Refusal r = refusal(data, true);
  EXPECT_NE(r.message.find("non-manifold: the simplices around vertex 0"), std::string::npos)
      << r.message;
  EXPECT_EQ(r.line, 2);
}

TEST(SpaceMeshManifold, AnEdgeInThreeTrianglesIsRefused) {
  const double h = std::sqrt(3.0) / 2;
  const Refusal r = refusal(
      with_lines(2, {0, 0, 1, 0, 0.5, h, 0.5, -h, 0.5, 0.3}, {0, 1, 2, 1, 0, 3, 0, 1, 4}), false);
  EXPECT_NE(r.message.find("non-manifold: a facet of simplex 2 lies in more than two simplices"),
            std::string::npos)
      << r.message;
  EXPECT_EQ(r.line, 9);
}

}  // namespace
}  // namespace tents
