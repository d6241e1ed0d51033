// Issue 14, both cores for pitching: pitch_slab with ParallelOptions::threads != 1 pitches
// the serial run's tents (tents/pitch/parallel_pitch.hpp), only in another order. Each test
// compares the two runs tent by tent in a canonical form (tents sorted, named by base and
// bottom instead of their ids), and the round schedule with itself on another split.

#include "tents/pitch/parallel_pitch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "tents/field/cone_field.hpp"
#include "tents/mesh/space_mesh.hpp"
#include "tents/number/sign.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "tents/support/acute_meshes.hpp"
#include "tents/support/collecting_sink.hpp"

namespace tents {
namespace {

using support::CollectingSink;

// A tent as it is whatever the order of pitching: the vertices of its simplices by their
// coordinates and cones, the tents below it by base and bottom.
struct CanonicalTent {
  int base = -1;
  double bottom = 0.0;
  double top = 0.0;
  long level = 0;
  int groups = 0;
  std::vector<int> elements;
  std::vector<std::pair<int, double>> below;
  std::vector<std::vector<double>> simplices;  // per simplex: x, t, slope, speed per vertex
  auto key() const {
    return std::tie(base, bottom, top, level, groups, elements, below, simplices);
  }
  bool operator<(const CanonicalTent& other) const { return key() < other.key(); }
  bool operator==(const CanonicalTent& other) const { return key() == other.key(); }
};

std::vector<CanonicalTent> canonical(const CollectingSink& sink) {
  std::vector<CanonicalTent> out(sink.tents.size());
  for (std::size_t i = 0; i < sink.tents.size(); ++i) {
    const TentView& t = sink.tents[i];
    CanonicalTent& c = out[i];
    c.base = t.base;
    c.bottom = t.bottom;
    c.top = t.top;
    c.level = t.level;
    c.groups = t.groups;
    c.elements = sink.tent_elements[i];
    for (const long d : sink.tent_dependencies[i]) {
      c.below.emplace_back(sink.tents[static_cast<std::size_t>(d)].base,
                           sink.tents[static_cast<std::size_t>(d)].bottom);
    }
    std::sort(c.below.begin(), c.below.end());
  }
  for (std::size_t s = 0; s < sink.simplices.size(); ++s) {
    std::vector<double> points;
    for (const long v : sink.simplices[s]) {
      const auto& p = sink.vertices[static_cast<std::size_t>(v)];
      points.insert(points.end(), p.begin(), p.end());
      points.push_back(sink.cones[static_cast<std::size_t>(v)].slope);
      points.push_back(sink.cones[static_cast<std::size_t>(v)].speed);
    }
    out[static_cast<std::size_t>(sink.simplex_tent[s])].simplices.push_back(points);
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct PitchRun {
  CollectingSink sink;
  SlabResult result;
  FilterStats filter;
};

std::unique_ptr<PitchRun> pitch(const SpaceMesh& mesh, const ConeField& field,
                                const PitchOptions& options, int threads, int min_round = 2,
                                const std::vector<double>& times = {}) {
  auto run = std::make_unique<PitchRun>();
  ParallelOptions parallel;
  parallel.threads = threads;
  parallel.min_parallel_round = min_round;
  filter_stats() = {};
  run->result = pitch_slab(mesh, field, times, 0.0, options, run->sink, parallel);
  run->filter = filter_stats();
  return run;
}

// Every simplex positively oriented, every face that is not vertical causal at its
// vertices' cones: exact.
void expect_valid(const CollectingSink& sink) {
  for (std::size_t s = 0; s < sink.simplices.size(); ++s) {
    ASSERT_EQ(sink.orientation(s), 1) << "simplex " << s;
    const auto& ids = sink.simplices[s];
    for (std::size_t drop = 0; drop < ids.size(); ++drop) {
      std::vector<long> face;
      for (std::size_t i = 0; i < ids.size(); ++i) {
        if (i != drop) face.push_back(ids[i]);
      }
      if (!sink.vertical(face)) {
        ASSERT_TRUE(sink.causal(face)) << "simplex " << s;
      }
    }
  }
}

// The serial run and the rounds on two threads: the same tents, the same counts.
void expect_same_as_serial(const SpaceMesh& mesh, const ConeField& field,
                           const PitchOptions& options, const std::vector<double>& times = {}) {
  const auto serial = pitch(mesh, field, options, 1, 2, times);
  const auto rounds = pitch(mesh, field, options, 2, 2, times);
  ASSERT_TRUE(serial->result.completed);
  ASSERT_TRUE(rounds->result.completed);
  EXPECT_FALSE(serial->result.rounds.rounds);
  EXPECT_TRUE(rounds->result.rounds.rounds);
  EXPECT_EQ(rounds->result.rounds.threads, resolve_thread_count(2));
  ASSERT_GT(serial->result.stats.tents, 0);
  const PitchStats& a = serial->result.stats;
  const PitchStats& b = rounds->result.stats;
  EXPECT_EQ(a.tents, b.tents);
  EXPECT_EQ(a.simplices, b.simplices);
  EXPECT_EQ(a.largest_group, b.largest_group);
  EXPECT_EQ(a.levels, b.levels);
  EXPECT_EQ(a.adjustments, b.adjustments);
  EXPECT_EQ(a.capped, b.capped);
  EXPECT_EQ(a.min_height, b.min_height);
  EXPECT_EQ(a.split_tents, b.split_tents);
  EXPECT_EQ(a.below_rule_ceiling, b.below_rule_ceiling);
  EXPECT_EQ(serial->result.set_aside, rounds->result.set_aside);
  EXPECT_EQ(serial->result.apexes_not_proved_largest, rounds->result.apexes_not_proved_largest);
  // The same decisions, made on other threads and counted back on this one.
  EXPECT_EQ(serial->filter.decided_by_filter, rounds->filter.decided_by_filter);
  EXPECT_EQ(serial->filter.needed_exact, rounds->filter.needed_exact);
  const RoundStats& r = rounds->result.rounds;
  EXPECT_EQ(r.round_tents + r.serial_steps >= b.tents, true);
  EXPECT_TRUE(canonical(serial->sink) == canonical(rounds->sink));
  expect_valid(rounds->sink);
}

SpaceMeshData right_lattice(int n, double h) {
  std::vector<double> xy;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      xy.push_back(i * h);
      xy.push_back(j * h);
    }
  }
  std::vector<int> triangles;
  const auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      triangles.insert(triangles.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      triangles.insert(triangles.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return support::mesh_data(2, xy, triangles);
}

// n^3 cubes of six tetrahedra each around their main diagonal (not acute: box mode).
SpaceMeshData kuhn_block(int n, double h) {
  std::vector<double> xyz;
  const auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k) {
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i <= n; ++i) xyz.insert(xyz.end(), {i * h, j * h, k * h});
    }
  }
  std::vector<int> tets;
  const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        for (int p = 0; p < 6; ++p) {
          int c[3] = {i, j, k};
          std::vector<int> tet = {id(c[0], c[1], c[2])};
          for (int step = 0; step < 3; ++step) {
            ++c[perms[p][step]];
            tet.push_back(id(c[0], c[1], c[2]));
          }
          if (p >= 3) std::swap(tet[2], tet[3]);  // odd permutations: keep the orientation
          tets.insert(tets.end(), tet.begin(), tet.end());
        }
      }
    }
  }
  return support::mesh_data(3, xyz, tets);
}

