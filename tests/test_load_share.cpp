// How a load the contacts hold in more ways than one is shared (objectives/equilibrium.hpp,
// docs/model.md section 7, "Sharing a load"): as equally stiff springs would share it, the least
// sum of squared forces, so that the share moves continuously with the geometry; and a circle in
// a corner presses on both walls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "objectives/equilibrium.hpp"
#include "synth/joints/registry.hpp"
#include "synth/search/load_relative_radii.hpp"
#include "synth/spec_file/read_spec.hpp"
#include "tests/worlds.hpp"

using namespace vj;

// Three pins of radius r on a floor at x = -a, 0, a, pressed down by F with a moment M about the
// reference point (the middle pin's center). The vertical balance and the moment's leave one
// unknown free: statics cannot say. Equally stiff springs minimize l1^2 + l2^2 + l3^2, which gives
// the bolt group's rule, F/3 each plus -M x_i / sum x_j^2 (M / 2a at the ends); once that would
// pull on an end pin, the pin lets go and the other two are determined: M / a and F - M / a.
// NNLS (what main reported) gives a vertex instead, (F/2, 0, F/2) at M = 0.
TEST(LoadShare, ThreePinsOnAFloorShareAsEquallyStiffSprings) {
  const double h = 1.0, r = 0.2, a = 0.4, F = 90.0;
  Joint j = test::slot(h);
  j.contacts = {{"left", {-a, -h + r}, r}, {"middle", {0.0, -h + r}, r}, {"right", {a, -h + r}, r}};
  const Pose q{-0.5, 0.0, 0.0};
  struct Case { double M, left, middle, right; };
  // The code's moment is counter-clockwise: the floor's reactions then balance it with
  // sum l_i x_i = -M (docs/model.md section 7), so a positive M loads the left pin.
  const double M1 = 0.5 * (2.0 * a * F / 3.0), M2 = 0.8 * a * F;
  for (const Case& c : {Case{0.0, F / 3, F / 3, F / 3}, Case{M1, F / 3 + M1 / (2 * a), F / 3, F / 3 - M1 / (2 * a)},
                        Case{M2, M2 / a, F - M2 / a, 0.0}}) {
    const EquilibriumResult e = solve_equilibrium(j, q, {0.0, -F}, c.M, {0.0, -h + r}, 1e-9);
    ASSERT_TRUE(e.carried) << c.M;
    EXPECT_TRUE(e.indeterminate);
    EXPECT_EQ(e.active, 3);
    EXPECT_NEAR(e.force[0], c.left, 1e-9) << c.M;
    EXPECT_NEAR(e.force[1], c.middle, 1e-9) << c.M;
    EXPECT_NEAR(e.force[2], c.right, 1e-9) << c.M;
    EXPECT_NEAR(e.actuator, 0.0, 1e-9);
  }
}

// A circle wedged in a concave corner (a floor, and a wall rising at 60 degrees from it) touches
// both, whichever is nearer by a rounding error; a foot two edges share (a convex vertex) is one
// touch. Main took only the nearest wall, so a pin at channel 2's corner pressed on channel 1's
// floor or on channel 2's wall as the last bit of its position fell.
TEST(LoadShare, ACircleInACornerTouchesBothWalls) {
  const double r = 0.3, c60 = 0.5, s60 = std::sqrt(3.0) / 2.0;
  Joint j;
  j.theta = kPi / 3;
  j.walls = {Wall{{{-5.0, -5.0}, {-5.0, 0.0}, {0.0, 0.0}, {5.0 * c60, 5.0 * s60}, {5.0, 5.0 * s60}, {5.0, -5.0}}, true}};
  const Vec2 center = (r / s60) * Vec2{-0.5, s60};  // on the bisector, r from both walls
  const Vec2 floor_n{0.0, 1.0}, wall_n{-s60, c60};
  for (double nudge : {0.0, 1e-13, -1e-13}) {
    j.contacts = {{"wedged", center + Vec2{nudge, 0.0}, r}};
    const std::vector<TouchingContact> t = touching_contacts(j, Pose{0.0, 0.0, 0.0}, 1e-9);
    ASSERT_EQ(t.size(), 2u) << nudge;
    const bool floor_first = std::fabs(t[0].normal.y - 1.0) < 1e-9;
    EXPECT_NEAR(dot(t[floor_first ? 0 : 1].normal, floor_n), 1.0, 1e-9);
    EXPECT_NEAR(dot(t[floor_first ? 1 : 0].normal, wall_n), 1.0, 1e-9);
  }
  // On a convex vertex (the circle above the plate's corner (-5, 0), left of it): one touch.
  j.contacts = {{"on the vertex", Vec2{-5.0, 0.0} + r * Vec2{-std::sqrt(0.5), std::sqrt(0.5)}, r}};
  EXPECT_EQ(touching_contacts(j, Pose{0.0, 0.0, 0.0}, 1e-9).size(), 1u);
}

// A P2P2 of specs/default.json at which main's loads jumped: with c1's radius 0.9513 mm the push
// across, at the transition, fell on c1 and c4 (86 and 314 N); at 0.9512 and 0.9514 on c1 and c3
// (271 and 258 N): NNLS's vertex flipped between the two, and synthesis found such knife edges
// as its best designs (docs/synthesis.md, "The seed table"). The elastic share moves by less than
// a newton between them.
TEST(LoadShare, ADesignsLoadsMoveContinuouslyWithItsRadii) {
  const Spec spec = read_spec_file(VJ_SPECS "/default.json");
  const JointFamily& family = joint_family("P2P2", "type");
  const std::vector<DesignVariable> vars = family.design(spec);
  auto peaks = [&](double r1) {
    const std::vector<double> x{16.0, 18.2652, r1, 1.5719, 0.5, 2.5};
    std::vector<double> f;
    for (const ContactLoad& c : loads_as_made(spec, family, family.params(spec, vars, x)).contacts) f.push_back(c.peak_force);
    return f;
  };
  const std::vector<double> mid = peaks(0.9513);
  for (double r1 : {0.9512, 0.9514}) {
    const std::vector<double> f = peaks(r1);
    ASSERT_EQ(f.size(), mid.size());
    for (std::size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(f[i], mid[i], 1.0) << "c" << i + 1 << " at r1 " << r1;
  }
}
