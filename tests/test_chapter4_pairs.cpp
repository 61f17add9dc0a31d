// Thesis chapter 4 (figures 4.2, 4.4): P1 and P2 pairs translate along x at psi = 0, and no
// engaged pose is feasible at +-10 degrees.
#include <gtest/gtest.h>

#include "objectives/link_slice.hpp"
#include "objectives/rotation_extent.hpp"
#include "synth/joints/pairs.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

namespace {
void expect_pair_behaviour(const GeometryFile& g) {
  const Joint& j = g.joint;
  SliceOptions opt;
  opt.tol = 1e-9;
  std::vector<Interval> ys;
  const Interval w = *j.window;
  for (int k = 0; k <= 20; ++k) {
    const double x = w.lo + k * w.width() / 20;
    EXPECT_FALSE(desired_intervals(j, x, opt).empty()) << "x=" << x << ": y = 0 at psi = 0 must be feasible";
    // Engaged: the contacts on their sides of the rectangle, i.e. y within half its height of
    // the path (the only other feasible poses have the whole link beside the rectangle).
    for (double deg : {-10.0, 10.0}) {
      feasible_link_y(j, x, deg * kDeg, opt, ys);
      for (const Interval& s : ys)
        EXPECT_TRUE(s.hi < -0.725 || s.lo > 0.725) << "x=" << x << " psi=" << deg << " deg: engaged pose feasible";
    }
    // And the component of the desired pose does not reach 10 degrees either way.
    ExtentOptions eo;
    eo.psi_limit = 10 * kDeg;
    eo.slice = opt;
    for (int dir : {-1, 1})
      EXPECT_FALSE(rotation_extent(j, x, desired_intervals(j, x, opt), dir, eo).reached_limit) << "x=" << x;
  }
}
}  // namespace

TEST(Chapter4, P1PairTranslatesAndDoesNotRotate) { expect_pair_behaviour(make_p1_pair()); }
TEST(Chapter4, P2PairTranslatesAndDoesNotRotate) { expect_pair_behaviour(make_p2_pair()); }

TEST(Chapter4, P1PairWithoutOneContactCanRotate) {
  GeometryFile g = make_p1_pair();
  g.joint.contacts.pop_back();  // Slaboch: fewer contacts than the minimum fail (section 4.4)
  SliceOptions opt;
  std::vector<Interval> ys;
  feasible_link_y(g.joint, -0.3, 10 * kDeg, opt, ys);
  EXPECT_FALSE(ys.empty());
}
