// The touching tolerance and play (issue 10, item 7): the tolerance acts as play of its size, the
// answer at a jump of psi_max(x) is its zero-play limit, and a neck closed by less than a little
// play is flagged as degenerate with both values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "objectives/evaluate.hpp"
#include "objectives/play_probe.hpp"
#include "objectives/touching.hpp"
#include "synth/io/eval_settings.hpp"
#include "synth/joints/p2p2.hpp"
#include "synth/joints/registry.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

namespace {

// Two contacts L (-1, 0) and R (1, 0) of radius r under a top plate y >= t2. L sits on a ledge
// (top face y = t1) that ends at X = Xe; R on a ledge from X = 0.5 on; past the ledge's end the
// floor is at y = -h. At x = 0, turning by psi > 0 lowers L and raises R: the slice's y-interval
// is [Ymin(X_L) + sin psi, t2 - r - sin psi], X_L = -cos(psi), of width W(psi) = t2 + f(psi).
// L moving right leaves the ledge (Ymin drops from t1 + r to -h + r round the corner), so W has a
// minimum: a neck, closed by c = -(t2 + min f). Closed, the component ends at W's first zero;
// open, it ends where L on the floor and R under the top meet: sin psi = (t2 + h - 2 r) / 2.
// Turning the other way, the ledges close it at sin psi = (t2 - t1 - 2 r) / 2, sooner. Away from
// x = 0 (the window is [-0.01, 0]) L reaches the corner later and the neck is more closed.
struct NeckWorld {
  double r = 0.1, h = 0.3, t1 = -0.15, xe = -std::cos(5 * kDeg), t2 = 0.0;
  double ymin(double X) const {
    if (X <= xe) return t1 + r;
    if (X < xe + r) return t1 + std::sqrt(r * r - (X - xe) * (X - xe));
    return -h + r;
  }
  double f(double psi) const { return -r - 2.0 * std::sin(psi) - ymin(-std::cos(psi)); }
  double psi_neck = 0.0;  // where W is least (set by min_f)
  // min f over the corner, by a scan and golden-section search (f is smooth there).
  double min_f() {
    double lo = 5 * kDeg, hi = 27 * kDeg, best = lo;
    const int n = 20000;
    for (int k = 0; k <= n; ++k) {
      const double p = lo + (hi - lo) * k / n;
      if (f(p) < f(best)) best = p;
    }
    double a = best - (hi - lo) / n, b = best + (hi - lo) / n;
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int i = 0; i < 200; ++i) {
      const double c = b - g * (b - a), d = a + g * (b - a);
      (f(c) < f(d) ? b : a) = (f(c) < f(d) ? d : c);
    }
    psi_neck = 0.5 * (a + b);
    return f(psi_neck);
  }
  // The first zero of W = t2 + f with the neck closed: W falls from W(0) > 0 to W(psi_neck) < 0
  // (f' = -2 cos psi - d Ymin / d psi, and Ymin only starts to fall at the corner), bisection.
  double near_side() const {
    double a = 0.0, b = psi_neck;
    for (int i = 0; i < 200; ++i) (t2 + f(0.5 * (a + b)) < 0.0 ? b : a) = 0.5 * (a + b);
    return 0.5 * (a + b);
  }
  double far_side(double play) const { return std::asin((t2 + h - 2.0 * (r - play)) / 2.0); }
  // The neck closed by `closed` times the joint's size (negative: open by as much).
  Joint joint(double closed) {
    const double scale = 1.0 + r;
    t2 = -min_f() - closed * scale;
    const double L = 20.0;
    Joint j;
    j.theta = 1.0;
    j.walls = {Wall{{{-L, t2}, {L, t2}, {L, t2 + 5}, {-L, t2 + 5}}, true},
               Wall{{{-L, -h - 5}, {L, -h - 5}, {L, -h}, {-L, -h}}, true},
               Wall{{{-L, -h - 1}, {xe, -h - 1}, {xe, t1}, {-L, t1}}, true},
               Wall{{{0.5, -h - 1}, {L, -h - 1}, {L, t1}, {0.5, t1}}, true}};
    j.contacts = {{"L", {-1.0, 0.0}, r}, {"R", {1.0, 0.0}, r}};
    j.window = Interval{-0.01, 0.0};
    return j;
  }
};

