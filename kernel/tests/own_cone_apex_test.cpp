// apex_for_own_cone through pitch_slab: with a time-dependent field that bounds itself the
// apex is the largest double causal at its own cone (issue 17: `pulse` apexes stopped
// early, 359 of 576 tents on interval-10.sm could rise); without a bound it is a local top;
// fields that do not change in time pay no search.

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "largest_true_double.hpp"
#include "tents/field/cone_field.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "tents/support/bounded_pulse_field.hpp"
#include "test_meshes.hpp"

namespace tents {
namespace {

using support::BoundedPulseField;
using testing::CollectingSink;

// The front as the test replays it from the sink: the time and cone of every space vertex.
template <int Dim>
struct Replay {
  const SpaceMesh& mesh;
  const ConeField& field;
  double end_time;
  std::vector<double> time;
  std::vector<Cone> cone;

  Replay(const SpaceMesh& m, const ConeField& f, double t_end, double start)
      : mesh(m), field(f), end_time(t_end), time(m.vertex_count(), start) {
    for (int v = 0; v < m.vertex_count(); ++v) cone.push_back(f.at(v, m.point(v), start));
  }

  // Every new face of the tent at p with apex t causal at e's cones and `apex` (if any).
  bool causal(int p, double t, const Cone* apex) const {
    for (const int element : mesh.star(p)) {
      FaceCoordinates<Dim, double> face{};
      std::vector<Cone> cones;
      if (apex != nullptr) cones.push_back(*apex);
      for (int i = 0; i <= Dim; ++i) {
        const int v = mesh.simplex(element)[i];
        for (int j = 0; j < Dim; ++j) face.space[i][j] = mesh.point(v)[j];
        face.time[i] = v == p ? t : time[v];
        if (v != p) cones.push_back(cone[v]);
      }
      if (!face_is_causal<Dim, double, double>(face, std::span<const Cone>(cones))) return false;
    }
    return true;
  }
  bool own_causal(int p, double t) const {
    const Cone own = field.at(p, mesh.point(p), t);
    return causal(p, t, &own);
  }
  // The proposal: the largest double up to T causal at the neighbours' cones (the floor,
  // the front, is causal: the search needs no guess).
  double proposal(int p) const {
    return *largest_true_double([&](double t) { return causal(p, t, nullptr); }, time[p], end_time,
                                NAN);
  }
};

struct ReplayCounts {
  long tents = 0;
  long lowered = 0;
  long could_rise = 0;       // some sampled double in (apex, proposal] is own-causal
  long next_up_causal = 0;   // the next double above the apex is own-causal
  long apex_not_causal = 0;  // the apex is not own-causal
};

// Replays every tent in order: the apex own-causal, the next double up not (below the
// proposal), and no double of a dense sample of (apex, proposal] own-causal (evenly in
// value, and geometrically just above the apex).
template <int Dim>
ReplayCounts replay(const SpaceMesh& mesh, const ConeField& field, const CollectingSink& sink,
                    double end_time) {
  Replay<Dim> front(mesh, field, end_time, 0.0);
  ReplayCounts counts;
  for (const TentView& tent : sink.tents) {
    const int p = tent.base;
    const double apex = tent.top;
    const double u = front.proposal(p);
    ++counts.tents;
    counts.lowered += apex < u ? 1 : 0;
    if (!front.own_causal(p, apex)) ++counts.apex_not_causal;
    if (apex < u) {
      if (front.own_causal(p, std::nextafter(apex, HUGE_VAL))) ++counts.next_up_causal;
      bool rises = false;
      for (int k = 1; k <= 400 && !rises; ++k) {
        const double t = k <= 200 ? apex + (u - apex) * k / 200.0
                                  : apex + (u - apex) * std::ldexp(1.0, -(k - 200) / 4);
        rises = t > apex && t <= u && front.own_causal(p, t);
      }
      counts.could_rise += rises ? 1 : 0;
    }
    front.time[p] = apex;
    front.cone[p] = sink.cones[tent.top_vertex];
  }
  return counts;
}

// Counts what the pitcher asks of a field.
class CountingField final : public ConeField {
 public:
  explicit CountingField(const ConeField& inner) : inner_(inner) {}
  Cone at(int v, std::span<const double> x, double t) const override {
    ++at_calls;
    return inner_.at(v, x, t);
  }
  std::optional<Cone> loosest_cone(int v, std::span<const double> x, double lo,
                                   double hi) const override {
    ++bound_calls;
    return inner_.loosest_cone(v, x, lo, hi);
  }
  std::string description() const override { return inner_.description(); }
  mutable long at_calls = 0;
  mutable long bound_calls = 0;

