// The reachable search's steps, each alone (objectives/reach_steps.hpp; issue 25, item 5): the
// slice seed, the lower bound, the escape witness, the upper tree's rounds, the cut's widening and
// the work budget, against closed forms and against what each step promises.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "objectives/evaluate.hpp"
#include "objectives/link_slice.hpp"
#include "objectives/reach_steps.hpp"
#include "synth/joints/p2p2.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::reach;
using namespace vj::test;

namespace {
Joint p2p2(double th, double r, double ch2) {
  JointParams p = a2_params();
  p.theta = th * kDeg;
  p.radius = r;
  p.ch2 = ch2;
  return make_p2p2(p).joint;
}
constexpr double kTol = 1.7453292519943295e-5;  // the search's default tolerance, 1e-3 deg [rad]
constexpr double kLimit = 45.0 * kDeg;
double tol_len(const Joint& j) { return kTouchingTolRel * joint_scale(j); }
}  // namespace

// Step 1. The slice seed is the profile's peak (the slice component lies in the reachable one), only
// for the window the slice analysed; a slice continuation that reached the limit is a final escape.
TEST(ReachSteps, TheSliceSeedIsTheProfilesPeakAndItsEscapeIsFinal) {
  const Joint j = make_p2p2(a2_params()).joint;
  const Evaluation ev = evaluate_exact(j);
  ReachResult res;
  EXPECT_FALSE(seed_from_slice(j, ev, ev.window, kLimit, res));
  EXPECT_EQ(res.rotation(), ev.max_rotation);
  EXPECT_GT(res.translation_lo, 0.0);
  ReachResult other;  // another window: the profile says nothing of it
  EXPECT_FALSE(seed_from_slice(j, ev, Interval{ev.window.lo, 0.5 * (ev.window.lo + ev.window.hi)}, kLimit, other));
  EXPECT_EQ(other.rotation(), 0.0);

  Evaluation escaped = ev;  // the continuation at x = -0.1 reached the limit
  escaped.rotation_unbounded = true;
  escaped.unbounded_x = -0.1;
  escaped.psi_limit = kLimit;
  ReachResult final_res;
  EXPECT_TRUE(seed_from_slice(j, escaped, ev.window, kLimit, final_res));
  EXPECT_TRUE(final_res.escapes && final_res.tight);
  EXPECT_EQ(final_res.up_lo, kLimit);
  ASSERT_EQ(final_res.witness.size(), 1u);
  EXPECT_EQ(final_res.witness[0].x, -0.1);
  EXPECT_EQ(final_res.witness[0].psi, 0.0);
}

// Step 3. The lower bound alone, on the slit joint (tests/worlds.hpp): turning up needs sliding in
// x, so the slice seed stays far below the closed form asin(H + slot_play); the grid levels and
// the climb reach it, never pass it, and every pose they name is feasible.
TEST(ReachSteps, TheLowerBoundAloneFindsTheRotationThatNeedsSlidingAndNeverPassesIt) {
  const double r = 0.1, H = 0.3, slot_play = 0.002;
  const Joint j = slit_joint(r, 0.005, slot_play, H, -1.5);
  const double truth = std::asin(H + slot_play);
  const Evaluation ev = evaluate_exact(j);
  ReachResult res;
  ASSERT_FALSE(seed_from_slice(j, ev, ev.window, kLimit, res));
  EXPECT_LT(res.up_lo, truth - 0.1);
  const Resolution rs = resolution_for(j, ev.window, kLimit, kTol, res.rotation());
  const double seed_up = res.up_lo;
  LowerBound lower(j, ev.window, kLimit, kTol, tol_len(j), rs);
  for (int level = 0; level < 3; ++level) {
    EXPECT_EQ(lower.run_level(level, ev.window, lower.work() + 200000, res), -1) << "no escape here";
    const double grid_up = res.up_lo;
    lower.lift(level, true, res);
    std::printf("slit, level %d: seed %.7f, grid %.7f, climbed %.7f deg; closed form %.7f deg\n", level, seed_up / kDeg,
                grid_up / kDeg, res.up_lo / kDeg, truth / kDeg);
    EXPECT_GE(res.up_lo, grid_up) << level;
    EXPECT_LE(res.up_lo, truth + 1e-8) << level;
    EXPECT_TRUE(pose_feasible(j, res.up_pose, 1e-9)) << level;
    // Level 0's columns are too coarse for the grid to see past the seed: the climb alone
    // reaches the closed form there.
    if (level == 0) {
      EXPECT_LT(grid_up, seed_up + 1e-9);
    }
    EXPECT_GT(res.up_lo, truth - kTol) << level;
  }
}

