// Reachable rotation in (x, y, psi) (issue 6) against closed forms, the slice measure, a joint
// designed so that only sliding in x lets it turn, and a plain grid flood fill.
#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <cstdio>
#include <deque>

#include "objectives/evaluate.hpp"
#include "objectives/link_slice.hpp"
#include "objectives/reachable.hpp"
#include "synth/joints/p2p2.hpp"
#include "synth/joints/pairs.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

namespace {
RotationMeasures measures(const Joint& j, const ReachOptions& ro = {}) {
  const Evaluation ev = evaluate_exact(j);
  return combine_measures(j, ev, reachable_rotation(j, ro));
}
Joint p2p2(double th, double r, double ch2 = 1.0) {
  P2P2Params p;
  p.theta = th * kDeg;
  p.radius = r;
  p.ch2 = ch2;
  return make_p2p2(p).joint;
}

// Two contacts A = (0, 0) and B = (1, 0) of radius r in a slot with little play (surfaces at
// y = +-(r + slot_play)),
// with a vertical slit in the ceiling at x = xs, 2(r + play) wide, whose top surface is at
// y = H + r. At fixed x, B can only swing on its arc about A, which leaves the slit's axis at
// second order, so the slice measure's psi_plus sees only what the mouth's play allows. Sliding in x as it
// turns, B rises straight up the slit while A stays in the slot: sin(psi) = H (to within the
// slot's play), the reachable rotation is asin(H); with A up the slit and B in the slot, -asin(H).
// (With no play at all the second motion keeps B exactly on a line while the link turns: a set of
// measure zero that no finite-margin certificate can follow, so the lower bound would miss it;
// the upper bound still holds it. docs/evaluator.md, "Reachable rotation".)
Joint slit_joint(double r, double play, double slot_play, double H, double xs) {
  Joint j;
  j.theta = kPi / 4;
  const double L = 20.0, w = r + play, f = r + slot_play;
  j.walls = {Wall{{{-L, -f - 5.0}, {L, -f - 5.0}, {L, -f}, {-L, -f}}, true},            // floor
             Wall{{{-L, f}, {xs - w, f}, {xs - w, f + 5.0}, {-L, f + 5.0}}, true},      // ceiling left of the slit
             Wall{{{xs + w, f}, {L, f}, {L, f + 5.0}, {xs + w, f + 5.0}}, true},        // ceiling right of it
             Wall{{{xs - w, H + r}, {xs + w, H + r}, {xs + w, f + 5.0}, {xs - w, f + 5.0}}, true}};  // slit top
  j.contacts = {{"A", {0.0, 0.0}, r}, {"B", {1.0, 0.0}, r}};
  j.window = Interval{xs - 2.0, xs + 0.5};  // x < 0 throughout; B and then A pass under the slit
  return j;
}
}  // namespace

TEST(Reachable, AgreesWithTheSliceWhereTheyCoincide) {
  ReachOptions fine;
  fine.x_cells = 200;
  fine.dpsi = 0.02 * kDeg;
  for (const Joint& j : {two_contacts_in_slot(2.0, 0.2, 0.1), make_p2_pair().joint, p2p2(76.0, 0.0)}) {
    const Evaluation ev = evaluate_exact(j);
    const ReachResult rr = reachable_rotation(j, fine);
    const RotationMeasures m = combine_measures(j, ev, rr);
    EXPECT_FALSE(m.escapes);
    EXPECT_NEAR(m.reachable, m.slice, 1e-9);  // the proved value is the slice's
    if (rr.upper_available) {
      EXPECT_LE(m.reachable_upper - m.slice, 3.0 * fine.dpsi);  // and nothing more, to the grid
    }
  }
}

TEST(Reachable, NeverBelowTheSlice) {
  for (const Joint& j : {p2p2(76.0, 0.1), p2p2(60.0, 0.1), p2p2(80.0, 0.25, 1.5), make_p2_pair().joint}) {
    const RotationMeasures m = measures(j);
    EXPECT_GE(m.reachable, m.slice);
    EXPECT_GE(m.reachable_upper, m.reachable);
  }
}

