// The cell supersets of the reachable search's upper bound (objectives/cell_superset), in y and
// sheared along channel 2 (eta = y - tan(theta) x): every feasible pose of a cell is in them, and
// along a straight sloped channel the sheared one stays as narrow as the channel's play allows.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "objectives/cell_superset.hpp"
#include "objectives/link_slice.hpp"
#include "objectives/reach_upper.hpp"
#include "objectives/touching.hpp"
#include "synth/joints/contact_shapes.hpp"
#include "synth/joints/p2p2.hpp"
#include "synth/joints/registry.hpp"
#include "detailed_profiles.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

namespace {
bool inside(const std::vector<Interval>& set, Interval s) {
  for (const Interval& a : set)
    if (a.lo <= s.lo + 1e-9 && s.hi <= a.hi + 1e-9) return true;
  return false;
}
// The measure of the set within `near` (the supersets reach past the plates, to infinity).
double width(const std::vector<Interval>& set, Interval near) {
  double w = 0.0;
  for (const Interval& a : set) w += std::max(0.0, std::min(a.hi, near.hi) - std::max(a.lo, near.lo));
  return w;
}
// The cell [x0, x1] x [p0, p1] sampled on a 9 x 9 grid of (x, psi): every interval of the exact
// slice lies in the cell's plain superset, and sheared in its sheared one. The intervals checked.
int poses_inside(const Joint& j, double x0, double x1, double p0, double p1) {
  const double t = std::tan(j.theta), tol = touching_tolerance(j);
  std::vector<Interval> sheared, plain, exact;
  cell_superset(j, x0, x1, p0, p1, tol, sheared, t);
  cell_superset(j, x0, x1, p0, p1, tol, plain, 0.0);
  int checked = 0;
  for (int a = 0; a <= 8; ++a)
    for (int b = 0; b <= 8; ++b) {
      const double x = x0 + (x1 - x0) * a / 8, psi = p0 + (p1 - p0) * b / 8;
      feasible_link_y(j, x, psi, SliceOptions{tol}, exact);
      for (const Interval& s : exact) {
        ++checked;
        EXPECT_TRUE(inside(plain, s)) << "x " << x << " psi " << psi;
        EXPECT_TRUE(inside(sheared, Interval{s.lo - t * x, s.hi - t * x})) << "x " << x << " psi " << psi;
      }
    }
  return checked;
}
}  // namespace

// Random cells right of the transition on four joints, each sampled on a 9 x 9 grid of (x, psi):
// the exact slice's every interval, sheared, lies in the cell's sheared superset (and unsheared in
// the plain one).
TEST(CellSuperset, EveryFeasiblePoseIsInsideShearedOrNot) {
  JointParams wide = a2_params();
  wide.ch2 = 1.4;
  JointParams p1 = a2_params();
  p1.theta = 60 * kDeg;
  const std::vector<Joint> joints = {make_p2p2(a2_params()).joint, make_p2p2(wide).joint,
                                     make_joint("P1P2", 2, p1).joint, make_joint("P1P1", 3, p1).joint};
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (const Joint& j : joints) {
    for (int n = 0; n < 40; ++n) {
      const double x0 = 3.0 * u(rng), x1 = x0 + 2.0 * u(rng) + 1e-3;
      const double p0 = (u(rng) - 0.5) * 10 * kDeg, p1c = p0 + 5 * kDeg * u(rng) + 1e-4;
      checked += poses_inside(j, x0, x1, p0, p1c);
    }
  }
  EXPECT_GT(checked, 1000);
}

