#pragma once
// Colours of the pictures: a sequential ramp for ordered values (level, time) and a
// categorical palette for identities (tent, group), both chosen to stay apart on white and
// in grey print.

#include <string>
#include <vector>

namespace tents::render {

// The ramp at u in [0, 1] (clamped), as "#rrggbb": dark indigo through blue, teal and green
// to yellow.
std::string ramp_colour(double u);
// `count` colours along the ramp, for a gradient legend.
std::vector<std::string> ramp_stops(int count);
// One of ten distinct colours, by id modulo 10.
std::string category_colour(long id);

}  // namespace tents::render
