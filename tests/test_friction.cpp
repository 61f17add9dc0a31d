// Driving against Coulomb friction (objectives/friction.hpp; issue 23), checked against the two
// closed forms the issue names: a link pressed on one wall by a load F needs mu F to move either
// way; the sticky drawer (two contacts on opposite walls L apart along the motion, pushed at
// lateral offset e) jams exactly when e >= L / (2 mu), so its critical friction is L / (2 e).
#include <gtest/gtest.h>

#include <cmath>

#include "objectives/friction.hpp"
#include "worlds.hpp"

using namespace vj;

namespace {

constexpr double kH = 0.5, kR = 0.1;

// Two pins of radius r on a floor at y = -h, d apart.
Joint on_floor(double d) {
  Joint j;
  j.theta = 60.0 * kDegToRad;
  j.walls = {Wall{{{-40.0, -kH - 10.0}, {40.0, -kH - 10.0}, {40.0, -kH}, {-40.0, -kH}}, true}};
  j.contacts = {{"a", {-0.5 * d, -kH + kR}, kR}, {"b", {0.5 * d, -kH + kR}, kR}};
  j.window = Interval{-1.0, 0.0};
  return j;
}

// The drawer: a slot |y| <= h, pin A on the top wall at x = -L/2, pin B on the bottom at x = +L/2.
Joint drawer(double L) {
  Joint j = test::slot(kH);
  j.contacts = {{"A", {-0.5 * L, kH - kR}, kR}, {"B", {0.5 * L, -kH + kR}, kR}};
  return j;
}

}  // namespace

TEST(Friction, ALinkPressedOnOneWallNeedsMuTimesTheLoad) {
  for (double mu : {0.0, 0.1, 0.35}) {
    DriveOptions o;
    o.mu = mu;
    const double F = 40.0;
    const DrivePose d = drive_at(on_floor(1.0), -0.5, {0.0, -F}, 0.0, {0.0, 0.0}, o);
    EXPECT_EQ(d.touching, 2);
    ASSERT_TRUE(d.moves_forward && d.moves_backward) << mu;
    EXPECT_NEAR(d.forward, mu * F, 1e-9) << mu;
    EXPECT_NEAR(d.backward, mu * F, 1e-9) << mu;
    EXPECT_NEAR(d.contact_forces_forward[0] + d.contact_forces_forward[1], F, 1e-9) << mu;
    EXPECT_FALSE(d.jams_forward || d.jams_backward);
  }
}

TEST(Friction, TheStickyDrawerJamsExactlyAtLOverTwoMu) {
  const double L = 1.0;
  for (double mu : {0.2, 0.3, 0.5}) {
    const double e = L / (2.0 * mu);
    DriveOptions o;
    o.mu = mu;
    o.actuator_at = {0.0, e * (1.0 - 1e-6)};
    EXPECT_FALSE(drive_at(drawer(L), -0.5, {0.0, 0.0}, 0.0, {0.0, 0.0}, o).jams_forward) << mu;
    o.actuator_at = {0.0, e * (1.0 + 1e-6)};
    const DrivePose stuck = drive_at(drawer(L), -0.5, {0.0, 0.0}, 0.0, {0.0, 0.0}, o);
    EXPECT_TRUE(stuck.jams_forward) << mu;
    EXPECT_FALSE(stuck.moves_forward) << mu;
    // Pulled backward, the pins' roles swap: it jams pulled at the opposite offset.
    EXPECT_FALSE(stuck.jams_backward) << mu;
    o.actuator_at = {0.0, -e * (1.0 + 1e-6)};
    EXPECT_TRUE(drive_at(drawer(L), -0.5, {0.0, 0.0}, 0.0, {0.0, 0.0}, o).jams_backward) << mu;
    o.actuator_at = {0.0, -e * (1.0 - 1e-6)};
    EXPECT_FALSE(drive_at(drawer(L), -0.5, {0.0, 0.0}, 0.0, {0.0, 0.0}, o).jams_backward) << mu;
  }
  for (double e : {0.8, 1.0, 2.5}) {
    DriveOptions o;
    o.actuator_at = {0.0, e};
    EXPECT_NEAR(critical_friction_at(drawer(L), -0.5, o), L / (2.0 * e), 1e-6) << e;
  }
  // Below the limit the push against a resistance P at the centre line is P / (1 - 2 mu e / L).
  DriveOptions o;
  o.mu = 0.3;
  o.actuator_at = {0.0, 1.0};
  const DrivePose d = drive_at(drawer(L), -0.5, {-2.0, 0.0}, 0.0, {0.0, 0.0}, o);
  ASSERT_TRUE(d.moves_forward);
  EXPECT_NEAR(d.forward, 2.0 / (1.0 - 2.0 * 0.3 * 1.0 / L), 1e-9);
  DriveOptions centred;  // pushed on its centre line it never jams
  EXPECT_TRUE(std::isinf(critical_friction_at(drawer(L), -0.5, centred)));
}