// The same for contacts that are not circles: A.2's family with capsules, rounded triangles and a
// crescent, zero play and with play, over cells small enough for the shape's own rooms at the
// centre pose with its rounding less the cell's motion (most of them) and larger ones (the disks
// inside the shape). Checked: with the motion m halved the test fails.
TEST(CellSuperset, EveryFeasiblePoseIsInsideForShapedContacts) {
  std::vector<Joint> joints;
  for (const char* shape : {"capsule:length=0.08", "triangle:size=0.06,angle=20", "crescent:size=0.1"})
    for (double play : {0.0, 0.01}) {
      JointParams p = a2_params();
      p.theta = 60 * kDeg;
      p.clearance = play;
      joints.push_back(make_shaped_joint("P2P2", 1, p, {shape}, FieldStyle::cli).joint);
    }
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (const Joint& j : joints) {
    for (int n = 0; n < 60; ++n) {
      const double big = n % 4 == 0 ? 10.0 : 1.0;  // one cell in four large
      const double x0 = -0.4 + 0.8 * u(rng), x1 = x0 + 0.02 * big * u(rng) + 1e-4;
      const double p0 = (u(rng) - 0.5) * 4 * kDeg, p1c = p0 + 0.4 * big * kDeg * u(rng) + 1e-5;
      checked += poses_inside(j, x0, x1, p0, p1c);
    }
  }
  EXPECT_GT(checked, 5000);
}

// Along A.2's second channel (zero play) a cell 4 long and 0.1 deg high: within a joint's size of
// the desired path, the sheared superset is as wide as the contacts' swing over 0.1 deg allows (each contact's offset moves by at most
// |a| sqrt(1 + t^2) 0.1 deg in eta), the plain one at least t (x1 - x0) wide. Dropping the shear
// at either end of a run (always_blocked) leaves the sheared one as wide as the plain one.
TEST(CellSuperset, ShearedAlongTheChannelStaysNarrow) {
  const Joint j = make_p2p2(a2_params()).joint;
  const double t = std::tan(j.theta), tol = touching_tolerance(j);
  std::vector<Interval> sheared, plain;
  cell_superset(j, 2.0, 6.0, 0.0, 0.1 * kDeg, tol, sheared, t);
  cell_superset(j, 2.0, 6.0, 0.0, 0.1 * kDeg, tol, plain, 0.0);
  double arm = 0.0;
  for (const Contact& c : j.contacts) arm = std::max(arm, norm(c.center));
  ASSERT_FALSE(sheared.empty());
  const double s = joint_scale(j);
  EXPECT_LT(width(sheared, {-s, s}), 2.0 * arm * std::sqrt(1 + t * t) * 0.1 * kDeg);
  EXPECT_GT(width(plain, {2.0 * t - s, 6.0 * t + s}), t * 4.0);
}

// Two touching cells meet at x = 1: one in y (holding y in [3.9, 4.1]), one sheared by t = 4
// (holding eta = y - 4 x in [-0.1, 0.1]). The pose (1, 4) is in both: they meet, though the
// intervals as they stand do not. Same shear: compared as they stand.
TEST(CellSuperset, ShearedNeighboursAreComparedInY) {
  EXPECT_TRUE(reach::sheared_intervals_meet(0.0, {3.9, 4.1}, 4.0, {-0.1, 0.1}, 1.0, 1.0));
  EXPECT_TRUE(reach::sheared_intervals_meet(4.0, {-0.1, 0.1}, 0.0, {3.9, 4.1}, 1.0, 1.0));
  EXPECT_FALSE(reach::sheared_intervals_meet(0.0, {3.9, 4.1}, 4.0, {0.2, 0.3}, 1.0, 1.0));
  // over a common edge from x = 1 to 1.1 the sheared one spans y in [3.9, 4.5]
  EXPECT_TRUE(reach::sheared_intervals_meet(0.0, {4.4, 4.6}, 4.0, {-0.1, 0.1}, 1.0, 1.1));
  EXPECT_TRUE(reach::sheared_intervals_meet(4.0, {-0.1, 0.1}, 4.0, {0.05, 0.2}, 1.0, 1.1));
  EXPECT_FALSE(reach::sheared_intervals_meet(4.0, {-0.1, 0.1}, 4.0, {0.15, 0.2}, 1.0, 1.1));
}

