#include "tents/pitch/pitcher.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>
#include <string>

#include "tents/field/cone_field.hpp"
#include "tents/number/error.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "test_meshes.hpp"

namespace tents {
namespace {

using testing::CollectingSink;

// Exact checks of a pitched slab (CollectingSink::first_invalid_simplex).
template <int Dim>
void expect_valid_slab(const CollectingSink& sink) {
  ASSERT_FALSE(sink.simplices.empty());
  EXPECT_EQ(sink.first_invalid_simplex<Dim>(), -1);
}

SlabResult pitch(const SpaceMeshData& data, const ConeField& field, double until,
                 CollectingSink& sink, Heuristic heuristic = Heuristic::lowest_apex,
                 bool split = false) {
  const SpaceMesh mesh = SpaceMesh::build(data, {});
  sink.dimension = mesh.dimension();
  PitchOptions options;
  options.end_time = until;
  options.heuristic = heuristic;
  options.split_1d = split;
  return pitch_slab(mesh, field, {}, 0.0, options, sink);
}

TEST(Pitcher, OneDimensionConstantSlope) {
  CollectingSink sink;
  const auto field = constant_slope_field(1.0);
  const SlabResult r = pitch(testing::interval(10), *field, 1.0, sink);
  ASSERT_TRUE(r.completed);
  expect_valid_slab<1>(sink);
  EXPECT_EQ(r.stats.largest_group, 2);
  EXPECT_EQ(r.stats.adjustments, 0);
}

TEST(Pitcher, OneDimensionEveryHeuristic) {
  for (Heuristic h : {Heuristic::lowest_apex, Heuristic::optimal_face_angle, Heuristic::max_volume,
                      Heuristic::lowest_node}) {
    CollectingSink sink;
    const auto field = wave_speed_field(3.0);
    const SlabResult r = pitch(testing::interval(7), *field, 0.5, sink, h);
    ASSERT_TRUE(r.completed) << heuristic_name(h);
    expect_valid_slab<1>(sink);
  }
}

TEST(Pitcher, OneDimensionRampNeedsApexAdjustment) {
  // Slope falls to the right: the cone at the apex is stricter than on its right-hand
  // neighbour's side, the case where the paper's Lemma 2 fails; the kernel lowers the apex.
  CollectingSink sink;
  const auto field = named_field("ramp:1.5,-1");
  const SlabResult r = pitch(testing::interval(10), *field, 1.0, sink);
  ASSERT_TRUE(r.completed);
  expect_valid_slab<1>(sink);
  EXPECT_GT(r.stats.adjustments, 0);
}

TEST(Pitcher, OneDimensionSplitGivesSingleSimplexGroups) {
  CollectingSink sink;
  const auto field = constant_slope_field(1.0);
  const SlabResult r =
      pitch(testing::interval(10), *field, 2.0, sink, Heuristic::lowest_node, true);
  ASSERT_TRUE(r.completed);
  expect_valid_slab<1>(sink);
  EXPECT_GT(r.stats.split_tents, 0);
}

TEST(Pitcher, ApexIsTheLargestCausalDouble) {
  // Flat front, slope 1, unit spacing: every first apex sits on the cone exactly.
  CollectingSink sink;
  const SpaceMesh mesh = SpaceMesh::build(testing::interval(4), {});
  const std::vector<double> times(mesh.vertex_count(), 0.0);
  const std::vector<Cone> cones(mesh.vertex_count(), Cone::from_wave_speed(3.0));
  PitchOptions options;
  options.end_time = 10.0;
  auto pitcher = make_pitcher(mesh, times, cones, options, sink);
  auto tent = pitcher->propose();
  ASSERT_TRUE(tent);
  EXPECT_TRUE(pitcher->satisfies(*tent, cones[0]));
  TentProposal higher = *tent;
  higher.apex = std::nextafter(tent->apex, HUGE_VAL);
  EXPECT_FALSE(pitcher->satisfies(higher, cones[0]));
}

TEST(Pitcher, TwoDimensionConstantAndNonUniform) {
  for (const char* spec : {"", "sine:0.8,0.3,1", "layered:0.5,1.0,2.0,1.0"}) {
    CollectingSink sink;
    const auto field = *spec ? named_field(spec) : constant_slope_field(1.0);
    const SlabResult r = pitch(testing::equilateral_patch(4, 4), *field, 1.0, sink);
    ASSERT_TRUE(r.completed) << spec;
    expect_valid_slab<2>(sink);
    EXPECT_LE(r.stats.largest_group, 6);
    for (std::size_t t = 0; t < sink.tents.size(); ++t) {
      EXPECT_EQ(sink.tent_size[t],
                static_cast<int>(SpaceMesh::build(testing::equilateral_patch(4, 4), {})
                                     .star(sink.tents[t].base)
                                     .size()));
    }
  }
}

TEST(Pitcher, TwoDimensionAnisotropic) {
  CollectingSink sink;
  const auto field = named_field("aniso:1.0,0.5,0.3");
  const SlabResult r = pitch(testing::equilateral_patch(3, 3), *field, 1.0, sink);
  ASSERT_TRUE(r.completed);
  expect_valid_slab<2>(sink);
}

TEST(Pitcher, ThreeDimensionIcosahedralStar) {
  CollectingSink sink;
  const auto field = constant_slope_field(1.0);
  const SlabResult r = pitch(testing::icosahedral_star(), *field, 2.0, sink);
  ASSERT_TRUE(r.completed);
  expect_valid_slab<3>(sink);
  EXPECT_EQ(r.stats.largest_group, 20);  // the centre's star
}

TEST(Pitcher, LevelsFollowDependencies) {
  CollectingSink sink;
  const auto field = constant_slope_field(1.0);
  pitch(testing::interval(6), *field, 1.0, sink);
  ASSERT_FALSE(sink.tents.empty());
  EXPECT_EQ(sink.tents.front().level, 0);
  for (const auto& t : sink.tents) EXPECT_GE(t.level, 0);
}

// Fig. 5 with no field known ahead: the "solver" computes the cone at each apex from the
// exact solution of Burgers' equation u_t + u u_x = 0, u(x, 0) = 0.5 + 0.25 sin(2 pi x),
// only once the tent exists; characteristic speed |u| gives the cone {speed |u|, slope 1}.
double burgers(double x, double t) {
  double u = 0.5;
  for (int i = 0; i < 100; ++i) {  // u = u0(x - u t), a contraction for t < 1 / (0.5 pi)
    const double next = 0.5 + 0.25 * std::sin(2 * M_PI * (x - u * t));
    if (next == u) break;
    u = next;
  }
  return u;
}

TEST(AdvancingFront, BurgersConeComputedAfterEachTent) {
  CollectingSink sink;
  const SpaceMesh mesh = SpaceMesh::build(testing::interval(20), {});
  std::vector<double> times(mesh.vertex_count(), 0.0);
  std::vector<Cone> cones;
  cones.reserve(mesh.vertex_count());
  for (int v = 0; v < mesh.vertex_count(); ++v)
    cones.push_back(Cone::from_wave_speed(burgers(mesh.point(v)[0], 0.0)));
  PitchOptions options;
  options.end_time = 0.4;
  auto pitcher = make_pitcher(mesh, times, cones, options, sink);
  long solves = 0, adjustments = 0;
  while (auto tent = pitcher->propose()) {
    // "solve the numerical problem on the new element(s)" and read the cone at the apex.
    Cone at_apex = Cone::from_wave_speed(burgers(mesh.point(tent->base)[0], tent->apex));
    ++solves;
    while (!pitcher->satisfies(*tent, at_apex)) {
      ASSERT_TRUE(pitcher->adjust(*tent, at_apex));
      at_apex = Cone::from_wave_speed(burgers(mesh.point(tent->base)[0], tent->apex));
      ++adjustments;
    }
    pitcher->commit(*tent, at_apex);
  }
  EXPECT_TRUE(pitcher->finished());
  expect_valid_slab<1>(sink);
  EXPECT_EQ(solves, pitcher->stats().tents);
  EXPECT_GT(adjustments, 0);
}

// Slope 1 on the initial front (t <= 0), then 0.1 + 0.8 t (unit spacing): the first apex
// (t = 1) sees slope 0.9, lower than its neighbours', and every lowering lands on a point
// whose cone is tighter still, so Fig. 5's adjustment iterates t <- 0.1 + 0.8 t towards the
// fixed point 0.5 from above and never reaches it (about 170 steps to the last bit): the
// shape of the fuzz regressions pulse-adjust-limit-1d and pulse-adjust-gives-up-*, where
// the old iteration gave up. The slope only grows with t, and doubles round monotonically,
// so the cone at the top of an interval bounds it (when `bounded`).
class DipThenWiden final : public ConeField {
 public:
  explicit DipThenWiden(bool bounded = false) : bounded_(bounded) {}
  Cone at(int, std::span<const double>, double t) const override {
    return Cone::from_slope(t <= 0.0 ? 1.0 : 0.1 + 0.8 * t);
  }
  std::optional<Cone> loosest_cone(int v, std::span<const double> x, double lo,
                                   double hi) const override {
    if (!bounded_) return std::nullopt;
    const Cone top = at(v, x, hi);
    return lo <= 0.0 && top.slope < 1.0 ? Cone::from_slope(1.0) : top;
  }
  std::string description() const override { return "dip, then widen"; }

