// The base choice a caller gets without asking for one, per space dimension. Measured with
// meshes/cases/measure_heuristics.sh (slope 1; docs/paper-cases.md, "The default
// heuristic"), counting tents to T:
//  - 1D: face-angle. On a uniform interval it pitches 512.5 tents per vertex per unit time
//    against the optimum 1 / (2 s h) = 512, where lowest-apex and lowest-node take 768 (it
//    leapfrogs: each tent rises the full 2 s h); 2.7% fewer on a graded interval.
//  - 2D: face-angle. 7-8% fewer tents than lowest-apex on the uniform lattice and the
//    lattice with holes, 0.1-1.2% fewer on the graded annulus and Gmsh's meshes; 5% more on
//    the conformally graded sector, the one mesh where it loses.
//  - 3D: lowest-apex (the paper's choice). No heuristic wins by more than 1.5% on both the
//    acute A15 block (face-angle 0.3-0.9% fewer) and Gmsh's ball and holed box (max-volume
//    0.3-1.5% fewer, face-angle 0.5-1.2% more): no reason to change.

#include "tents/pitch/pitcher.hpp"

namespace tents {

Heuristic default_heuristic(int dimension) {
  return dimension == 3 ? Heuristic::lowest_apex : Heuristic::optimal_face_angle;
}

}  // namespace tents
