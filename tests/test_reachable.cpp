// Reachable rotation in (x, y, psi) (issue 6) against closed forms, the slice measure, a joint
// designed so that only sliding in x lets it turn, and a plain grid flood fill.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdio>
#include <deque>

#include "objectives/evaluate.hpp"
#include "objectives/link_slice.hpp"
#include "objectives/reachable.hpp"
#include "synth/joints/p1p1.hpp"
#include "synth/joints/p2p2.hpp"
#include "synth/joints/pairs.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

namespace {
RotationMeasures measures(const Joint& j, const ReachOptions& ro = {}) {
  const Evaluation ev = evaluate_exact(j);
  return combine_measures(j, ev, reachable_rotation(j, ev, ro));
}
Joint p2p2(double th, double r, double ch2 = 1.0) {
  JointParams p = a2_params();
  p.theta = th * kDeg;
  p.radius = r;
  p.ch2 = ch2;
  return make_p2p2(p).joint;
}

// A plain 6-neighbour flood fill over an n^3 grid of poses (x in X, y - y_d(x) in Y, psi in P) from
// the desired path's grid points, calling visit(pose) for each feasible pose it reaches.
template <class Visit>
void grid_flood_fill(const Joint& j, Interval X, Interval Y, Interval P, int n, double tol, Visit&& visit) {
  auto idx = [&](int a, int b, int c) { return (static_cast<std::size_t>(a) * n + b) * n + c; };
  std::vector<char> seen(static_cast<std::size_t>(n) * n * n, 0);
  auto pose = [&](int a, int b, int c) {
    const double x = X.lo + a * X.width() / (n - 1);
    return Pose{x, desired_y(j, x) + Y.lo + b * Y.width() / (n - 1), P.lo + c * P.width() / (n - 1)};
  };
  std::deque<std::array<int, 3>> q;
  for (int a = 0; a < n; ++a) {
    const int b = (n - 1) / 2, c = (n - 1) / 2;
    if (pose_feasible(j, pose(a, b, c), tol)) { seen[idx(a, b, c)] = 1; q.push_back({a, b, c}); }
  }
  while (!q.empty()) {
    const auto [a, b, c] = q.front();
    q.pop_front();
    visit(pose(a, b, c));
    const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const auto& e : d) {
      const int a2 = a + e[0], b2 = b + e[1], c2 = c + e[2];
      if (a2 < 0 || a2 >= n || b2 < 0 || b2 >= n || c2 < 0 || c2 >= n || seen[idx(a2, b2, c2)]) continue;
      if (!pose_feasible(j, pose(a2, b2, c2), tol)) continue;
      seen[idx(a2, b2, c2)] = 1;
      q.push_back({a2, b2, c2});
    }
  }
}
}  // namespace

