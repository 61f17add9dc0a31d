// The desired path blocked by a wall across it, reported at the right place and contact.
#include <gtest/gtest.h>

#include "objectives/blocked.hpp"
#include "objectives/evaluate.hpp"
#include "synth/joints/p2p2.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

TEST(Blocked, WallAcrossTheFirstLeg) {
  Joint j = two_contacts_in_slot(1.0, 0.2, 0.05);
  j.walls.push_back(Wall{{{0.0, -0.5}, {0.0, 0.5}}, false});  // a thin wall at world x = 0
  const BlockedReport b = check_desired_path(j, Interval{-1.0, 0.0}, 1e-9);
  ASSERT_TRUE(b.blocked);
  // The right contact (center x = +0.5) touches the wall's capsule when 0.5 + x = -0.05.
  EXPECT_EQ(j.contacts[b.contact].name, "right");
  EXPECT_EQ(b.wall, 2);
  EXPECT_NEAR(b.x, -0.55, 1e-8);  // entry at clearance r - tol: within tol of the exact -0.55
}

TEST(Blocked, WallAcrossTheSecondLeg) {
  JointParams p = a2_params();
  Joint j = make_p2p2(p).joint;
  // A plate across channel 2 at height y = 1.5.
  j.walls.push_back(Wall{{{-3, 1.5}, {3, 1.5}, {3, 1.6}, {-3, 1.6}}, true});
  const BlockedReport b = check_desired_path(j, *j.window, 1e-9);
  ASSERT_TRUE(b.blocked);
  // c2 and c3 are highest (y = .5) and reach y = 1.5 - r together, when x tan(theta) = .9;
  // the first of them in the file is reported.
  EXPECT_EQ(j.contacts[b.contact].name, "c2");
  EXPECT_NEAR(b.x, 0.9 / std::tan(p.theta), 1e-9);
}

TEST(Blocked, PointContactCrossingAThinWall) {
  Joint j = two_contacts_in_slot(1.0, 0.2, 0.0);
  j.walls.push_back(Wall{{{0.2, -0.1}, {0.2, 0.1}}, false});
  const BlockedReport b = check_desired_path(j, Interval{-1.0, 0.0}, 1e-9);
  ASSERT_TRUE(b.blocked);
  EXPECT_NEAR(b.x, -0.3, 1e-9);
}

TEST(Blocked, ThesisJointsAreClear) {
  for (double r : {0.0, 0.1}) {
    JointParams p = a2_params();
    p.radius = r;
    const Joint j = make_p2p2(p).joint;
    EXPECT_FALSE(check_desired_path(j, *j.window, 1e-9).blocked) << r;
  }
}
