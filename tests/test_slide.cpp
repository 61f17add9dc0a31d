// A contact held in a zero-play channel slides along it while the link turns: its slice is a
// single y at every psi, so neither a pure rotation nor a straight move in (y, psi) can be
// certified (the straight move's |a| dpsi^2 / 8 margin exceeds zero play), and before the slide
// certificate the continuation crawled to its trial cap. slide_clear follows it exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "objectives/link_slice.hpp"
#include "objectives/rotation_extent.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

namespace {

// Contact "held" at a = (0, 1), radius .2, between thin walls at y = 1 +- .2 (zero play); contact
// "free" at a = (3, 0), radius .1, under the lower wall. Holding the first on y = 1 puts the
// reference point at y = 1 - cos(psi), so the second's center is at 1 - cos(psi) + 3 sin(psi)
// and it touches the lower wall (y = .8) from below at 3 sin(psi) - cos(psi) = -.3:
// psi* = atan(1/3) - asin(.3 / sqrt(10)).
Joint held_and_free() {
  Joint j;
  j.theta = kPi / 4;
  j.walls = {Wall{{{-10.0, 0.8}, {10.0, 0.8}}, false}, Wall{{{-10.0, 1.2}, {10.0, 1.2}}, false}};
  j.contacts = {{"held", {0.0, 1.0}, 0.2}, {"free", {3.0, 0.0}, 0.1}};
  j.window = Interval{-1.0, -0.5};
  return j;
}

}  // namespace

TEST(Slide, HeldContactTurnsUntilTheOtherTouches) {
  const Joint j = held_and_free();
  ExtentOptions eo;
  eo.slice.tol = 1e-10;
  const std::vector<Interval> start = desired_intervals(j, -0.7, eo.slice);
  ASSERT_EQ(start.size(), 1u);
  EXPECT_LT(start[0].width(), 1e-9);  // zero play: one y
  const ExtentResult up = rotation_extent(j, -0.7, start, +1, eo);
  EXPECT_TRUE(up.converged) << up.trials << " trials";
  const double expected = std::atan(1.0 / 3.0) - std::asin(0.3 / std::sqrt(10.0));
  EXPECT_NEAR(up.psi, expected, 1e-8);
  EXPECT_LT(up.trials, 300);
}

TEST(Slide, RefusesWhenTheHeldContactsChordCutsACorner) {
  // The same contact turning from psi = 0 to psi = 0.2 while held: certified. The same move with
  // a post in the channel where the held contact's center passes: refused.
  Joint j = held_and_free();
  const double y0 = 0.0, y1 = 1.0 - std::cos(0.2);
  EXPECT_TRUE(slide_clear(j, -0.7, y0, 0.0, y1, 0.2, 1e-10));
  // The held center moves from X = -0.7 to -0.7 - sin(0.2) = -0.899 along y = 1.
  j.walls.push_back(Wall{{{-0.80, 1.0}, {-0.79, 1.0}}, false});
  EXPECT_FALSE(slide_clear(j, -0.7, y0, 0.0, y1, 0.2, 1e-10));
}

TEST(Slide, RefusesWhenTheOtherContactWouldHitAWall) {
  // Past psi*, the free contact enters the lower wall: the slide to 0.3 rad is refused.
  const Joint j = held_and_free();
  EXPECT_FALSE(slide_clear(j, -0.7, 0.0, 0.0, 1.0 - std::cos(0.3), 0.3, 1e-10));
}