TEST(Reachable, AgreesWithTheSliceWhereTheyCoincide) {
  const ReachOptions fine;
  for (const Joint& j : {two_contacts_in_slot(2.0, 0.2, 0.1), make_p2_pair().joint, p2p2(76.0, 0.0)}) {
    const Evaluation ev = evaluate_exact(j);
    const ReachResult rr = reachable_rotation(j, ev, fine);
    const RotationMeasures m = combine_measures(j, ev, rr);
    EXPECT_FALSE(m.escapes);
    EXPECT_NEAR(m.reachable, m.slice, 1e-9);  // the proved value is the slice's
    if (rr.upper_available) {
      EXPECT_TRUE(rr.tight);
      EXPECT_LE(m.reachable_upper - m.slice, fine.tol);  // and nothing more, to the tolerance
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
  ro.each_side = true;  // the upward side is the one that needs sliding
  const Evaluation ev = evaluate_exact(j);
  const ReachResult rr = reachable_rotation(j, ev, ro);
  EXPECT_TRUE(rr.tight) << rr.stopped_by;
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
  EXPECT_NEAR(slice_down, rr.down_lo, ro.tol + 1e-3);  // the slice measure: only the mouth's play
  EXPECT_FALSE(rr.escapes);
  // B up the slit: A's centre at the slot's bottom (y = -slot_play), B's at the slit's top (y = H):
  // sin(psi) = H + slot_play exactly. The bracket holds it, to the tolerance (and to the touching
  // tolerance's 1e-10 above it).
  const double truth = std::asin(H + slot_play);
  EXPECT_GE(rr.up_lo, truth - ro.tol);
  EXPECT_LE(rr.up_lo, truth + 1e-8);
  EXPECT_GE(rr.up_hi, truth - 1e-8);
  EXPECT_LE(rr.up_hi, truth + ro.tol);
  EXPECT_GE(-rr.down_lo, truth - ro.tol);  // A up the slit: the mirror image
  EXPECT_LE(-rr.down_hi, truth + ro.tol);
}

// A wide, steep second channel with large contacts: the slice measure rates it at 16 degrees, but
// sliding in x the link turns on to the 45 degree limit (docs/model.md section 4).
TEST(Reachable, EscapeIsFlagged) {
  const Joint j = p2p2(85.0, 0.2, 1.2);
  const Evaluation ev = evaluate_exact(j);
  EXPECT_FALSE(ev.rotation_unbounded);
  EXPECT_LT(ev.max_rotation, 20.0 * kDeg);
  const ReachResult rr = reachable_rotation(j, ev);
  const RotationMeasures m = combine_measures(j, ev, rr);
  EXPECT_TRUE(m.escapes);
  // The witness: poses on certified moves from the desired path (psi = 0) to the limit, each
  // feasible, each a grid step from the one before.
  ASSERT_GE(rr.witness.size(), 2u);
  EXPECT_EQ(rr.witness.front().psi, 0.0);
  EXPECT_NEAR(std::fabs(rr.witness.back().psi), ReachOptions{}.psi_limit, 1e-12);
  for (std::size_t k = 0; k < rr.witness.size(); ++k) {
    EXPECT_TRUE(pose_feasible(j, rr.witness[k], 1e-9)) << k;
    if (k > 0) {
      EXPECT_LT(std::fabs(rr.witness[k].psi - rr.witness[k - 1].psi), 1.0 * kDeg) << k;
    }
  }
  const RotationMeasures ok = measures(p2p2(76.0, 0.1));
  EXPECT_FALSE(ok.escapes);
  EXPECT_FALSE(ok.may_escape);
  // Issue 27, item 6: a decided escape is not also "undecided".
  EXPECT_FALSE(m.may_escape);
}

// Issue 27, item 6: a blocked desired path is not searched (there is no motion along it to
// bound): no bound, the reason said, and no work spent.
TEST(Reachable, ABlockedPathIsNotSearched) {
  Joint j = p2p2(76.0, 0.1);
  j.walls.push_back(Wall{{{-3, 1.5}, {3, 1.5}, {3, 1.6}, {-3, 1.6}}, true});  // a plate across channel 2
  const Evaluation ev = evaluate_exact(j);
  ASSERT_TRUE(ev.blocked);
  const ReachResult rr = reachable_rotation(j, ev);
  EXPECT_EQ(rr.skipped, "the desired path is blocked");
  EXPECT_FALSE(rr.upper_available);
  EXPECT_FALSE(rr.escapes);
  EXPECT_EQ(rr.cells + rr.nodes + rr.trials, 0);
  const RotationMeasures m = combine_measures(j, ev, rr);
  EXPECT_FALSE(m.may_escape);
  EXPECT_EQ(m.reachable, ev.max_rotation);
}

// A plain flood fill over a pose grid (6-neighbours, each pose tested on its own) at increasing
// resolution approaches the certified interval [lower, upper]: its value ends inside it, up to
// its own resolution.
TEST(Reachable, GridFloodFillConvergesIntoTheBounds) {
  const Joint j = p2p2(76.0, 0.1);
  const Evaluation ev = evaluate_exact(j);
  const RotationMeasures m = combine_measures(j, ev, reachable_rotation(j, ev));
  const double tol = 1e-10 * joint_scale(j);
  std::vector<double> answers;
  for (int n : {41, 81, 161}) {  // odd: y = y_d and psi = 0 are grid values
    const Interval X{-0.12, 0.06}, Y{-0.06, 0.06}, P{-4.0 * kDeg, 4.0 * kDeg};
    double best = 0.0;
    grid_flood_fill(j, X, Y, P, n, tol, [&](const Pose& p) { best = std::max(best, std::fabs(p.psi)); });
    answers.push_back(best);
  }
  // The grid's distance to the certified interval shrinks, and ends within its psi step.
  auto outside = [&](double v) { return std::max({0.0, m.reachable - v, v - m.reachable_upper}); };
  for (double a : answers) std::printf("flood fill %.6f deg, certified [%.6f, %.6f]\n", a / kDeg, m.reachable / kDeg, m.reachable_upper / kDeg);
  EXPECT_LT(outside(answers[2]), outside(answers[0]));
  EXPECT_LT(outside(answers[2]), 0.05 * m.reachable);
}

// Issue 10: the A.2 joint's reachable rotation to the default tolerance (1e-3 deg). The slice
// measure is the lower bound; the branch and bound brings the upper bound down to within the
// tolerance, with little work. Without the plate interiors in the cell supersets (always_inside)
// a contact "inside" a solid plate counts as free, the supersets leak there, and this work limit
// is hit with the upper bound at the 45 degree limit.
TEST(Reachable, A2BracketIsTightWithLittleWork) {
  const Joint j = make_p2p2(a2_params()).joint;
  const Evaluation ev = evaluate_exact(j);
  ReachOptions ro;
  ro.max_work = 20000;
  const ReachResult rr = reachable_rotation(j, ev, ro);
  EXPECT_TRUE(rr.tight) << rr.stopped_by;
  EXPECT_TRUE(rr.stopped_by.empty());
  EXPECT_FALSE(rr.may_escape);
  EXPECT_NEAR(rr.rotation(), ev.max_rotation, 1e-12);  // the slice peak is the lower bound
  EXPECT_GE(rr.rotation_upper(), rr.rotation());
  EXPECT_LE(rr.rotation_upper() - rr.rotation(), ro.tol);
  std::printf("A.2 reachable [%.6f, %.6f] deg, %lld cells, %lld nodes, %d rounds\n", rr.rotation() / kDeg,
              rr.rotation_upper() / kDeg, rr.cells, rr.nodes, rr.rounds);
}

// The window alone must not decide the answer (issue 10: a window of -40:10 used to hit the node
// cap and report a false may_escape), and a finer tolerance must not loosen the bracket.
TEST(Reachable, WideWindowAndFinerToleranceKeepTheAnswer) {
  const Joint j = make_p2p2(a2_params()).joint;
  EvalOptions eo;
  eo.window = Interval{-40.0, 10.0};
  const Evaluation wide = evaluate_exact(j, eo);
  const ReachResult rw = reachable_rotation(j, wide);
  EXPECT_TRUE(rw.tight) << rw.stopped_by;
  EXPECT_FALSE(rw.may_escape);
  const Evaluation ev = evaluate_exact(j);
  double last_lo = 0.0, last_hi = kInf;
  for (double tol_deg : {1e-1, 1e-2, 1e-3, 1e-4}) {
    ReachOptions ro;
    ro.tol = tol_deg * kDeg;
    const ReachResult rr = reachable_rotation(j, ev, ro);
    EXPECT_TRUE(rr.tight) << tol_deg;
    EXPECT_GE(rr.rotation(), last_lo - 1e-15);
    EXPECT_LE(rr.rotation_upper(), last_hi + ro.tol);  // within the finer tolerance of the coarser bound
    EXPECT_LE(rr.rotation_upper() - rr.rotation(), ro.tol);
    last_lo = rr.rotation();
    last_hi = rr.rotation_upper();
  }
  EXPECT_NEAR(rw.rotation(), last_lo, 1e-4 * kDeg);
}

// A P2P2 with a wide second channel at a steep angle escapes (issue 10: finer grids used to read
// "incomplete" with lower bounds of 75.6 and 33.5 deg): decided with a witness at every tolerance.
TEST(Reachable, EscapeIsDecidedAtEveryTolerance) {
  const Joint j = p2p2(85.0, 0.2, 1.2);
  const Evaluation ev = evaluate_exact(j);
  for (double tol_deg : {1e-1, 1e-3, 1e-5}) {
    ReachOptions ro;
    ro.tol = tol_deg * kDeg;
    const ReachResult rr = reachable_rotation(j, ev, ro);
    EXPECT_TRUE(rr.escapes) << tol_deg;
    EXPECT_FALSE(rr.may_escape);
    EXPECT_FALSE(rr.witness.empty());
  }
}

// Issue 10, item 2: the objective synthesis minimizes (the certified upper bound on the reachable
// rotation, bracketed to the tolerance) moves with the design. Sweep the contact radius of the A.2
// joint over 51 points: wherever the slice measure changes by more than the tolerance over a run
// of points, the objective changes too (no plateau). The check itself must catch a plateau: the
// same bound rounded up to 0.05 degree rows, as the fixed grid gave it on main, fails it.
namespace {
// The largest change of `ref` over a run of consecutive points where `f` stays the same.
double widest_plateau(const std::vector<double>& f, const std::vector<double>& ref) {
  double worst = 0.0;
  std::size_t a = 0;
  for (std::size_t b = 1; b <= f.size(); ++b) {
    if (b < f.size() && f[b] == f[a]) continue;
    double lo = ref[a], hi = ref[a];
    for (std::size_t k = a; k < b; ++k) { lo = std::min(lo, ref[k]); hi = std::max(hi, ref[k]); }
    worst = std::max(worst, hi - lo);
    a = b;
  }
  return worst;
}
}  // namespace

TEST(Reachable, ObjectiveMovesWithTheDesign) {
  const ReachOptions ro;
  std::vector<double> objective, slice, rows;
  for (int k = 0; k <= 50; ++k) {
    JointParams p = a2_params();
    p.radius = 0.08 + 0.04 * k / 50.0;
    const Joint j = make_p2p2(p).joint;
    const Evaluation ev = evaluate_exact(j);
    const ReachResult rr = reachable_rotation(j, ev, ro);
    ASSERT_TRUE(rr.tight) << p.radius << " " << rr.stopped_by;
    const double obj = std::max(ev.max_rotation, rr.rotation_upper());
    EXPECT_GE(obj, ev.max_rotation);
    EXPECT_LE(obj - rr.rotation(), ro.tol);
    objective.push_back(obj);
    slice.push_back(ev.max_rotation);
    const double row = 0.05 * kDeg;
    rows.push_back(std::ceil(obj / row) * row);
  }
  EXPECT_GT(slice.back() - slice.front(), 20.0 * ro.tol);  // the sweep does move the measure
  EXPECT_LE(widest_plateau(objective, slice), ro.tol);
  EXPECT_GT(widest_plateau(rows, slice), ro.tol);  // the check can fail
}

// The certified cover is a cover: every pose a fine grid flood fill reaches from the desired path
// lies in one of the boxes the upper bound's flood reached. A P2P2 with play (pins of 0.09 where
// the walls are placed for 0.1), over a window whose root columns put cells in y (left) beside
// cells sheared along channel 2 (right) at x = 1, not at the transition.
TEST(Reachable, TheCertifiedCoverHoldsAGridFloodFill) {
  Joint j = p2p2(76.0, 0.1, 1.2);
  for (Contact& c : j.contacts) c.shape = Circle(0.09);  // 0.01 of play at every contact
  EvalOptions eo;
  eo.window = Interval{-9.0, 11.0};  // root columns 2.5 wide: one from x = -1.5 to 1, the next from 1 to 3.5
  const Evaluation ev = evaluate_exact(j, eo);
  ReachOptions ro;
  const ReachResult rr = reachable_rotation(j, ev, ro);
  ASSERT_TRUE(rr.tight) << rr.stopped_by;
  ASSERT_FALSE(rr.component.empty());
  const double tol = 1e-10 * joint_scale(j);
  const Interval X{-0.7, 3.1}, Y{-0.04, 0.04}, P{-3.0 * kDeg, 3.0 * kDeg};
  int reached = 0, right_of_transition = 0, outside = 0;
  grid_flood_fill(j, X, Y, P, 41, tol, [&](const Pose& p) {
    ++reached;
    if (p.x > 1.5) ++right_of_transition;
    const bool covered = std::any_of(rr.component.begin(), rr.component.end(), [&](const PoseBox& k) {
      const double e = 1e-9;
      return k.x.lo - e <= p.x && p.x <= k.x.hi + e && k.y.lo - e <= p.y && p.y <= k.y.hi + e &&
             k.psi.lo - e <= p.psi && p.psi <= k.psi.hi + e;
    });
    if (!covered && ++outside <= 5) ADD_FAILURE() << "pose (" << p.x << ", " << p.y << ", " << p.psi / kDeg << " deg) is outside the cover";
  });
  EXPECT_EQ(outside, 0);
  EXPECT_GT(right_of_transition, 100) << "of " << reached;
}

// Issue 27: P1P1 on specs/default.json near its best design (a point synthesis rated, its radii
// and offsets in mm). At the default tolerance the bracket stayed at [2.7937, 45] deg after the
// default 200,000 work, where 1e-2 and 1e-4 deg gave tight brackets in 4 ms: a leak through a
// frontier cell finer than the tolerance, which was taken as feasible untested and so never cut.
// Synthesis rated a quarter of the designs on a line to its best design 45 deg this way.
TEST(Reachable, ALeakThroughACellFinerThanTheToleranceIsCut) {
  JointParams p;
  p.theta = 60.0 * kDeg;
  p.ch1 = 16.0;
  p.radii = {1.655859058146453, 1.6824825937550196, 1.0593897663162408};
  p.radius = 1.6824825937550196;
  p.offset = 1.0354704944558373;
  p.start_offset = 1.6137328905476762;
  const Joint j = make_p1p1(3, p).joint;
  const Evaluation ev = evaluate_exact(j);
  const ReachResult rr = reachable_rotation(j, ev);
  EXPECT_TRUE(rr.tight) << rr.stopped_by;
  EXPECT_FALSE(rr.may_escape);
  EXPECT_LE(rr.rotation_upper() - rr.rotation(), ReachOptions{}.tol) << rr.rotation() / kDeg << " to " << rr.rotation_upper() / kDeg;
  EXPECT_NEAR(rr.rotation() / kDeg, 2.79375, 1e-4);  // the slice measure's peak, which the bracket holds
}

// Issue 27: where the component truly passes the threshold and the lower bound cannot catch up,
// the cut is widened: a finite bracket, not the limit (P2P2 at 85 deg, ch1 2, ch2 1, r 0.05 read
// [2.1844, 45] deg after the default work). Certified brackets at any tolerance hold the truth,
// so the brackets at 1e-2, 1e-3 and 1e-4 deg must meet, and the default one must be finite.
TEST(Reachable, BracketsAtEveryToleranceMeetAndNoneStaysAtTheLimit) {
  JointParams p = a2_params();
  p.theta = 85.0 * kDeg;
  p.ch1 = 2.0;
  p.ch2 = 1.0;
  p.radius = 0.05;
  const Joint j = make_p2p2(p).joint;
  const Evaluation ev = evaluate_exact(j);
  double lo = 0.0, hi = kInf;
  for (double tol_deg : {1e-2, 1e-3, 1e-4}) {
    ReachOptions ro;
    ro.tol = tol_deg * kDeg;
    const ReachResult rr = reachable_rotation(j, ev, ro);
    EXPECT_FALSE(rr.escapes) << tol_deg;
    EXPECT_LT(rr.rotation_upper(), 3.0 * kDeg) << tol_deg << ": " << rr.stopped_by;
    lo = std::max(lo, rr.rotation());
    hi = std::min(hi, rr.rotation_upper());
  }
  EXPECT_LE(lo, hi) << "certified brackets that do not meet: " << lo / kDeg << " > " << hi / kDeg;
}
