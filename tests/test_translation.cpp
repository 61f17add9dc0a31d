// The maximum undesired translation is refined in x like the rotation (issue 10, item 6): a narrow
// peak between the x samples is no longer missed.
#include <gtest/gtest.h>

#include "geometry/angles.hpp"
#include "objectives/evaluate.hpp"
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
