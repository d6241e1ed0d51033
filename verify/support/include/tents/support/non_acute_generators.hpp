#pragma once
// RapidCheck generators of non-acute meshes and scenarios on them (issue 11), over the
// deterministic builders of non_acute_meshes.hpp. Header only, like generators.hpp: only the
// property tests link RapidCheck. Every generator draws small integers, so a failing case
// shrinks toward fewer cells, no jitter, no grading, scale 2^0, a flat front and an earlier
// slab end.

#include <rapidcheck.h>

#include <cstdint>
#include <vector>

#include "tents/support/generators.hpp"
#include "tents/support/non_acute_meshes.hpp"
#include "tents/support/scenario.hpp"

namespace tents::support::gen {

inline rc::Gen<Diagonals> diagonals() {
  return rc::gen::element(Diagonals::parallel, Diagonals::alternating, Diagonals::random);
}

// A grading exponent: none, moderate, or strong (2^8 to 2^10 across the mesh).
inline rc::Gen<int> grading_exponent() {
  return rc::gen::weightedOneOf<int>(
      {{1, rc::gen::just(0)}, {2, rc::gen::inRange(1, 8)}, {2, rc::gen::inRange(8, 11)}});
}

// 1D: up to 12 cells, graded or shuffled, length ratio up to 2^10.
inline rc::Gen<MeshCase> graded_interval() {
  return rc::gen::apply(
      [](int cells, int ratio, bool shuffled, std::uint32_t s, int scale) {
        return graded_interval_case(cells, ratio, shuffled, s, scale);
      },
      rc::gen::inRange(1, 13), grading_exponent(), rc::gen::arbitrary<bool>(), seed(),
      scale_exponent());
}

// 2D: up to 7 x 7 squares cut into right triangles, jittered by up to 45% of the spacing.
inline rc::Gen<MeshCase> right_grid() {
  return rc::gen::apply([](int nx, int ny, Diagonals d, int jitter, std::uint32_t s,
                           int scale) { return right_grid_case(nx, ny, d, jitter, s, scale); },
                        rc::gen::inRange(1, 6), rc::gen::inRange(1, 6), diagonals(),
                        often_zero(450), seed(), scale_exponent());
}

// 2D: up to 7 x 7 cells graded toward a corner, ratios up to 2^10 per axis.
inline rc::Gen<MeshCase> graded_grid() {
  return rc::gen::apply([](int nx, int ny, int rx, int ry, Diagonals d, std::uint32_t s,
                           int scale) { return graded_grid_case(nx, ny, rx, ry, d, s, scale); },
                        rc::gen::inRange(1, 6), rc::gen::inRange(1, 6), grading_exponent(),
                        grading_exponent(), diagonals(), seed(), scale_exponent());
}

// 2D: Delaunay triangulations of 3 to 40 random lattice points (lattice 2^3 to 2^12: coarse
// lattices give cocircular and collinear points, fine ones thin triangles).
inline rc::Gen<MeshCase> delaunay_2d() {
  return rc::gen::apply([](int points, int bits, std::uint32_t s,
                           int scale) { return delaunay_2d_case(points, bits, s, scale); },
                        rc::gen::inRange(3, 41), rc::gen::inRange(3, 13), seed(), scale_exponent());
}

// 3D: up to 3 x 3 x 2 Kuhn cubes, jittered by up to 30% of the spacing.
inline rc::Gen<MeshCase> kuhn_grid() {
  return rc::gen::apply([](int nx, int ny, int nz, int jitter, std::uint32_t s,
                           int scale) { return kuhn_grid_case(nx, ny, nz, jitter, s, scale); },
                        rc::gen::inRange(1, 4), rc::gen::inRange(1, 4), rc::gen::inRange(1, 3),
                        often_zero(300), seed(), scale_exponent());
}

// 3D: up to 3 x 3 x 2 Kuhn cubes graded toward a corner, ratios up to 2^10 per axis.
inline rc::Gen<MeshCase> graded_kuhn() {
  return rc::gen::apply([](int nx, int ny, int nz, int rx, int ry, int rz,
                           int scale) { return graded_kuhn_case(nx, ny, nz, rx, ry, rz, scale); },
                        rc::gen::inRange(1, 4), rc::gen::inRange(1, 4), rc::gen::inRange(1, 3),
                        grading_exponent(), grading_exponent(), grading_exponent(),
                        scale_exponent());
}

// 3D: Delaunay tetrahedralizations of 4 to 16 random lattice points (slivers included).
inline rc::Gen<MeshCase> delaunay_3d() {
  return rc::gen::apply([](int points, int bits, std::uint32_t s,
                           int scale) { return delaunay_3d_case(points, bits, s, scale); },
                        rc::gen::inRange(4, 17), rc::gen::inRange(3, 11), seed(), scale_exponent());
}

// The fields of the progress-rule properties: a constant slope most often, a random
// per-vertex slope field, a sine field (time-independent: the box rule fixes its boxes from
// the initial cones).
inline rc::Gen<FieldCase> progress_field_for(const MeshCase& mesh) {
  return rc::gen::apply(
      [mesh](FieldKind kind, int exponent, int mantissa, int a, int b, std::uint32_t s,
             bool steep) {
        FieldKnobs knobs;
        knobs.slope_exponent = exponent;
        knobs.mantissa = mantissa;
        knobs.a = a;
        knobs.b = b;
        knobs.seed = s;
        knobs.steep = steep;
        return field_case(kind, mesh, knobs);
      },
      rc::gen::element(FieldKind::slope, FieldKind::slope, FieldKind::per_vertex, FieldKind::sine),
      slope_exponent(), rc::gen::inRange(0, 8), rc::gen::inRange(0, 40), rc::gen::inRange(0, 40),
      seed(), rc::gen::weightedElement<bool>({{4, false}, {1, true}}));
}

// A whole case on a non-acute mesh: field, flat or non-flat initial front (box_front: one
// that keeps the box rule's invariant, so that its guarantee applies), slab end
// progress_slab_end with q in [1, max_quarters), heuristic.
inline rc::Gen<Scenario> non_acute_scenario(rc::Gen<MeshCase> meshes, int max_quarters = 9) {
  return rc::gen::mapcat(std::move(meshes), [max_quarters](const MeshCase& m) {
    return rc::gen::mapcat(progress_field_for(m), [max_quarters, m](const FieldCase& field) {
      return rc::gen::apply(
          [m, field](int amplitude, std::uint32_t s, int quarters, Heuristic heuristic) {
            Scenario sc;
            sc.mesh = m;
            sc.field = field;
            sc.heuristic = heuristic;
            const SpaceMesh built = SpaceMesh::build(m.data, {false});
            const auto cone_field = field.make();
            sc.initial_times = box_front(built, *cone_field, amplitude, s);
            sc.end_time = progress_slab_end(built, *cone_field, sc.initial_times, quarters);
            return sc;
          },
          rc::gen::weightedOneOf<int>({{1, rc::gen::just(0)}, {1, rc::gen::inRange(1, 9)}}), seed(),
          rc::gen::inRange(1, max_quarters),
          rc::gen::element(Heuristic::lowest_apex, Heuristic::optimal_face_angle,
                           Heuristic::max_volume, Heuristic::lowest_node));
    });
  });
}

}  // namespace tents::support::gen
