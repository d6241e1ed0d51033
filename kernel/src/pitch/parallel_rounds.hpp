#pragma once
// The round schedule of tents/pitch/parallel_pitch.hpp, for pitch_slab.

#include "parallel_pitcher.hpp"
#include "tents/field/cone_field.hpp"
#include "tents/pitch/parallel_pitch.hpp"
#include "tents/pitch/pitch_slab.hpp"

namespace tents {

// Pitches until no candidate is left, as pitch_slab's serial loop does (the same tents at
// every vertex), on `threads` threads (resolved: at least 1). Counts into result.set_aside,
// result.apexes_not_proved_largest and result.rounds; the caller reads the pitcher's stats.
void pitch_in_rounds(RoundPitcher& pitcher, const SpaceMesh& mesh, const ConeField& field,
                     int threads, int min_parallel_round, SlabResult& result);

}  // namespace tents
