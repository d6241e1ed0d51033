// The progress rules of tents/pitch/progress_mode.hpp: the element-box rule's reaches are the
// largest doubles the box allows (exactly), box and hybrid reach T where the paper's
// cone-only rule stalls, and the box rule keeps its promises (its ceiling is causal, the
// tent bound holds).

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "element_reach.hpp"
#include "tents/field/cone_field.hpp"
#include "tents/number/error.hpp"
#include "tents/number/rational.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "test_meshes.hpp"

namespace tents {
namespace {

using testing::CollectingSink;

SpaceMesh build(const SpaceMeshData& data) {
  return SpaceMesh::build(data, MeshOptions{false});
}

// Rows shifted by half a cell on odd rows, row spacing `height`. lattice: cut as the
// equilateral lattice (acute at height sqrt(3)/2, obtuse when flat); else each cell along
// the same diagonal (never acute; the paper's mode stalls on it when flat).
SpaceMeshData staggered(int n, double height, bool lattice = false) {
  std::vector<double> xy;
  std::vector<int> tri;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      xy.push_back((i + (j % 2 != 0 ? 0.5 : 0.0)) / n);
      xy.push_back(j * height / n);
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      if (lattice && j % 2 == 0) {
        tri.insert(tri.end(), {a, b, c, b, d, c});
      } else {
        tri.insert(tri.end(), {a, b, d, a, d, c});
      }
    }
  }
  return support::mesh_data(2, xy, tri);
}

SlabResult pitch(const SpaceMesh& mesh, ProgressMode mode, double until, CollectingSink& sink,
                 const ConeField& field) {
  PitchOptions options;
  options.end_time = until;
  options.mode = mode;
  return pitch_slab(mesh, field, {}, 0.0, options, sink);
}

TEST(BoxReach, RightTriangleIsTheLargestDoubleTheBoxAllows) {
  // (0,0), (1,0), (0,1), slope 1: r = (~1/sqrt 2, 1, 1); the corner {1, 2} has load 2, so
  // theta = 1/sqrt 2 and kappa_1 = kappa_2 = the largest double <= 1/sqrt 2.
  const SpaceMesh mesh = build(support::mesh_data(2, {0, 0, 1, 0, 0, 1}, {0, 1, 2}));
  const std::vector<Cone> cones(3, Cone::from_slope(1.0));
  const std::vector<double> reach = box_reaches(mesh, cones, false);
  ASSERT_EQ(reach.size(), 3u);
  for (int i = 1; i <= 2; ++i) {
    const Rational k = to_rational(reach[i]);
    const Rational up = to_rational(std::nextafter(reach[i], 1.0));
    EXPECT_LE(k * k, Rational(1, 2));
    EXPECT_GT(up * up, Rational(1, 2));
  }
  EXPECT_NEAR(reach[0], 0.5, 1e-15);
  EXPECT_LE(reach[0], 0.5);
}

TEST(BoxReach, HybridLeavesAcuteIsotropicElementsUnboxed) {
  const SpaceMesh acute = build(support::mesh_data(2, {0, 0, 1, 0, 0.5, 0.8}, {0, 1, 2}));
  const std::vector<Cone> cones(3, Cone::from_slope(1.0));
  for (const double r : box_reaches(acute, cones, true)) EXPECT_EQ(r, kNoReach);
  for (const double r : box_reaches(acute, cones, false)) EXPECT_LT(r, kNoReach);
}

TEST(EricksonReach, IsTheLargestDoubleBelowTheScaledConeHeight) {
  // Right triangle, slope 2: h_1 = slope x distance = 2, eps = 1/2: eta_1 = 1 exactly.
  const SpaceMesh mesh = build(support::mesh_data(2, {0, 0, 1, 0, 0, 1}, {0, 1, 2}));
  const std::vector<Cone> cones(3, Cone::from_slope(2.0));
  const std::vector<double> reach = erickson_reaches(mesh, cones, 0.5);
  EXPECT_EQ(reach[1], 1.0);
  EXPECT_EQ(reach[2], 1.0);
}

TEST(AddRoundedDown, IsTheLargestDoubleAtOrBelowTheSum) {
  EXPECT_EQ(add_rounded_down(1.0, 0x1p-60), 1.0);
  EXPECT_EQ(add_rounded_down(1.0, -0x1p-60), std::nextafter(1.0, 0.0));
  EXPECT_EQ(add_rounded_down(0.5, 0.25), 0.75);
  EXPECT_EQ(add_rounded_down(1.0, kNoReach), kNoReach);
}