PitchOptions lowest_node(double end, ProgressMode mode = ProgressMode::paper) {
  PitchOptions options;
  options.end_time = end;
  options.heuristic = Heuristic::lowest_node;
  options.mode = mode;
  return options;
}

TEST(ParallelPitch, Interval1DUniformAndNonUniform) {
  const SpaceMesh mesh = SpaceMesh::build(support::interval(80), {});
  expect_same_as_serial(mesh, *constant_slope_field(1.0), lowest_node(1.0));
  expect_same_as_serial(mesh, *named_field("sine:1,0.5,3"), lowest_node(1.0));
  PitchOptions split = lowest_node(1.0);
  split.split_1d = true;
  expect_same_as_serial(mesh, *constant_slope_field(1.0), split);
}

// Right triangles: bases with no apex above them (stuck) are common on this lattice, and
// their neighbours are still pitched in rounds (the rule for a lower neighbour that is out).
TEST(ParallelPitch, RightLattice2DWithStuckBases) {
  const SpaceMesh mesh = SpaceMesh::build(right_lattice(24, 1.0 / 24), MeshOptions{false});
  expect_same_as_serial(mesh, *constant_slope_field(1.0), lowest_node(0.3));
  const auto rounds = pitch(mesh, *constant_slope_field(1.0), lowest_node(0.3), 2);
  // Wide rounds, not a chain: the rounds number about the levels of the mesh.
  EXPECT_LT(rounds->result.rounds.round_count, 2 * rounds->result.stats.levels);
  EXPECT_GT(rounds->result.rounds.largest_round, 10);
  expect_same_as_serial(mesh, *named_field("sine:1,0.5,2"), lowest_node(0.3, ProgressMode::box));
}

