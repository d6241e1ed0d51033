#pragma once
// The pictures `tents render` draws (docs/render.md), from scenes in doubles: drawing only,
// every fact they show (levels, groups, non-causal faces, non-acute elements) decided
// before, exactly (scene.hpp).
//
//  - 1D x TIME: the (x, t) plane, one <polygon> per triangle filled by level, time, tent
//    or group, non-causal interior edges dashed red;
//  - 2D x TIME: an oblique projection (x, y, t) -> screen of the tetrahedra's edges, each
//    coloured by the first (lowest) level or the mean time of the tetrahedra that have it;
//    above `max_elements` edges only the tetrahedra of every s-th level are drawn, and the
//    caption says so; or (`fronts`) successive fronts as translucent triangles;
//  - a space mesh (1D or 2D), its non-acute elements filled in orange.

#include <string>
#include <vector>

namespace tents::render {

enum class ColourBy { level, time, tent, group };

struct PictureOptions {
  double width = 960;
  double height = 720;
  ColourBy colour_by = ColourBy::level;
  std::string title;          // empty: one made from the file name
  long max_elements = 20000;  // polygons (1D) or edges (2D) drawn at most
  // 2D x TIME: 0 draws the tetrahedra's edges; K > 0 draws K successive fronts instead (the
  // upper boundary of the tetrahedra of levels <= L, for K levels L up to the last).
  int fronts = 0;
};

struct SlabScene {
  std::string name;            // the input file, for the title
  int n = 1;                   // space dimension, 1 or 2
  std::vector<double> points;  // (n + 1) per vertex, time last
  std::vector<int> simplices;  // (n + 2) per simplex
  std::vector<int> level;      // per simplex (-1: on or after a cycle)
  std::vector<int> group;      // per simplex
  std::vector<long> tent;      // per simplex, empty when the file has none
  // Interior faces that are not causal, (n + 1) vertex ids each (welded ids as in
  // `simplices`); computed for 1D only.
  std::vector<int> noncausal_faces;
  std::vector<long> noncausal_simplex;  // per face, a simplex that has it
  bool noncausal_known = false;
  long noncausal_count = 0;  // the certifier's count of non-causal interior faces
  long levels = 0, groups = 0, k = 0;
  bool certified = false;
};

struct SpaceScene {
  std::string name;
  int n = 2;                    // 1 or 2
  std::vector<double> points;   // n per vertex
  std::vector<int> simplices;   // (n + 1) per simplex
  std::vector<char> non_acute;  // per simplex: some angle >= 90 degrees
};

// The whole SVG document. Throws tents::InputError (name, 0, ...) for a scene it cannot
// draw (a dimension it does not handle, too many elements for a space mesh).
std::string draw_slab(const SlabScene& scene, const PictureOptions& options);
std::string draw_space_mesh(const SpaceScene& scene, const PictureOptions& options);

}  // namespace tents::render
