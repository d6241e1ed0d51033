// The per-face set of distinct cones that the pitcher decides causality against.

#include "distinct_cones.hpp"

#include <gtest/gtest.h>

#include <array>
#include <stdexcept>

namespace tents {
namespace {

TEST(DistinctCones, EqualConesAreKeptOnce) {
  std::array<Cone, 3> cones{};
  int count = 0;
  Cone aniso = Cone::from_slope(1.0);
  aniso.isotropic = false;
  aniso.metric = {2, 0, 1, 0, 0, 1};
  for (const Cone& c :
       {Cone::from_slope(1.0), Cone::from_slope(1.0), Cone::from_wave_speed(1.0), aniso, aniso}) {
    add_distinct(cones, count, c);
  }
  EXPECT_EQ(count, 2);  // slope 1 is wave speed 1; the anisotropic cone differs
  EXPECT_TRUE(same_cone(cones[1], aniso));
}

TEST(DistinctCones, OneTooManyThrowsInsteadOfDroppingAConstraint) {
  // A dropped cone would never be checked, and the face would be declared causal without
  // it: a wrong answer. The full set must refuse, and keep what it has.
  std::array<Cone, 2> cones{};
  int count = 0;
  add_distinct(cones, count, Cone::from_slope(1.0));
  add_distinct(cones, count, Cone::from_slope(2.0));
  EXPECT_NO_THROW(add_distinct(cones, count, Cone::from_slope(2.0)));  // already there
  EXPECT_THROW(add_distinct(cones, count, Cone::from_slope(0.5)), std::length_error);
  EXPECT_EQ(count, 2);
  EXPECT_EQ(cones[0].slope, 1.0);
  EXPECT_EQ(cones[1].slope, 2.0);
}

}  // namespace
}  // namespace tents