TEST(ParallelPitch, Equilateral2DNonUniformAndAnisotropic) {
  const SpaceMesh mesh = SpaceMesh::build(support::equilateral_patch(14, 14, 0.1), {});
  expect_same_as_serial(mesh, *named_field("sine:1,0.6,1.5"), lowest_node(0.6));
  expect_same_as_serial(mesh, *named_field("aniso:1,0.5,0.3"), lowest_node(0.6, ProgressMode::box));
  expect_same_as_serial(mesh, *constant_slope_field(2.0), lowest_node(0.6, ProgressMode::erickson));
}

TEST(ParallelPitch, KuhnBlock3DBoxMode) {
  const SpaceMesh mesh = SpaceMesh::build(kuhn_block(4, 0.25), MeshOptions{false});
  expect_same_as_serial(mesh, *constant_slope_field(1.0), lowest_node(0.4, ProgressMode::box));
  expect_same_as_serial(mesh, *named_field("sine:1,0.4,1"), lowest_node(0.4, ProgressMode::box));
}

TEST(ParallelPitch, Icosahedral3DPaperMode) {
  const SpaceMesh mesh = SpaceMesh::build(support::icosahedral_star(), {});
  expect_same_as_serial(mesh, *constant_slope_field(1.0), lowest_node(2.0));
}

// A field whose cone at some vertices turns very strict once they leave the initial front:
// their bases are set aside (no apex above them is causal at its own cone) until their
// neighbours' tents free them, or for good (the front gets stuck there).
class StallingField final : public ConeField {
 public:
  explicit StallingField(int every) : every_(every) {}
  Cone at(int vertex, std::span<const double> x, double t) const override {
    return (vertex % every_ == 3 && t > 0.0 ? strict_ : loose_)->at(vertex, x, t);
  }
  std::string description() const override { return "stalling"; }

 private:
  int every_;
  std::unique_ptr<ConeField> loose_ = constant_slope_field(1.0);
  std::unique_ptr<ConeField> strict_ = constant_slope_field(1e-3);
};

void expect_same_stall(const SpaceMesh& mesh, const ConeField& field, const PitchOptions& options) {
  const auto serial = pitch(mesh, field, options, 1);
  const auto rounds = pitch(mesh, field, options, 2);
  EXPECT_GT(serial->result.set_aside, 0);
  EXPECT_EQ(serial->result.set_aside, rounds->result.set_aside);
  EXPECT_EQ(serial->result.completed, rounds->result.completed);
  EXPECT_EQ(serial->result.stuck_bases, rounds->result.stuck_bases);
  EXPECT_EQ(serial->result.stuck_base_count, rounds->result.stuck_base_count);
  EXPECT_EQ(serial->result.stats.tents, rounds->result.stats.tents);
  EXPECT_TRUE(canonical(serial->sink) == canonical(rounds->sink));
  expect_valid(rounds->sink);
}