 private:
  bool bounded_;
};

template <int Dim>
void expect_cones_from_field(const CollectingSink& sink, const ConeField& field) {
  for (std::size_t v = 0; v < sink.vertices.size(); ++v) {
    const Cone expected =
        field.at(0, std::span<const double>(sink.vertices[v].data(), Dim), sink.vertices[v][Dim]);
    EXPECT_EQ(sink.cones[v].slope, expected.slope) << "vertex " << v;
  }
}

TEST(TimeDependentField, SlowFixedPointStillGivesAnApex) {
  for (const bool bounded : {false, true}) {
    const DipThenWiden field(bounded);
    CollectingSink sink;
    const SpaceMesh mesh = SpaceMesh::build(testing::interval(4, 4.0), {});
    sink.dimension = 1;
    PitchOptions options;
    options.end_time = 2.0;
    options.heuristic = Heuristic::lowest_node;
    const SlabResult r = pitch_slab(mesh, field, {}, 0.0, options, sink);
    ASSERT_TRUE(r.completed) << "bounded " << bounded;
    EXPECT_EQ(r.set_aside, 0);
    EXPECT_GT(r.stats.adjustments, 0);
    // With the bound every apex is proved the largest; without it, a local top.
    if (bounded) {
      EXPECT_EQ(r.apexes_not_proved_largest, 0);
    } else {
      EXPECT_GT(r.apexes_not_proved_largest, 0);
    }
    expect_valid_slab<1>(sink);
    expect_cones_from_field<1>(sink, field);
  }
}

TEST(TimeDependentField, PulseCompletesOnEveryHeuristic) {
  const auto field = named_field("pulse:1,0.6,7");
  for (Heuristic h : {Heuristic::lowest_apex, Heuristic::optimal_face_angle, Heuristic::max_volume,
                      Heuristic::lowest_node}) {
    CollectingSink sink;
    const SlabResult r = pitch(testing::interval(9), *field, 3.0, sink, h);
    ASSERT_TRUE(r.completed) << heuristic_name(h);
    expect_valid_slab<1>(sink);
    expect_cones_from_field<1>(sink, *field);
  }
}

// A slope times edge length below one ulp of the time: no double above the flat front keeps
// a face causal, so every vertex is a stuck base (issue 17, item 7: the message named
// vertex 0 instead of the stuck bases).
TEST(PitchSlab, StuckBasesAreNamed) {
  const auto field = constant_slope_field(1e-3);
  PitchOptions options;
  options.end_time = 1e15 + 2;
  {
    const SpaceMesh mesh = SpaceMesh::build(testing::interval(4), {});
    CollectingSink sink;
    const SlabResult r = pitch_slab(mesh, *field, {}, 1e15, options, sink);
    ASSERT_FALSE(r.completed);
    EXPECT_EQ(r.stuck_bases, (std::vector<int>{0, 1, 2, 3, 4}));
    EXPECT_EQ(r.stuck_base_count, 5);
    EXPECT_EQ(r.stuck_vertex, 0);
    EXPECT_EQ(describe_stuck_bases(r), "bases 0, 1, 2, 3 and 4");
  }
  {
    const SpaceMesh mesh = SpaceMesh::build(testing::interval(20), {});
    CollectingSink sink;
    const SlabResult r = pitch_slab(mesh, *field, {}, 1e15, options, sink);
    ASSERT_FALSE(r.completed);
    EXPECT_EQ(r.stuck_bases.size(), static_cast<std::size_t>(SlabResult::kStuckBasesListed));
    EXPECT_EQ(r.stuck_base_count, 21);
    EXPECT_EQ(describe_stuck_bases(r), "bases 0, 1, 2, 3, 4, 5, 6, 7, ... (21 in all)");
  }
}

TEST(Pitcher, InitialFrontErrorsNameTheFileLine) {
  SpaceMeshData data = testing::interval(2);
  data.file = "front.sm";
  data.vertex_lines = {4, 5, 6};
  data.simplex_lines = {8, 9};
  const SpaceMesh mesh = SpaceMesh::build(data, {});
  const std::vector<Cone> cones(3, Cone::from_slope(1.0));
  PitchOptions options;
  options.end_time = 10.0;
  CollectingSink sink;
  try {
    make_pitcher(mesh, std::vector<double>{0.0, 5.0, 0.0}, cones, options, sink);
    ADD_FAILURE() << "a non-causal front was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 8) << e.what();  // simplex 0 (vertices 0 and 1)
    EXPECT_NE(std::string(e.what()).find("simplex 0"), std::string::npos) << e.what();
  }
  try {
    make_pitcher(mesh, std::vector<double>{0.0, NAN, 0.0}, cones, options, sink);
    ADD_FAILURE() << "a NaN time was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 5) << e.what();
  }
  const auto field = constant_slope_field(1.0);
  options.end_time = 1.0;
  try {
    pitch_slab(mesh, *field, std::vector<double>{0.0, 0.0, 2.0}, 0.0, options, sink);
    ADD_FAILURE() << "a time above T was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 6) << e.what();
  }
}

TEST(Pitcher, RejectsNonCausalInitialFront) {
  CollectingSink sink;
  const SpaceMesh mesh = SpaceMesh::build(testing::interval(2), {});
  const std::vector<double> times = {0.0, 5.0, 0.0};
  const std::vector<Cone> cones(3, Cone::from_slope(1.0));
  PitchOptions options;
  EXPECT_THROW(make_pitcher(mesh, times, cones, options, sink), InputError);
}

TEST(PitchSlab, InitialTimesOfTheWrongCountAreBadInput) {
  // One time per vertex or none: any other count is refused before a time is read.
  const SpaceMesh mesh = SpaceMesh::build(testing::interval(4), {});
  const auto field = constant_slope_field(1.0);
  PitchOptions options;
  for (const std::size_t count : {1u, 4u, 6u, 100u}) {
    CollectingSink sink;
    const std::vector<double> times(count, 0.0);
    try {
      pitch_slab(mesh, *field, times, 0.0, options, sink);
      ADD_FAILURE() << count << " times for 5 vertices were accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::to_string(count) + " initial times for 5 vertices"),
                std::string::npos)
          << e.what();
    }
    EXPECT_TRUE(sink.vertices.empty());
  }
}

TEST(Pitcher, FrontOfTheWrongSizeIsAnInvalidArgument) {
  CollectingSink sink;
  const SpaceMesh mesh = SpaceMesh::build(testing::interval(2), {});
  PitchOptions options;
  const std::vector<double> times(3, 0.0);
  const std::vector<Cone> cones(3, Cone::from_slope(1.0));
  EXPECT_THROW(make_pitcher(mesh, std::span(times).first(2), cones, options, sink),
               std::invalid_argument);
  EXPECT_THROW(make_pitcher(mesh, times, std::span(cones).first(2), options, sink),
               std::invalid_argument);
}

// Metrics in 2D, packed (0,0) (0,1) (1,1); the rest of the identity.
Cone metric_cone(double m00, double m01, double m11) {
  Cone cone = Cone::from_slope(1.0);
  cone.isotropic = false;
  cone.metric = {m00, m01, m11, 0.0, 0.0, 1.0};
  return cone;
}

std::string validation_error(const Cone& cone, int dimension) {
  try {
    validate_cone(cone, dimension);
  } catch (const FieldError& e) {
    return e.what();
  }
  return "";
}

TEST(ValidateCone, SlopeAndSpeedFiniteAndPositive) {
  for (const double bad : {0.0, -1.0, -0.0, double(NAN), HUGE_VAL, -HUGE_VAL}) {
    Cone cone;
    cone.slope = bad;
    EXPECT_NE(validation_error(cone, 2).find("cone slope"), std::string::npos) << bad;
    cone = Cone::from_wave_speed(bad);
    EXPECT_NE(validation_error(cone, 2).find("cone speed"), std::string::npos) << bad;
  }
  EXPECT_EQ(validation_error(Cone::from_slope(1e-300), 3), "");
}

TEST(ValidateCone, ZeroMetricRefused) {
  const std::string message = validation_error(metric_cone(0, 0, 0), 2);
  EXPECT_NE(message.find("not positive definite (the zero matrix)"), std::string::npos) << message;
  EXPECT_NE(message.find("minor 1 of 2 is 0"), std::string::npos) << message;
}

TEST(ValidateCone, NegativeDefiniteMetricRefused) {
  const std::string message = validation_error(metric_cone(-2, 1, -2), 2);
  EXPECT_NE(message.find("(negative definite)"), std::string::npos) << message;
  EXPECT_NE(message.find("minor 1 of 2 is -2"), std::string::npos) << message;
  EXPECT_NE(validation_error(metric_cone(-1, 0, 1), 1).find("negative definite"),
            std::string::npos);
}

TEST(ValidateCone, IndefiniteAndSingularMetricsRefused) {
  std::string message = validation_error(metric_cone(1, 2, 1), 2);
  EXPECT_NE(message.find("(indefinite)"), std::string::npos) << message;
  EXPECT_NE(message.find("minor 2 of 2 is -3"), std::string::npos) << message;
  message = validation_error(metric_cone(1, 1, 1), 2);
  EXPECT_NE(message.find("(singular)"), std::string::npos) << message;
  // Exactly singular although entries differ in the last bit: (1+u)(1+u) - (1+u)^2 = 0.
  const double one_up = std::nextafter(1.0, 2.0);
  EXPECT_NE(validation_error(metric_cone(one_up, one_up, one_up), 2).find("not positive"),
            std::string::npos);
  // det = (1 + 3u)(1 + u) - (1 + 2u)^2 = -u^2 < 0 (u = 2^-52), while in doubles both
  // products round to 1 + 4u and the difference is 0.
  const double u = 0x1p-52;
  message = validation_error(metric_cone(1 + 3 * u, 1 + 2 * u, 1 + u), 2);
  EXPECT_NE(message.find("(indefinite)"), std::string::npos) << message;
  // 3D: the first two minors positive, the determinant not.
  Cone cone = metric_cone(1, 0, 1);
  cone.metric[3] = 1.0;  // (0,2)
  cone.metric[5] = 1.0;  // (2,2): det = 1 * 1 - 0 + 1 * (0 - 1) = 0
  message = validation_error(cone, 3);
  EXPECT_NE(message.find("minor 3 of 3 is 0"), std::string::npos) << message;
  EXPECT_EQ(validation_error(cone, 2), "");  // the leading 2 x 2 block is the identity
}

TEST(ValidateCone, BarelyPositiveDefiniteAccepted) {
  // Determinants that doubles cannot even represent: 1e-400 underflows to 0, and
  // 1e400 * 2^-51 overflows; the exact minors are positive.
  EXPECT_EQ(validation_error(metric_cone(1e-200, 0, 1e-200), 2), "");
  const double big = 1e200;
  EXPECT_EQ(validation_error(metric_cone(big, big * (1 - 0x1p-53), big), 2), "");
  Cone tiny = metric_cone(1e-110, 0, 1e-110);
  tiny.metric[5] = 1e-110;  // det 1e-330: below the smallest subnormal
  EXPECT_EQ(validation_error(tiny, 3), "");
  // The anisotropic named field builds its metric from cosines and sines: accepted.
  EXPECT_NO_THROW(named_field("aniso:1,4,0.3"));
}

TEST(Fields, RejectNonPositiveOrNonFiniteSlopes) {
  EXPECT_THROW(constant_slope_field(0.0), FieldError);
  EXPECT_THROW(constant_slope_field(-1.0), FieldError);
  EXPECT_THROW(constant_slope_field(NAN), FieldError);
  EXPECT_THROW(wave_speed_field(HUGE_VAL), FieldError);
  EXPECT_THROW(per_vertex_slope_field({1.0, 0.0}), FieldError);
  EXPECT_THROW(named_field("ramp:1"), FieldError);
  EXPECT_THROW(named_field("nonsense:1"), FieldError);
  const auto ramp = named_field("ramp:0.5,-1");
  const double x[1] = {1.0};
  EXPECT_THROW(ramp->at(0, x, 0.0), FieldError);
}

}  // namespace
}  // namespace tents