TEST(Reachable, RotationOnlyBySlidingInX) {
  const double r = 0.1, H = 0.3;
  const double slot_play = 0.002;
  const Joint j = slit_joint(r, 0.005, slot_play, H, -1.5);
  ReachOptions ro;
  ro.x_cells = 1000;
  ro.dpsi = 0.05 * kDeg;
  const Evaluation ev = evaluate_exact(j);
  const ReachResult rr = reachable_rotation(j, ro);
  std::printf("slit: slice %.4f deg, reachable up [%.4f, %.4f] down [%.4f, %.4f] deg, asin(H) %.4f deg\n", ev.max_rotation / kDeg,
              rr.up_lo / kDeg, rr.up_hi / kDeg, rr.down_lo / kDeg, rr.down_hi / kDeg, std::asin(H) / kDeg);
  // Turning up needs B to go up the slit, which at fixed x it cannot: the slice measure's psi_plus
  // stays at what the mouth's play allows. (Turning down, A goes up the slit and B slides along
  // the slot at fixed x: the slice measure sees that one, and so does the reachable.)
  double slice_up = 0.0, slice_down = 0.0;
  for (const ProfilePoint& p : ev.profile) {
    slice_up = std::max(slice_up, p.psi_plus);
    slice_down = std::min(slice_down, p.psi_minus);
  }
  // At fixed x, B's center drifts left by 1 - cos(psi) as it swings; once it is in the slit's
  // straight part (center above y = r + slot_play, from psi_m = asin(r + slot_play) on) the slit
  // leaves it 2 play of drift: psi_s = acos(cos(psi_m) - 2 play), 0.175 rad here, against asin(H) =
  // 0.305 with sliding.
  const double psi_m = std::asin(r + slot_play), psi_s = std::acos(std::cos(psi_m) - 2.0 * 0.005);
  EXPECT_LT(slice_up, psi_s + 0.005);
  EXPECT_GT(rr.up_lo, slice_up + 0.1);
  EXPECT_NEAR(slice_down, rr.down_lo, 2.0 * ro.dpsi + 1e-3);  // the slice measure: only the mouth's play
  EXPECT_FALSE(rr.escapes);
  // B up the slit: sin(psi) = H, give or take the slot's play (the other contact's y may move by it).
  const double lo = std::asin(H - slot_play), hi = std::asin(H + slot_play);
  EXPECT_GE(rr.up_lo, lo - 2.0 * ro.dpsi);  // the lower bound comes close from below
  EXPECT_LE(rr.up_lo, hi);
  EXPECT_GE(rr.up_hi, lo);                  // the upper bound holds it
  EXPECT_LE(rr.up_hi, hi + 2.0 * ro.dpsi);
  EXPECT_GE(-rr.down_lo, lo - 2.0 * ro.dpsi);  // A up the slit: the mirror image
  EXPECT_LE(-rr.down_hi, hi + 2.0 * ro.dpsi);
}

// A wide, steep second channel with large contacts: the slice measure rates it at 16 degrees, but
// sliding in x the link turns on to the 45 degree limit (MODEL.md section 4).
TEST(Reachable, EscapeIsFlagged) {
  const Joint j = p2p2(85.0, 0.2, 1.2);
  const Evaluation ev = evaluate_exact(j);
  EXPECT_FALSE(ev.rotation_unbounded);
  EXPECT_LT(ev.max_rotation, 20.0 * kDeg);
  const RotationMeasures m = combine_measures(j, ev, reachable_rotation(j));
  EXPECT_TRUE(m.escapes);
  const RotationMeasures ok = measures(p2p2(76.0, 0.1));
  EXPECT_FALSE(ok.escapes);
}

// A plain flood fill over a pose grid (6-neighbours, each pose tested on its own) at increasing
// resolution approaches the certified interval [lower, upper]: its value ends inside it, up to
// its own resolution.
TEST(Reachable, GridFloodFillConvergesIntoTheBounds) {
  const Joint j = p2p2(76.0, 0.1);
  ReachOptions ro;
  ro.x_cells = 800;
  ro.dpsi = 0.02 * kDeg;
  const Evaluation ev = evaluate_exact(j);
  const RotationMeasures m = combine_measures(j, ev, reachable_rotation(j, ro));
  const double tol = 1e-10 * joint_scale(j);
  std::vector<double> answers;
  for (int n : {41, 81, 161}) {  // odd: y = y_d and psi = 0 are grid values
    const int nx = n, ny = n, np = n;
    const Interval X{-0.12, 0.06}, Y{-0.06, 0.06}, P{-4.0 * kDeg, 4.0 * kDeg};
    auto idx = [&](int a, int b, int c) { return (static_cast<std::size_t>(a) * ny + b) * np + c; };
    std::vector<char> seen(static_cast<std::size_t>(nx) * ny * np, 0);
    auto pose = [&](int a, int b, int c) {
      const double x = X.lo + a * X.width() / (nx - 1);
      return Pose{x, desired_y(j, x) + Y.lo + b * Y.width() / (ny - 1), P.lo + c * P.width() / (np - 1)};
    };
    std::deque<std::array<int, 3>> q;
    for (int a = 0; a < nx; ++a) {
      const int b = (ny - 1) / 2, c = (np - 1) / 2;
      if (pose_feasible(j, pose(a, b, c), tol)) { seen[idx(a, b, c)] = 1; q.push_back({a, b, c}); }
    }
    double best = 0.0;
    while (!q.empty()) {
      const auto [a, b, c] = q.front();
      q.pop_front();
      best = std::max(best, std::fabs(pose(a, b, c).psi));
      const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      for (const auto& e : d) {
        const int a2 = a + e[0], b2 = b + e[1], c2 = c + e[2];
        if (a2 < 0 || a2 >= nx || b2 < 0 || b2 >= ny || c2 < 0 || c2 >= np || seen[idx(a2, b2, c2)]) continue;
        if (!pose_feasible(j, pose(a2, b2, c2), tol)) continue;
        seen[idx(a2, b2, c2)] = 1;
        q.push_back({a2, b2, c2});
      }
    }
    answers.push_back(best);
  }
  // The grid's distance to the certified interval shrinks, and ends within its psi step.
  auto outside = [&](double v) { return std::max({0.0, m.reachable - v, v - m.reachable_upper}); };
  for (double a : answers) std::printf("flood fill %.6f deg, certified [%.6f, %.6f]\n", a / kDeg, m.reachable / kDeg, m.reachable_upper / kDeg);
  EXPECT_LT(outside(answers[2]), outside(answers[0]));
  EXPECT_LT(outside(answers[2]), 0.05 * m.reachable);
}