EvalRun run_default(const Joint& j) {
  EvalSettings s;
  s.reachable = false;  // the probe is of the slice measure
  return run_evaluation(j, s, FieldStyle::cli);
}

}  // namespace

// "distance >= r - tol" is the condition for a contact of radius r - tol: the same answer.
TEST(Play, TheTouchingToleranceActsAsPlay) {
  NeckWorld w;
  const Joint j = w.joint(-1e-6);
  EvalOptions loose;
  loose.tol_rel = 1e-6;
  Joint shrunk = j;
  for (Contact& c : shrunk.contacts) c.shape = Circle(w.r - 1e-6 * joint_scale(j));
  const double a = evaluate_exact(j, loose).max_rotation, b = evaluate_exact(shrunk).max_rotation;
  EXPECT_NEAR(a, b, 1e-9);
  EXPECT_NEAR(a, w.far_side(1e-6 * joint_scale(j)), 1e-9);
}

// Closed by 1e-11 of the joint's size: closed at zero play (the near side, from W's first zero),
// open with 1e-9 of play (the far side, in closed form). Degenerate, with both values.
TEST(Play, ANeckClosedByLessThanTheProbesPlayIsFlagged) {
  NeckWorld w;
  const Joint j = w.joint(1e-11);
  const EvalRun run = run_default(j);
  ASSERT_FALSE(run.slice.blocked);
  EXPECT_NEAR(run.slice.max_rotation, w.near_side(), 1e-6);
  ASSERT_TRUE(run.play_probe.checked);
  EXPECT_NEAR(run.play_probe.max_rotation, w.far_side(run.play_probe.play), 1e-7);
  EXPECT_TRUE(run.play_probe.degenerate);
  EXPECT_NE(run.play_probe.why.find("25.9686 deg"), std::string::npos) << run.play_probe.why;
  EXPECT_NE(run.play_probe.why.find("28.3404 deg"), std::string::npos) << run.play_probe.why;
}

// Closed by more than the probe's play, or open: the same answer either way, not degenerate.
TEST(Play, ANeckClosedOrOpenBeyondTheProbeIsNotFlagged) {
  NeckWorld w;
  const Joint closed = w.joint(1e-7);
  const EvalRun a = run_default(closed);
  EXPECT_NEAR(a.slice.max_rotation, w.near_side(), 1e-6);
  EXPECT_NEAR(a.play_probe.max_rotation, a.slice.max_rotation, 1e-5);
  EXPECT_FALSE(a.play_probe.degenerate);
  const Joint open = w.joint(-1e-7);
  const EvalRun b = run_default(open);
  EXPECT_NEAR(b.slice.max_rotation, w.far_side(0.0), 1e-7);
  EXPECT_FALSE(b.play_probe.degenerate);
}

// P1P2 variation 2 at 75 deg: psi_max(x) jumps where a P1 pair hands over at a wall's end, and
// the value there grows like k sqrt(tol) (a contact leaving a corner). Each factor 100 of tol
// divides the excess by 10, the evaluation at the default tolerance is within 2e-4 deg of the
// limit (here bounded by the value at 1e-15 and that minus the sqrt law's tail), and the probe
// sees continuous growth, not a degeneracy.
TEST(Play, TheValueAtAJumpIsItsZeroPlayLimit) {
  JointParams p;
  p.theta = 75 * kDeg;
  p.radius = 0.1;
  const Joint j = make_joint("P1P2", 2, p).joint;
  auto at = [&](double tol) {
    EvalOptions o;
    o.tol_rel = tol;
    return evaluate_exact(j, o).max_rotation;
  };
  const double v10 = at(1e-10), v12 = at(1e-12), v14 = at(1e-14), v15 = at(1e-15), v13 = at(kTouchingTolRel);
  EXPECT_GT(v10, v12);
  EXPECT_GT(v12, v14);
  EXPECT_NEAR((v10 - v12) / (v12 - v14), 10.0, 1.5);  // the sqrt law
  // Monotone in play, and under the sqrt law the limit is v15 - (v14 - v15) / (sqrt(10) - 1) or above.
  const double limit_lo = v15 - (v14 - v15) / (std::sqrt(10.0) - 1.0) - 1e-9;
  EXPECT_LE(v15, v13);
  EXPECT_LT(v13 - limit_lo, 2e-4 * kDeg) << v13 / kDeg << " vs " << limit_lo / kDeg;
  const EvalRun run = run_default(j);
  EXPECT_GT(run.play_probe.difference, 0.0);
  EXPECT_FALSE(run.play_probe.degenerate) << run.play_probe.why;
}