TEST(ProgressModes, PaperStallsOnAnObtuseMeshWhereBoxReachesT) {
  const SpaceMesh mesh = build(staggered(8, 0.25));
  const auto field = constant_slope_field(1.0);
  CollectingSink paper_sink;
  const SlabResult paper = pitch(mesh, ProgressMode::paper, 1.0, paper_sink, *field);
  EXPECT_FALSE(paper.completed);
  ASSERT_FALSE(paper.stuck_details.empty());
  for (const auto& d : paper.stuck_details) {
    EXPECT_EQ(d.causality_allows, d.time);  // no double above is causal
    EXPECT_EQ(d.rule_allows, 1.0);          // the paper's rule adds nothing
  }
  EXPECT_NE(describe_stuck_details(paper).find("vertex "), std::string::npos);

  for (const ProgressMode mode :
       {ProgressMode::box, ProgressMode::hybrid, ProgressMode::erickson}) {
    CollectingSink sink;
    const SlabResult result = pitch(mesh, mode, 1.0, sink, *field);
    EXPECT_TRUE(result.completed) << progress_mode_name(mode);
    for (const auto& s : sink.simplices) EXPECT_GT(sink.orientation<2>(s), 0);
  }
}

TEST(ProgressModes, BoxApexesAreTheRuleCeilingAndTheTentBoundHolds) {
  for (const double height : {0.25, 0.6, 0.866}) {
    const SpaceMesh mesh = build(staggered(6, height));
    const auto field = constant_slope_field(0.5);
    CollectingSink sink;
    const SlabResult result = pitch(mesh, ProgressMode::box, 2.0, sink, *field);
    ASSERT_TRUE(result.completed);
    ASSERT_TRUE(result.tent_bound.has_value());
    EXPECT_LE(static_cast<double>(result.stats.tents), *result.tent_bound);
    EXPECT_EQ(result.stats.below_rule_ceiling, 0) << "the box is causal: the rule alone binds";
  }
}

TEST(ProgressModes, HybridReachesTOnAMixedMesh) {
  // The acute equilateral patch below, flat obtuse rows above.
  SpaceMeshData data = staggered(8, 0.866, true);
  for (std::size_t v = 0; v < data.coordinates.size() / 2; ++v) {
    Rational& y = data.coordinates[2 * v + 1];
    if (y > Rational(1, 2)) y = Rational(1, 2) + (y - Rational(1, 2)) / 4;
  }
  const SpaceMesh mesh = build(data);
  const auto field = constant_slope_field(1.0);
  CollectingSink box_sink, hybrid_sink;
  const SlabResult box = pitch(mesh, ProgressMode::box, 1.0, box_sink, *field);
  const SlabResult hybrid = pitch(mesh, ProgressMode::hybrid, 1.0, hybrid_sink, *field);
  ASSERT_TRUE(box.completed);
  ASSERT_TRUE(hybrid.completed);
  ASSERT_TRUE(hybrid.tent_bound.has_value());
  EXPECT_LE(static_cast<double>(hybrid.stats.tents), *hybrid.tent_bound);
  EXPECT_GT(hybrid.stats.below_rule_ceiling, 0);  // the unboxed elements: causality binds
}

TEST(ProgressModes, BoxWithATimeDependentFieldUsesItsStrictestCone) {
  const SpaceMesh mesh = build(staggered(4, 0.3));
  const auto pulse = named_field("pulse:1,1/2,20");
  CollectingSink sink;
  const SlabResult result = pitch(mesh, ProgressMode::box, 1.0, sink, *pulse);
  EXPECT_TRUE(result.completed);
  EXPECT_EQ(result.stats.below_rule_ceiling, 0);
  CollectingSink hybrid_sink;
  EXPECT_THROW(pitch(mesh, ProgressMode::hybrid, 1.0, hybrid_sink, *pulse), FieldError);
}

TEST(ProgressModes, NamesRoundTrip) {
  for (const char* name : {"paper", "box", "hybrid", "erickson", "ngstents-edge", "ngstents-vol"}) {
    const auto mode = progress_mode_from_name(name);
    ASSERT_TRUE(mode.has_value()) << name;
    EXPECT_STREQ(progress_mode_name(*mode), name);
  }
  EXPECT_FALSE(progress_mode_from_name("auto").has_value());
}

}  // namespace
}  // namespace tents
