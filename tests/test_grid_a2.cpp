// The grid method at the thesis program's own settings (Appendix A.2: 300 x 300 x 200 poses,
// x from -.1 by .001, y from 0 by .2/300, psi from -3 deg by .03 deg) reproduces its printed
// t_error_max, run under Octave (the project's reference notes of the thesis program's output), to within one psi step.
#include <gtest/gtest.h>

#include "objectives/grid_method.hpp"
#include "synth/joints/p2p2.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

namespace {
double a2_grid_deg(double theta_deg, double r) {
  JointParams p = a2_params();
  p.theta = theta_deg * kDeg;
  p.radius = r;
  GridOptions g;  // defaults are A.2's
  return evaluate_grid(make_p2p2(p).joint, g).max_rotation / kDeg;
}
}  // namespace

TEST(GridMethodA2, Angle76Radius010) { EXPECT_NEAR(a2_grid_deg(76.0, 0.10), 2.67, 0.03); }
TEST(GridMethodA2, Angle60Radius010) { EXPECT_NEAR(a2_grid_deg(60.0, 0.10), 1.68, 0.03); }
TEST(GridMethodA2, Angle75Radius005) { EXPECT_NEAR(a2_grid_deg(75.0, 0.05), 1.23, 0.03); }
