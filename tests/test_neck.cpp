// The continuation in psi must not step over a thin neck: a slice whose interval closes and
// reopens as the link turns. A plain step-and-test with coarse steps would jump across it and
// report the far side's rotation.
#include <gtest/gtest.h>

#include "objectives/rotation_extent.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

// Two contacts at (+-1, 0), radius r, in the slot |y| <= .5, and a thin post across the slot at
// X0 = -cos(8 deg), half-thickness e. At x = 0 the left contact is at X = -cos(psi): it overlaps
// the post (at every y: the post spans the slot) exactly while |cos(psi) - cos(8 deg)| < r + e,
// i.e. for psi in (acos(cos 8 + r + e), acos(cos 8 - r - e)) = (6.89, 8.97) deg; beyond that the
// link is free again up to asin(2 (.5 - r) / 2) = 29.9 deg. The component of psi = 0 ends at the
// neck's near side.
TEST(Neck, ContinuationStopsAtTheNeck) {
  const double r = 0.002, e = 0.0005, x0 = -std::cos(8 * kDeg);
  Joint j = two_contacts_in_slot(2.0, 0.5, r);
  j.walls.push_back(Wall{{{x0 - e, -0.5}, {x0 + e, -0.5}, {x0 + e, 0.5}, {x0 - e, 0.5}}, true});
  ExtentOptions eo;
  eo.slice.tol = 1e-10;
  const ExtentResult up = rotation_extent(j, 0.0, desired_intervals(j, 0.0, eo.slice), +1, eo);
  EXPECT_FALSE(up.reached_limit);
  EXPECT_NEAR(up.psi, std::acos(std::cos(8 * kDeg) + r + e), 1e-8);
  // Turning the other way meets the mirror-image neck: the post is symmetric in psi.
  const ExtentResult down = rotation_extent(j, 0.0, desired_intervals(j, 0.0, eo.slice), -1, eo);
  EXPECT_NEAR(down.psi, -std::acos(std::cos(8 * kDeg) + r + e), 1e-8);
}
