#pragma once
// RapidCheck generators for the property tests (header only: only the test executable links
// RapidCheck). Every generator draws small integers and hands them to the deterministic
// builders of scenario.hpp, so RapidCheck's integer shrinking makes a failing case smaller
// (fewer cells), plainer (no jitter, no holes, no grading, scale 2^0, flat front) and
// shorter (an earlier slab end). gen::weightedOneOf favours the degenerate and extreme
// cases: near-right angles, slopes near the bounds, huge and tiny coordinates.

#include <rapidcheck.h>

#include <cstdint>
#include <ostream>
#include <vector>

#include "tents/support/a15_blocks.hpp"
#include "tents/support/scenario.hpp"

namespace tents::support {

inline void showValue(const MeshCase& mesh, std::ostream& out) {
  out << mesh.family << " (" << mesh.data.vertex_count() << " vertices, "
      << mesh.data.simplex_count() << " simplices, scale 2^" << mesh.scale_exponent << ")";
}
inline void showValue(const FieldCase& field, std::ostream& out) {
  out << field.spec() << " (Lipschitz " << field.lipschitz << ")";
}
inline void showValue(const Scenario& scenario, std::ostream& out) {
  out << describe(scenario);
}

namespace gen {

// Integers in [-limit, limit] that shrink toward 0 (0, -1, 1, -2, 2, ...).
inline rc::Gen<int> symmetric(int limit) {
  return rc::gen::map(rc::gen::inRange(0, 2 * limit + 1),
                      [](int k) { return k % 2 ? -(k + 1) / 2 : k / 2; });
}

// 0 mostly; sometimes a moderate power of two; rarely a huge or tiny one (2^+-40, 2^+-60).
inline rc::Gen<int> scale_exponent() {
  return rc::gen::weightedOneOf<int>(
      {{8, rc::gen::just(0)}, {3, symmetric(12)}, {1, rc::gen::element(40, -40, 60, -60)}});
}

// An amount that is often exactly zero (no jitter / no grading) and otherwise in [0, limit).
inline rc::Gen<int> often_zero(int limit) {
  return rc::gen::weightedOneOf<int>({{1, rc::gen::just(0)}, {2, rc::gen::inRange(0, limit)}});
}

inline rc::Gen<std::uint32_t> seed() {
  return rc::gen::arbitrary<std::uint32_t>();
}

// 1D: up to 12 cells, spacing ratio bounded by the grading (up to 1.4 per cell) and the
// jitter (up to 60%).
inline rc::Gen<MeshCase> mesh_1d() {
  return rc::gen::apply([](int cells, int grading, int jitter, std::uint32_t s,
                           int scale) { return interval_case(cells, grading, jitter, s, scale); },
                        rc::gen::inRange(1, 13), often_zero(400), often_zero(600), seed(),
                        scale_exponent());
}

// 2D: lattice regions (with holes), near-right lattices, conformally graded patches; at most
// about 60 vertices.
inline rc::Gen<MeshCase> mesh_2d() {
  auto parallelogram = rc::gen::apply(
      [](int a, int b, int holes, int jitter, std::uint32_t s, int scale) {
        return lattice_case(LatticeShape::parallelogram, a, b, holes, jitter, s, scale);
      },
      rc::gen::inRange(1, 8), rc::gen::inRange(1, 8), rc::gen::inRange(0, 3), often_zero(250),
      seed(), scale_exponent());
  auto hexagon = rc::gen::apply(
      [](int radius, int holes, int jitter, std::uint32_t s, int scale) {
        return lattice_case(LatticeShape::hexagon, radius, radius, holes, jitter, s, scale);
      },
      rc::gen::inRange(1, 5), rc::gen::inRange(0, 4), often_zero(250), seed(), scale_exponent());
  auto near_right = rc::gen::apply(
      [](int nx, int ny, int margin, int scale) { return near_right_case(nx, ny, margin, scale); },
      rc::gen::inRange(1, 6), rc::gen::inRange(1, 6),
      rc::gen::weightedOneOf<int>({{2, rc::gen::inRange(1, 12)}, {1, rc::gen::inRange(12, 41)}}),
      scale_exponent());
  auto conformal = rc::gen::apply(
      [](int n, int grading, int scale) { return conformal_case(n, grading, scale); },
      rc::gen::inRange(1, 8), rc::gen::inRange(0, 2000), scale_exponent());
  return rc::gen::weightedOneOf<MeshCase>(
      {{4, parallelogram}, {3, hexagon}, {2, near_right}, {2, conformal}});
}

// 3D: the (partial) icosahedral star and the regular tetrahedron, jittered slightly, and
// A15 blocks of 1..3 cells per side (up to 343 vertices), their interior vertices moved by up
// to 64 * 2^-10 cell edges where every tetrahedron stays acute (a15_blocks.hpp).
inline rc::Gen<MeshCase> mesh_3d() {
  auto star =
      rc::gen::apply([](int kept, int jitter, std::uint32_t s,
                        int scale) { return icosahedral_case(20 - kept, jitter, s, scale); },
                     rc::gen::inRange(0, 20), often_zero(150), seed(), scale_exponent());
  auto single = rc::gen::apply(
      [](int jitter, std::uint32_t s, int scale) { return tetrahedron_case(jitter, s, scale); },
      often_zero(200), seed(), scale_exponent());
  auto block = rc::gen::apply([](int nx, int ny, int nz, int jitter, std::uint32_t s,
                                 int scale) { return a15_case(nx, ny, nz, jitter, s, scale); },
                              rc::gen::inRange(1, 4), rc::gen::inRange(1, 4),
                              rc::gen::inRange(1, 4), often_zero(65), seed(), scale_exponent());
  return rc::gen::weightedOneOf<MeshCase>({{3, star}, {1, single}, {3, block}});
}

// Dimensions as a bit mask: 1 = 1D, 2 = 2D, 4 = 3D.
inline rc::Gen<MeshCase> mesh(int dimensions = 7) {
  std::vector<std::pair<std::size_t, rc::Gen<MeshCase>>> choices;
  if (dimensions & 1) choices.push_back({3, mesh_1d()});
  if (dimensions & 2) choices.push_back({5, mesh_2d()});
  if (dimensions & 4) choices.push_back({2, mesh_3d()});
  // weightedOneOf takes an initializer list: pick by a weighted index instead.
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < choices.size(); ++i) index.insert(index.end(), choices[i].first, i);
  return rc::gen::mapcat(rc::gen::elementOf(index),
                         [choices](std::size_t i) { return choices[i].second; });
}

struct FieldFilter {
  bool time_dependent = true;  // pulse
  bool anisotropic = true;     // aniso
  bool steep = true;           // fields with Delta * Lipschitz >= 1
};

inline rc::Gen<FieldKind> field_kind(const FieldFilter& filter) {
  // Repetition is the weight: constant fields and the Lipschitz families most often.
  std::vector<FieldKind> kinds = {FieldKind::slope, FieldKind::slope,     FieldKind::wave_speed,
                                  FieldKind::ramp,  FieldKind::ramp,      FieldKind::layered,
                                  FieldKind::sine,  FieldKind::per_vertex};
  if (filter.time_dependent) kinds.push_back(FieldKind::pulse);
  if (filter.anisotropic) kinds.push_back(FieldKind::aniso);
  return rc::gen::elementOf(kinds);
}

// Base slope exponent: near 1 mostly, sometimes near the paper's bounds (alpha close to 0
// or to pi/2: slopes 2^+-10, 2^+-20).
inline rc::Gen<int> slope_exponent() {
  return rc::gen::weightedOneOf<int>({{6, symmetric(3)}, {1, rc::gen::element(10, -10, 20, -20)}});
}

inline rc::Gen<FieldCase> field_for(const MeshCase& mesh, const FieldFilter& filter) {
  return rc::gen::apply(
      [mesh](FieldKind kind, int exponent, int mantissa, int a, int b, int c, std::uint32_t s,
             bool steep) {
        FieldKnobs knobs;
        knobs.slope_exponent = exponent;
        knobs.mantissa = mantissa;
        knobs.a = a;
        knobs.b = b;
        knobs.c = c;
        knobs.seed = s;
        knobs.steep = steep;
        return field_case(kind, mesh, knobs);
      },
      field_kind(filter), slope_exponent(), rc::gen::inRange(0, 8), rc::gen::inRange(0, 40),
      rc::gen::inRange(0, 40), rc::gen::inRange(0, 40), seed(),
      filter.steep ? rc::gen::weightedElement<bool>({{4, false}, {1, true}})
                   : rc::gen::just(false));
}

struct ScenarioFilter {
  int dimensions = 7;
  FieldFilter field;
  bool non_flat = true;       // allow causal non-flat initial fronts
  bool random_split = false;  // 1D: PitchOptions::split_1d at random
  int max_quarters = 13;      // T = t_max + q/4 * Delta * s_min, q in [1, max_quarters)
};

// A whole case: mesh, field, initial front, slab end, heuristic.
inline rc::Gen<Scenario> scenario(const ScenarioFilter& filter = {}) {
  return rc::gen::mapcat(mesh(filter.dimensions), [filter](const MeshCase& m) {
    return rc::gen::mapcat(field_for(m, filter.field), [filter, m](const FieldCase& field) {
      return rc::gen::apply(
          [filter, m, field](int amplitude, std::uint32_t s, int quarters, Heuristic heuristic,
                             bool split) {
            Scenario sc;
            sc.mesh = m;
            sc.field = field;
            sc.heuristic = heuristic;
            sc.split_1d = split && m.dimension == 1;
            const SpaceMesh built = SpaceMesh::build(m.data, {true});
            const auto cone_field = field.make();
            sc.initial_times = causal_front(built, *cone_field, amplitude, s);
            sc.end_time = slab_end(built, *cone_field, sc.initial_times, quarters);
            return sc;
          },
          filter.non_flat
              ? rc::gen::weightedOneOf<int>({{2, rc::gen::just(0)}, {1, rc::gen::inRange(0, 9)}})
              : rc::gen::just(0),
          seed(), rc::gen::inRange(1, filter.max_quarters),
          rc::gen::element(Heuristic::lowest_apex, Heuristic::optimal_face_angle,
                           Heuristic::max_volume, Heuristic::lowest_node),
          filter.random_split ? rc::gen::arbitrary<bool>() : rc::gen::just(false));
    });
  });
}

}  // namespace gen
}  // namespace tents::support