// Step 4. The escape witness is a chain of proved moves: from a node on the desired path (no
// parent, psi 0) to the limit, each node reached from the one before by LowerGrid::connected. A
// chain with a node left out is not one (the check can fail).
TEST(ReachSteps, TheEscapeWitnessIsAChainOfProvedMoves) {
  const Joint j = p2p2(85.0, 0.2, 1.2);  // escapes by sliding (Reachable.EscapeIsFlagged)
  const Evaluation ev = evaluate_exact(j);
  ReachResult res;
  ASSERT_FALSE(seed_from_slice(j, ev, ev.window, kLimit, res));
  LowerBound lower(j, ev.window, kLimit, kTol, tol_len(j), resolution_for(j, ev.window, kLimit, kTol, res.rotation()));
  int escape = -1;
  for (int level = 0; level < 6 && escape < 0; ++level) escape = lower.run_level(level, ev.window, lower.work() + 200000, res);
  ASSERT_GE(escape, 0);
  const std::vector<Proved>& nodes = lower.grid().nodes();
  const std::vector<int> chain = escape_chain(lower.grid(), escape);
  ASSERT_GE(chain.size(), 3u);
  EXPECT_EQ(nodes[chain.front()].parent, -1);
  EXPECT_EQ(nodes[chain.front()].pose.psi, 0.0);
  EXPECT_EQ(chain.back(), escape);
  EXPECT_NEAR(std::fabs(nodes[chain.back()].pose.psi), kLimit, 1e-12);
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const Proved& b = nodes[chain[k]];
    EXPECT_TRUE(lower.grid().connected(nodes[chain[k - 1]], b.pose.x, b.pose.psi, b.s)) << k;
  }
  const Proved& last = nodes[chain.back()];
  EXPECT_FALSE(lower.grid().connected(nodes[chain.front()], last.pose.x, last.pose.psi, last.s));
  const std::vector<Pose> poses = escape_witness(lower.grid(), escape);
  ASSERT_EQ(poses.size(), chain.size());
  for (std::size_t k = 0; k < chain.size(); ++k) EXPECT_EQ(poses[k].psi, nodes[chain[k]].pose.psi);
}

// Step 5 and 6 alone, with the lower bound given by the closed form (two pins in a slot: psi_max =
// asin(2 (h - r) / d)). With the proved value just below the truth, the tree's rounds close onto
// it and the component's boxes hold the peak pose; with the proved value 5 tolerances short, no
// round can decide and no bound falls below the truth.
TEST(ReachSteps, TheUpperTreeAloneClosesOnTheClosedFormAndNeverFallsBelowIt) {
  const double d = 2.0, h = 0.2, r = 0.1;
  const Joint j = two_contacts_in_slot(d, h, r);
  const double truth = std::asin(2.0 * (h - r) / d);
  for (double short_by : {0.5 * kTol, 5.0 * kTol}) {
    ReachResult res;
    res.up_lo = truth - short_by;
    res.down_lo = -(truth - short_by);
    const Resolution rs = resolution_for(j, *j.window, kLimit, kTol, res.rotation());
    UpperTree upper(j, *j.window, kLimit, tol_len(j), rs.tree_nx, rs.tree_dp);
    const CutWidening widening;  // fixed: a widened cut would let a short lower bound decide
    bool decided = false;
    for (int round = 0; round < 40 && !decided; ++round) {
      const Cut cut = widening.cut(res, false, kTol);
      const BoundRound br = bound_round(upper, cut, false, kTol, res);
      EXPECT_GE(res.up_hi, truth - 1e-12) << round;
      EXPECT_LE(res.down_hi, -truth + 1e-12) << round;
      decided = br.decided;
      if (!decided) split_cells(upper, frontier_splits(j, upper, br.comp, cut, tol_len(j)), cut);
    }
    std::printf("short by %.1e rad: bound %.9f deg, closed form %.9f deg, %d rounds, %lld cells\n", short_by,
                res.rotation_upper() / kDeg, truth / kDeg, res.rounds, upper.work());
    if (short_by < kTol) {
      ASSERT_TRUE(decided);
      EXPECT_LE(res.rotation_upper(), truth + kTol);
      const bool held = std::any_of(res.component.begin(), res.component.end(), [&](const PoseBox& b) {
        return b.x.lo <= -0.5 && -0.5 <= b.x.hi && b.y.lo <= 0.0 && 0.0 <= b.y.hi && b.psi.lo <= truth && truth <= b.psi.hi;
      });
      EXPECT_TRUE(held) << "the peak pose (x -0.5, y 0, psi_max) lies in the component's boxes";
    } else {
      EXPECT_FALSE(decided);
    }
  }
}

