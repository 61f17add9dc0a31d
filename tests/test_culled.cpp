// Contacts that never touch are left out only with a proof (objectives/culled_evaluation.hpp,
// issue 10 item 4): the culled answer is the full joint's.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "objectives/culled_evaluation.hpp"
#include "objectives/link_slice.hpp"
#include "synth/joints/p2p2.hpp"

using namespace vj;

namespace {
Joint a2() { return make_p2p2(a2_params()).joint; }
}  // namespace

// A.2 with 124 small contacts across the link's middle: left out, with the answer A.2's own.
TEST(Culled, IdleContactsAreLeftOutAndTheAnswerStays) {
  Joint j = a2();
  const Evaluation ev = evaluate_exact(j);
  const ReachResult rr = reachable_rotation(j, ev);
  for (int row = 0; row < 2; ++row)
    for (int i = 0; i < 62; ++i) j.contacts.push_back({"idle", {-0.25 + 0.5 * i / 61.0, row == 0 ? -0.05 : 0.05}, Circle{0.01}});
  const CulledRun r = evaluate_culled(j, EvalOptions{}, ReachOptions{});
  EXPECT_TRUE(r.culled);
  EXPECT_EQ(r.used, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(r.slice.max_rotation, ev.max_rotation);
  EXPECT_EQ(r.reach.rotation_upper(), rr.rotation_upper());
  EXPECT_EQ(r.slice.window_source, ev.window_source) << "the full joint's window, not the subset's \"option\"";
}

// The proof's step, the sweep of the arc: a contact at a = (0.5, 0) turning from 0 to 2 rad
// passes (0, 0.5), inside a plate from y = 0.45 up, though the middle angle's position
// (0.27, 0.42) is clear of it. Checked only at the middle angle, the box would pass.
TEST(Culled, TheArcsSweepIsPartOfTheCheck) {
  Joint j;
  j.theta = 1.0;
  j.walls = {{{{-2.0, 0.45}, {2.0, 0.45}, {2.0, 1.0}, {-2.0, 1.0}}, true}};
  const Contact c{"c", {0.5, 0.0}, Circle{0.01}};
  j.contacts = {c};
  EXPECT_FALSE(pose_feasible(j, Pose{0.0, 0.0, 0.5 * M_PI}, 1e-12));  // the arc does cross the wall
  EXPECT_TRUE(pose_feasible(j, Pose{0.0, 0.0, 1.0}, 1e-12));          // its middle does not
  EXPECT_FALSE(contact_clear_over(j, c, PoseBox{{0.0, 0.0}, {0.0, 0.0}, {0.0, 2.0}}, 1e-12));
  EXPECT_TRUE(contact_clear_over(j, c, PoseBox{{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.02}}, 1e-12));
}

// Random extra contacts across the link, some of which touch on the way: whatever is left out,
// the slice measure is the full joint's and the brackets agree.
TEST(Culled, RandomExtraContactsGiveTheFullJointsAnswer) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-0.45, 0.45), uy(-0.45, 0.45), ur(0.0, 0.06);
  int culled = 0;
  int trials = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Joint j = a2();
    for (int k = 0; k < 6; ++k) j.contacts.push_back({"x" + std::to_string(k), {ux(rng), uy(rng)}, Circle{ur(rng)}});
    const Evaluation ev = evaluate_exact(j);
    if (ev.blocked) continue;
    const ReachResult rr = reachable_rotation(j, ev);
    const CulledRun r = evaluate_culled(j, EvalOptions{}, ReachOptions{});
    culled += r.culled;
    ++trials;
    EXPECT_NEAR(r.slice.max_rotation, ev.max_rotation, 1e-9) << trial;
    EXPECT_LE(std::max(r.reach.rotation(), rr.rotation()), std::min(r.reach.rotation_upper(), rr.rotation_upper()) + 1e-12) << trial;
  }
  RecordProperty("culled", culled);
  EXPECT_GT(culled, 0);       // both paths are exercised: some joints are culled,
  EXPECT_LT(culled, trials);  // and some fall back to the full joint
}