TEST(ParallelPitch, SetAsideBasesAndStuckFront) {
  const SpaceMesh line = SpaceMesh::build(support::interval(30), {});
  expect_same_stall(line, StallingField(7), lowest_node(0.3));
  const SpaceMesh patch = SpaceMesh::build(support::equilateral_patch(10, 10, 0.1), {});
  expect_same_stall(patch, StallingField(11), lowest_node(0.15));
  // The schedule falls back to serial steps when no candidate is ready.
  const auto rounds = pitch(patch, StallingField(11), lowest_node(0.15), 2);
  EXPECT_GT(rounds->result.rounds.serial_steps, 0);
}

// A time-dependent field: the apex searches for the own cone run on the worker copies.
TEST(ParallelPitch, TimeDependentField) {
  const SpaceMesh mesh = SpaceMesh::build(support::interval(20), {});
  expect_same_as_serial(mesh, *named_field("pulse:1,0.9,40"), lowest_node(0.5));
}

TEST(ParallelPitch, InitialFrontFromTimes) {
  const SpaceMesh mesh = SpaceMesh::build(support::equilateral_patch(10, 10, 0.1), {});
  std::vector<double> times;
  for (int v = 0; v < mesh.vertex_count(); ++v) times.push_back(0.01 * mesh.point(v)[0]);
  expect_same_as_serial(mesh, *constant_slope_field(1.0), lowest_node(0.5), times);
}

// The output does not depend on the schedule: two runs on two threads, and one whose rounds
// all run on the calling thread, emit the same vertices and simplices in the same order.
TEST(ParallelPitch, DeterministicOnRepeatAndAnySplit) {
  const SpaceMesh mesh = SpaceMesh::build(right_lattice(16, 1.0 / 16), MeshOptions{false});
  const auto field = named_field("sine:1,0.5,2");
  const auto first = pitch(mesh, *field, lowest_node(0.5), 2);
  const auto again = pitch(mesh, *field, lowest_node(0.5), 2);
  const auto inline_rounds = pitch(mesh, *field, lowest_node(0.5), 2, 1 << 30);
  for (const PitchRun* other : {again.get(), inline_rounds.get()}) {
    EXPECT_EQ(first->sink.vertices, other->sink.vertices);
    EXPECT_EQ(first->sink.simplices, other->sink.simplices);
    EXPECT_EQ(first->sink.tent_dependencies, other->sink.tent_dependencies);
    EXPECT_EQ(first->result.stats.total_height, other->result.stats.total_height);
  }
  EXPECT_EQ(inline_rounds->result.rounds.parallel_rounds, 0);
  if (parallel_pitch_available() && resolve_thread_count(2) == 2) {
    EXPECT_GT(first->result.rounds.parallel_rounds, 0);
  }
}

// Heuristics whose keys are not local, and ngstents' readiness, keep the serial loop: the
// output is the serial run's, in its order, and the result says why.
TEST(ParallelPitch, OtherHeuristicsAndNgstentsRunSerially) {
  const SpaceMesh mesh = SpaceMesh::build(support::equilateral_patch(6, 6, 0.2), {});
  const auto field = constant_slope_field(1.0);
  PitchOptions apex = lowest_node(0.5);
  apex.heuristic = Heuristic::lowest_apex;
  PitchOptions ngstents = lowest_node(0.5, ProgressMode::ngstents_edge);
  for (const PitchOptions& options : {apex, ngstents}) {
    const auto serial = pitch(mesh, *field, options, 1);
    const auto asked = pitch(mesh, *field, options, 2);
    EXPECT_FALSE(asked->result.rounds.rounds);
    EXPECT_FALSE(asked->result.rounds.serial_reason.empty());
    EXPECT_EQ(serial->sink.vertices, asked->sink.vertices);
    EXPECT_EQ(serial->sink.simplices, asked->sink.simplices);
  }
}

TEST(ParallelPitch, ThreadCount) {
  EXPECT_GE(resolve_thread_count(0), 1);
  EXPECT_EQ(resolve_thread_count(1), 1);
  EXPECT_LE(resolve_thread_count(1000), std::max(1, resolve_thread_count(0)));
  if (!parallel_pitch_available()) {
    EXPECT_EQ(resolve_thread_count(2), 1);
  }
}

}  // namespace
}  // namespace tents
