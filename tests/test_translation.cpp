// The maximum undesired translation is refined in x like the rotation (issue 10, item 6): a narrow
// peak between the x samples is no longer missed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "geometry/angles.hpp"
#include "objectives/evaluate.hpp"
#include "objectives/link_slice.hpp"
#include "objectives/rotation_extent.hpp"
#include "objectives/touching.hpp"
#include "synth/joints/registry.hpp"

using namespace vj;

// P1P1 variation 3 at 60 deg (r = 0.1): 60 samples read 0.018625, 8% below the 0.020285 that
// 5,000 samples find (itself low: the peak is a kink between samples). Refined from the default
// samples it is above the dense samples, and refining from the dense samples instead lands within
// 1e-5 (relative) of it.
TEST(Translation, ANarrowPeakBetweenSamplesIsFound) {
  JointParams p;
  p.theta = 60.0 * kDegToRad;
  p.radius = 0.1;
  const Joint j = make_joint("P1P1", 3, p).joint;
  EvalOptions dense;
  dense.samples = 5000;
  dense.refine_peak = false;
  const double reference = evaluate_exact(j, dense).max_translation;
  EvalOptions coarse;
  coarse.refine_peak = false;
  EXPECT_LT(evaluate_exact(j, coarse).max_translation, 0.95 * reference);  // what the samples alone give
  const double refined = evaluate_exact(j, EvalOptions{}).max_translation;
  EXPECT_GE(refined, reference);
  dense.refine_peak = true;
  EXPECT_NEAR(evaluate_exact(j, dense).max_translation, refined, 1e-5 * refined);
}

namespace {
// An independent reference for the column at x: the slice's intervals at psi steps of dpsi, each
// kept while it overlaps one kept at the step before (no certificate: with fine steps it follows
// the component), and the largest |y - y_d| among them.
double tracked_translation(const Joint& j, double x, double dpsi, double limit) {
  const SliceOptions so{touching_tolerance(j)};
  const double yd = desired_y(j, x);
  double best = 0.0;
  for (int dir : {+1, -1}) {
    std::vector<Interval> kept = desired_intervals(j, x, so), all, next;
    for (const Interval& s : kept) best = std::max({best, s.hi - yd, yd - s.lo});
    for (double t = dpsi; t <= limit; t += dpsi) {
      feasible_link_y(j, x, dir * t, so, all);
      next.clear();
      for (const Interval& n : all)
        for (const Interval& s : kept)
          if (!intersect(n, s).empty()) {
            next.push_back(n);
            break;
          }
      if (next.empty()) break;
      kept.swap(next);
      for (const Interval& s : kept) best = std::max({best, s.hi - yd, yd - s.lo});
    }
  }
  return best;
}
}  // namespace

// Between psi steps (issue 10, item 6): P1P1 variation 3 at x = 0, where the component's highest y
// lies between two certified steps (psi = -0.936 deg at 45 deg; -2.986 deg at 35 deg, r = 0.16).
// Without the refinement (EvalOptions::refine_translation off, steps of up to 0.05 rad) the
// evaluation reads 0.020073 and 0.036304 (at another x: at x = 0 the steps read 0.029384); the reference at 2e-6 rad steps reads 0.0219077 and
// 0.0375286 (it climbs as its steps shrink, from below: 0.037515 at 1e-4, 0.0375269 at 1e-5).
// The evaluation lands within 1e-6 of the joint's size of it, at the transition.
TEST(Translation, APeakBetweenPsiStepsIsFound) {
  for (const auto& [deg, r] : {std::pair{45.0, 0.1}, std::pair{35.0, 0.16}}) {
    JointParams p;
    p.theta = deg * kDegToRad;
    p.radius = r;
    const Joint j = make_joint("P1P1", 3, p).joint;
    const double reference = tracked_translation(j, 0.0, 2e-6, kDefaultPsiLimit);
    const Evaluation ev = evaluate_exact(j);
    EXPECT_NEAR(ev.max_translation, reference, 1e-6 * joint_scale(j)) << deg;
    EXPECT_NEAR(ev.argmax_translation_x, 0.0, 1e-9) << deg;
    EvalOptions steps_only;
    steps_only.refine_translation = false;
    const double steps = evaluate_exact(j, steps_only).max_translation;
    std::printf("P1P1 v3 at %g deg: steps %.7f, refined %.7f, reference %.7f\n", deg, steps, ev.max_translation, reference);
    EXPECT_LT(steps, reference - 1e-5 * joint_scale(j)) << deg;
  }
}