// A parent in y over x in [1, 1.1] with y in [3.9, 4.1]: its child sheared by 4 takes eta in
// [3.9 - 4.4, 4.1 - 4] (y = 3.9 at x = 1.1 and y = 4.1 at x = 1 are both in the parent).
TEST(CellSuperset, AChildShearedWhereItsParentIsNotTakesItsSupersetInEta) {
  const Interval e = reach::reshear({3.9, 4.1}, 0.0, 4.0, 1.0, 1.1);
  EXPECT_NEAR(e.lo, -0.5, 1e-12);
  EXPECT_NEAR(e.hi, 0.1, 1e-12);
  const Interval same = reach::reshear({3.9, 4.1}, 4.0, 4.0, 1.0, 1.1);
  EXPECT_EQ(same.lo, 3.9);
  EXPECT_EQ(same.hi, 4.1);
}

// Walls with arcs (the annular sector's part blocked on every line, in closed form, objectives/
// cell_superset.cpp): A.2's plates with every corner near the joint filleted by one arc, with its
// pins and with pins at 0.09, and the same with the fillets' radius 0.3 (arcs wider than a pin), over
// random cells on both sides of the transition.
TEST(CellSuperset, EveryFeasiblePoseIsInsideWithArcs) {
  std::vector<Joint> joints = {filleted_a2_arcs(0.05), filleted_a2_arcs(0.05), filleted_a2_arcs(0.3)};
  for (Contact& c : joints[1].contacts) c.shape = Circle{0.09};
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (const Joint& j : joints) {
    ASSERT_TRUE(any_arcs(j.walls));
    for (int n = 0; n < 60; ++n) {
      const double x0 = -1.5 + 3.0 * u(rng), x1 = x0 + std::pow(10.0, -3.0 + 2.5 * u(rng));
      const double p0 = (u(rng) - 0.5) * 8 * kDeg, p1c = p0 + 4 * kDeg * u(rng) + 1e-4;
      checked += poses_inside(j, x0, x1, p0, p1c);
    }
  }
  EXPECT_GT(checked, 3000);
}

// Random arcs where the pins run: thin walls that are one arc each (ends free, so the wedge bounds
// what the sector blocks) and a plate drawn as a disk of two half circles, over random cells.
// Checked: without the stationary point of the inner circle's end, or without the wedge, it fails
// (a tangent fillet hides both: its edges block what the wedge leaves out).
TEST(CellSuperset, EveryFeasiblePoseIsInsideAmongRandomArcs) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Joint j;
    j.theta = (20 + 50 * u(rng)) * kDeg;
    j.contacts = {{"a", {-0.5, 0.0}, 0.1 + 0.2 * u(rng)}, {"b", {0.5, 0.0}, 0.05 + 0.2 * u(rng)}};
    for (int k = 0; k < 5; ++k) {
      const Vec2 a{-2.0 + 4.0 * u(rng), -1.0 + 2.0 * u(rng)}, b{a.x - 0.8 + 1.6 * u(rng), a.y - 0.8 + 1.6 * u(rng)};
      j.walls.push_back(Wall{{a, b}, false, {(u(rng) < 0.5 ? -1.0 : 1.0) * (0.1 + 0.9 * u(rng))}});
    }
    const Vec2 c{-1.5 + 3.0 * u(rng), -1.2 + 2.4 * u(rng)};
    const double r = 0.1 + 0.3 * u(rng);
    j.walls.push_back(Wall{{{c.x + r, c.y}, {c.x - r, c.y}}, true, {1.0, 1.0}});
    for (int n = 0; n < 40; ++n) {
      const double x0 = -1.5 + 3.0 * u(rng), x1 = x0 + std::pow(10.0, -2.5 + 2.5 * u(rng));
      const double p0 = (u(rng) - 0.5) * 40 * kDeg, p1c = p0 + 10 * kDeg * u(rng) + 1e-4;
      checked += poses_inside(j, x0, x1, p0, p1c);
    }
  }
  EXPECT_GT(checked, 3000);
}