 private:
  const ConeField& inner_;
};

SpaceMeshData interval_10() {  // meshes/data/interval-10.sm
  return testing::mesh_data(1, {0, 0.09, 0.2, 0.3, 0.41, 0.5, 0.6, 0.69, 0.8, 0.9, 1},
                            {0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10});
}

template <int Dim>
ReplayCounts pitch_and_replay(const SpaceMeshData& data, const ConeField& field, double end_time,
                              SlabResult& result) {
  const SpaceMesh mesh = SpaceMesh::build(data, {});
  CollectingSink sink;
  sink.dimension = Dim;
  PitchOptions options;
  options.end_time = end_time;
  result = pitch_slab(mesh, field, {}, 0.0, options, sink);
  return replay<Dim>(mesh, field, sink, end_time);
}

TEST(PulseApexesAreMaximal, OneDimensionInterval10) {
  // The case: pulse:1,0.9,20 on interval-10.sm up to T = 2.
  const BoundedPulseField pulse(1.0, 0.9, 20.0);
  const CountingField field(pulse);
  SlabResult result;
  const ReplayCounts c = pitch_and_replay<1>(interval_10(), field, 2.0, result);
  EXPECT_GT(c.tents, 100);
  EXPECT_GT(c.lowered, 0);  // the case exercises the search
  EXPECT_EQ(c.apex_not_causal, 0);
  EXPECT_EQ(c.next_up_causal, 0);
  EXPECT_EQ(c.could_rise, 0) << "of " << c.tents << " tents";
  EXPECT_EQ(result.apexes_not_proved_largest, 0);
  // The proof's cost: a few tens of bounds per lowered apex (about 17 when written).
  EXPECT_LT(field.bound_calls, 64 * c.lowered);
}

TEST(PulseApexesAreMaximal, TwoDimensionPatch) {
  const BoundedPulseField field(1.0, 0.9, 20.0);
  SlabResult result;
  const ReplayCounts c = pitch_and_replay<2>(testing::equilateral_patch(4, 4), field, 2.0, result);
  EXPECT_GT(c.tents, 50);
  EXPECT_GT(c.lowered, 0);
  EXPECT_EQ(c.apex_not_causal, 0);
  EXPECT_EQ(c.next_up_causal, 0);
  EXPECT_EQ(c.could_rise, 0) << "of " << c.tents << " tents";
  EXPECT_EQ(result.apexes_not_proved_largest, 0);
}

TEST(PulseApexesAreMaximal, OtherAmplitudesAndFrequencies) {
  for (const double a : {-0.9, 0.5}) {
    for (const double w : {3.0, 50.0}) {
      const BoundedPulseField field(0.7, a, w);
      SlabResult result;
      const ReplayCounts c = pitch_and_replay<1>(interval_10(), field, 1.5, result);
      EXPECT_EQ(c.apex_not_causal, 0) << a << " " << w;
      EXPECT_EQ(c.next_up_causal, 0) << a << " " << w;
      EXPECT_EQ(c.could_rise, 0) << a << " " << w;
      EXPECT_EQ(result.apexes_not_proved_largest, 0) << a << " " << w;
    }
  }
}

TEST(UnboundedField, ApexIsALocalTopAndSaysSo) {
  // The same cones without a bound over time: the weaker guarantee, counted.
  const BoundedPulseField field(1.0, 0.9, 20.0, false);
  SlabResult result;
  const ReplayCounts c = pitch_and_replay<1>(interval_10(), field, 2.0, result);
  EXPECT_EQ(c.apex_not_causal, 0);
  EXPECT_EQ(c.next_up_causal, 0);
  EXPECT_GT(result.apexes_not_proved_largest, 0);
  EXPECT_LE(result.apexes_not_proved_largest, c.lowered);
}

TEST(OwnConeApex, ConstantFieldAsksOneConePerTentAndNoBound) {
  const auto constant = constant_slope_field(1.0);
  const CountingField field(*constant);
  const SpaceMesh mesh = SpaceMesh::build(testing::equilateral_patch(3, 3), {});
  CollectingSink sink;
  sink.dimension = 2;
  PitchOptions options;
  options.end_time = 1.0;
  const SlabResult r = pitch_slab(mesh, field, {}, 0.0, options, sink);
  ASSERT_TRUE(r.completed);
  EXPECT_EQ(field.at_calls, mesh.vertex_count() + r.stats.tents);
  EXPECT_EQ(field.bound_calls, 0);
  EXPECT_EQ(r.stats.adjustments, 0);
}

// Slope 1.5 - x, the same at all times, bounding itself by its cone.
class FallingRamp final : public ConeField {
 public:
  Cone at(int, std::span<const double> x, double) const override {
    return Cone::from_slope(1.5 - x[0]);
  }
  std::optional<Cone> loosest_cone(int v, std::span<const double> x, double lo,
                                   double) const override {
    return at(v, x, lo);
  }
  std::string description() const override { return "falling ramp"; }
};

TEST(OwnConeApex, TimeIndependentFieldNeedsOneBoundPerLoweredTent) {
  const FallingRamp ramp;
  const CountingField field(ramp);
  SlabResult result;
  const ReplayCounts c = pitch_and_replay<1>(testing::interval(10), field, 1.0, result);
  ASSERT_TRUE(result.completed);
  EXPECT_GT(c.lowered, 0);
  EXPECT_EQ(field.bound_calls, c.lowered);
  EXPECT_EQ(c.could_rise, 0);
  EXPECT_EQ(c.next_up_causal, 0);
  EXPECT_EQ(result.apexes_not_proved_largest, 0);
}

}  // namespace
}  // namespace tents