// Steps 7 and 8, the rules: the cut doubles after four rounds whose frontier stayed truly feasible
// (a round that split a frontier cell starts the count again); the lower bound gets its turn once
// the tree has spent more than twice its work plus 1000; the search stops past max_work.
TEST(ReachSteps, TheCutWidensAfterFourStuckRoundsAndTheBudgetBalancesTheBounds) {
  CutWidening w;
  ReachResult res;
  res.up_lo = 0.1;
  res.down_lo = -0.05;
  for (int k = 0; k < 3; ++k) w.after_round(true);
  w.after_round(false);
  for (int k = 0; k < 3; ++k) w.after_round(true);
  EXPECT_EQ(w.widen, 1.0);
  EXPECT_DOUBLE_EQ(w.cut(res, false, 0.01).up, 0.11);
  EXPECT_DOUBLE_EQ(w.cut(res, false, 0.01).down, 0.11);
  EXPECT_DOUBLE_EQ(w.cut(res, true, 0.01).down, 0.06);  // each side its own
  w.after_round(true);
  EXPECT_EQ(w.widen, 2.0);
  EXPECT_EQ(w.stuck, 0);
  EXPECT_DOUBLE_EQ(w.cut(res, false, 0.01).up, 0.12);

  WorkBudget b{10000};
  EXPECT_FALSE(b.spent(5000, 4000, 1000));
  EXPECT_TRUE(b.spent(5000, 4000, 1001));
  EXPECT_FALSE(b.lower_turn(3000, 1000));
  EXPECT_TRUE(b.lower_turn(3001, 1000));
  EXPECT_EQ(b.lower_budget(3001, 1000), 1000 + 3001 + 2 * 3001);
  b.lower_ran(3001);
  EXPECT_FALSE(b.lower_turn(6000, 1000));
  EXPECT_EQ(b.lower_budget(4000, 1500), 1500 + 4000 + 2 * (4000 - 3001));
  EXPECT_EQ(WorkBudget{10000}.lower_budget(600, 100), 100 + 2000 + 2 * 600);  // at least 2000

  // In a whole search: a budget too small for the slit joint stops it there, said, and what it
  // has is still a bracket of the closed form.
  const Joint j = slit_joint(0.1, 0.005, 0.002, 0.3, -1.5);
  const Evaluation ev = evaluate_exact(j);
  ReachOptions ro;
  ro.each_side = true;
  ro.max_work = 1000;
  const ReachResult rr = reachable_rotation(j, ev, ro);
  EXPECT_EQ(rr.stopped_by.rfind("max_work", 0), 0u) << rr.stopped_by;
  EXPECT_GT(rr.cells + rr.nodes + rr.trials, ro.max_work);
  EXPECT_LE(rr.up_lo, std::asin(0.302) + 1e-8);
  EXPECT_GE(rr.up_hi, std::asin(0.302) - 1e-8);
}