// The rule itself: blocked on one side only, or the limit on one side only, is degenerate.
TEST(Play, BlockedOrFreeOnOneSideOnlyIsDegenerate) {
  Evaluation zero, with;
  zero.blocked = true;
  EXPECT_TRUE(compare_with_play(zero, with, 1e-9, 1e-9).degenerate);
  zero.blocked = false;
  with.rotation_unbounded = true;
  with.max_rotation = zero.max_rotation = 0.1;
  EXPECT_TRUE(compare_with_play(zero, with, 1e-9, 1e-9).degenerate);
  with.rotation_unbounded = false;
  EXPECT_FALSE(compare_with_play(zero, with, 1e-9, 1e-9).degenerate);
  with.max_rotation = 0.1 + 1.01 * kSqrtLawCoefficient * std::sqrt(1e-9);
  EXPECT_TRUE(compare_with_play(zero, with, 1e-9, 1e-9).degenerate);
}

// The probe's columns go on from the zero-play columns' ends (EvalOptions::warm_start), its peak
// from the zero-play refined peak where its best sample is the zero-play one's: the same decision
// as columns started from psi = 0, for fewer slices, and never below the zero-play answer (play
// only widens each slice); on the neck world (where the warm column must step through the neck
// the play opens) and three library joints. The warm columns are the zero-play profile's own x.
TEST(Play, TheProbeGoesOnFromTheZeroPlayColumnsEnds) {
  NeckWorld w;
  JointParams p = a2_params();
  p.theta = 60 * kDeg;
  const std::vector<Joint> joints = {w.joint(1e-11), make_p2p2(a2_params()).joint, make_joint("P1P1", 3, p).joint,
                                     make_joint("P1P2", 2, p).joint};
  for (const Joint& j : joints) {
    const EvalOptions zero_opt;
    const Evaluation zero = evaluate_exact(j, zero_opt);
    ASSERT_FALSE(zero.blocked);
    ASSERT_FALSE(zero.column_ends.empty());
    for (std::size_t k = 0; k + 1 < zero.column_ends.size(); ++k) EXPECT_LT(zero.column_ends[k].x, zero.column_ends[k + 1].x);
    const EvalOptions cold = play_probe_options(zero_opt, kDefaultPlayProbeRel, &zero);
    EvalOptions warm = cold;
    warm.warm_start = &zero;
    const Evaluation a = evaluate_exact(j, cold), b = evaluate_exact(j, warm);
    const double threshold = kSqrtLawCoefficient * std::sqrt(kDefaultPlayProbeRel);
    // The cold probe refines its own peak to its own accuracy (a thousandth of the threshold, in
    // psi and in the branches' crossing): the warm one is at least as high, less that accuracy.
    EXPECT_GE(b.max_rotation, a.max_rotation - 1e-3 * threshold);
    // Each warm column starts where the zero-play one ended, the peak's included: at least as high.
    EXPECT_GE(b.max_rotation, zero.max_rotation);
    for (const ColumnEnd& e : b.column_ends)
      if (const auto it = std::find_if(zero.column_ends.begin(), zero.column_ends.end(), [&](const ColumnEnd& z) { return z.x == e.x; });
          it != zero.column_ends.end()) {
        EXPECT_GE(e.psi_plus, it->psi_plus);
        EXPECT_LE(e.psi_minus, it->psi_minus);
      }
    EXPECT_EQ(compare_with_play(zero, a, kDefaultPlayProbeRel, 0.0).degenerate, compare_with_play(zero, b, kDefaultPlayProbeRel, 0.0).degenerate);
    EXPECT_LT(b.work, a.work);
  }
}
