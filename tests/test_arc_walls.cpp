// The evaluator on walls with true arcs (issue 26, item 3): a closed form, the bracket that the
// same walls flattened to chords give (an independent method: chords within s of the arc, contacts
// grown and shrunk by s, bracket the arc's answer), the broad phase, the blocked check.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.hpp"
#include "detailed_profiles.hpp"
#include "geometry/wall_piece.hpp"
#include "objectives/blocked.hpp"
#include "objectives/evaluate.hpp"
#include "objectives/reachable.hpp"
#include "objectives/rotation_extent.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

namespace {

// Two pins of radius r at (+-d/2, r) resting on a floor y = 0, under a dome: a half-disk cavity of
// radius R about the origin, drawn as ONE arc (bulge 1) in a plate. At x = 0 the link turns with
// the trailing pin on the floor (y = r (1 - cos) + (d/2) sin) until the leading one meets the dome:
// |(d/2 cos - r sin, r + d sin)| = R - r.
Joint dome(double d, double r, double R) {
  Joint j;
  j.theta = kPi / 4;
  const double L = R + 5.0;
  j.walls = {Wall{{{-L, -5.0}, {L, -5.0}, {L, 0.0}, {-L, 0.0}}, true},
             Wall{{{R, 0.0}, {-R, 0.0}, {-L, 0.0}, {-L, L}, {L, L}, {L, 0.0}}, true, {1.0, 0, 0, 0, 0, 0}}};
  j.contacts = {{"A", {-0.5 * d, r}, r}, {"B", {0.5 * d, r}, r}};
  j.window = Interval{-0.2, 0.0};
  return j;
}
double dome_psi(double d, double r, double R) {
  auto f = [&](double p) {
    const double c = std::cos(p), s = std::sin(p);
    return std::hypot(0.5 * d * c - r * s, r + d * s) - (R - r);
  };
  double lo = 0.0, hi = 1.2;
  for (int k = 0; k < 200; ++k) (f(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
  return lo;
}

Joint flattened_joint(Joint j, double s) {
  for (Wall& w : j.walls) w = flattened(w, s);
  return j;
}
Joint contacts_grown(Joint j, double by) {
  for (Contact& c : j.contacts) c.shape = Circle{circle_radius(c.shape) + by};
  return j;
}

}  // namespace

TEST(ArcWalls, ALinkUnderADomeTurnsAsTheClosedFormSays) {
  for (auto [d, r, R] : {std::tuple{2.0, 0.1, 1.3}, {2.0, 0.2, 1.5}, {1.5, 0.05, 1.0}}) {
    const Joint j = dome(d, r, R);
    ASSERT_EQ(j.walls[1].edge_count(), 6u);  // the dome is one edge, not chords
    ExtentOptions opt;
    opt.slice.tol = 1e-13 * joint_scale(j);
    const std::vector<Interval> start = desired_intervals(j, 0.0, opt.slice);
    ASSERT_FALSE(start.empty());
    const ExtentResult up = rotation_extent(j, 0.0, start, +1, opt);
    EXPECT_TRUE(up.converged);
    EXPECT_NEAR(up.psi, dome_psi(d, r, R), 1e-8) << d << " " << r << " " << R;
    // The same dome as chords inscribed within 1e-6 is a smaller cavity: it turns less, by about
    // what the chords give away.
    const ExtentResult chords = rotation_extent(flattened_joint(j, 1e-6), 0.0, start, +1, opt);
    EXPECT_LT(chords.psi, up.psi);
    EXPECT_GT(chords.psi, up.psi - 1e-4);
  }
}

// A.2's plates with every corner near the joint filleted by one arc each, pins of radius 0.09
// (play, so that both sides of the bracket exist): the arcs' answer lies between the chords'
// bracket at s = 1e-4, 1e-5 and 1e-6, which closes on it.
TEST(ArcWalls, TheFilletedJointsAnswerLiesInTheChordsBracket) {
  Joint j = filleted_a2_arcs(0.05);
  ASSERT_TRUE(any_arcs(j.walls));
  for (Contact& c : j.contacts) c.shape = Circle{0.09};
  const Evaluation exact = evaluate_exact(j);
  ASSERT_FALSE(exact.blocked);
  ASSERT_FALSE(exact.rotation_unbounded);
  double last_width = kInf;
  for (double s : {1e-4, 1e-5, 1e-6}) {
    const Joint chords = flattened_joint(j, s);
    const Evaluation lo = evaluate_exact(contacts_grown(chords, s)), hi = evaluate_exact(contacts_grown(chords, -s));
    EXPECT_LE(lo.max_rotation, exact.max_rotation + 1e-9) << s;
    EXPECT_GE(hi.max_rotation, exact.max_rotation - 1e-9) << s;
    EXPECT_LT(hi.max_rotation - lo.max_rotation, last_width);
    last_width = hi.max_rotation - lo.max_rotation;
  }
  EXPECT_LT(last_width, 1e-4);
  // The reachable bracket of the arcs holds the slice measure and meets the chords' reachable one.
  const ReachResult reach = reachable_rotation(j, exact);
  EXPECT_GE(reach.rotation(), exact.max_rotation - 1e-12);
  const Joint fine = flattened_joint(j, 1e-6);
  const ReachResult rlo = reachable_rotation(contacts_grown(fine, 1e-6), evaluate_exact(contacts_grown(fine, 1e-6)));
  const ReachResult rhi = reachable_rotation(contacts_grown(fine, -1e-6), evaluate_exact(contacts_grown(fine, -1e-6)));
  EXPECT_LE(rlo.rotation(), reach.rotation_upper() + 1e-9);
  EXPECT_GE(rhi.rotation_upper(), reach.rotation() - 1e-9);
}

// A zero-play joint drawn with fillets: the chords' bracket has no lower side (grown contacts block
// it); the arcs answer it, as fine chords (1e-6, about 36 times the evaluation's cost) approach it.
TEST(ArcWalls, AZeroPlayJointWithFilletsIsEvaluatedAsDrawn) {
  const Joint j = filleted_a2_arcs(0.05);
  const Evaluation ev = evaluate_exact(j);
  ASSERT_FALSE(ev.blocked);
  EXPECT_TRUE(ev.converged);
  const Evaluation fine = evaluate_exact(filleted_a2(0.05, 1e-6));
  EXPECT_NEAR(ev.max_rotation, fine.max_rotation, 1e-6);
  EXPECT_NE(ev.max_rotation, fine.max_rotation);  // not read as those chords
  EXPECT_TRUE(evaluate_exact(contacts_grown(flattened_joint(j, 1e-6), 1e-6)).blocked);
}

// A scalloped channel floor of 200 arcs (the broad phase's size): the same profile with the index
// and without, bit for bit.
TEST(ArcWalls, TheBroadPhaseGivesTheSameAnswersOnArcs) {
  Joint j = two_contacts_in_slot(2.0, 0.2, 0.1);
  Wall& floor = j.walls[1];
  const Vec2 right = floor.points[2], left = floor.points[3];  // the channel floor, y = -h, right to left
  std::vector<Vec2> pts(floor.points.begin(), floor.points.begin() + 3);
  std::vector<double> bulges(3, 0.0);
  for (int k = 1; k < 200; ++k) {
    pts.push_back(right + (static_cast<double>(k) / 200) * (left - right));
    bulges.push_back(k % 2 ? 0.02 : -0.02);
  }
  pts.push_back(left);
  bulges.push_back(0.0);
  bulges[2] = 0.02;
  floor.points = pts;
  floor.bulges = bulges;
  ASSERT_EQ(floor.bulges.size(), floor.edge_count());
  EvalOptions on, off;
  off.wall_index = false;
  const Evaluation a = evaluate_exact(j, on), b = evaluate_exact(j, off);
  ASSERT_EQ(a.profile.size(), b.profile.size());
  for (std::size_t k = 0; k < a.profile.size(); ++k) {
    EXPECT_EQ(a.profile[k].psi_plus, b.profile[k].psi_plus);
    EXPECT_EQ(a.profile[k].psi_minus, b.profile[k].psi_minus);
  }
  EXPECT_EQ(a.max_rotation, b.max_rotation);
  EXPECT_GT(a.max_rotation, 0.0);
}


TEST(ArcWalls, TheBlockedCheckMeetsAnArcWhereThePathFirstComesNearIt) {
  Joint j = two_contacts_in_slot(2.0, 0.2, 0.1);
  // A half-disk bump of radius 0.3 about (3, -0.35) standing on the floor y = -0.2 (top at -0.05).
  j.walls.push_back(Wall{{{3.3, -0.35}, {2.7, -0.35}}, true, {1.0, 1.0}});
  j.theta = 1e-9;
  const BlockedReport rep = check_desired_path(j, Interval{-1.0, 2.0}, 1e-12);
  ASSERT_TRUE(rep.blocked);
  EXPECT_EQ(rep.wall, 2);
  EXPECT_EQ(rep.contact, 1);
  // The right pin (at +1) first comes within 0.1 of the circle of radius 0.3 about (3, -0.35) when
  // its center is 0.4 from it: x_pin = 3 - sqrt(0.4^2 - 0.35^2), reference x = x_pin - 1.
  EXPECT_NEAR(rep.x, 3.0 - std::sqrt(0.16 - 0.35 * 0.35) - 1.0, 1e-7);  // theta 1e-9 lifts it by 2e-9
}

// Through the CLI: a geometry file with an arc, exported to DXF (the wall with the arc whole, its
// arc a bulge, and the message says so) and read back with --walls-dxf, evaluates as the file does.
TEST(ArcWalls, AnArcGoesToADrawingAndBackThroughTheCli) {
  const std::filesystem::path dir = vj::test::scratch_dir("vj_arcs", "round_trip");
  const std::filesystem::path g = dir / "dome.json", dxf = dir / "dome.dxf";
  std::ofstream(g) << R"({"theta_deg": 45, "units": {"length": "mm"},
    "walls": [{"points": [[-6.3, -5], [6.3, -5], [6.3, 0], [-6.3, 0]], "closed": true},
              {"points": [[1.3, 0], [-1.3, 0], [-6.3, 0], [-6.3, 6.3], [6.3, 6.3], [6.3, 0]], "closed": true, "bulges": [1, 0, 0, 0, 0, 0]}],
    "contacts": [{"name": "A", "center": [-1, 0.1], "radius": 0.1}, {"name": "B", "center": [1, 0.1], "radius": 0.1}],
    "window": [-0.1, 0]})";
  std::string out;
  ASSERT_EQ(vj::test::run_vjsynth("export " + g.string() + " --dxf " + dxf.string(), &out, "vj_arcs"), 0) << out;
  EXPECT_NE(out.find("(those with arcs whole, their arcs as bulges)"), std::string::npos) << out;
  auto rotation = [&](const std::string& args) {
    std::string o;
    EXPECT_EQ(vj::test::run_vjsynth("eval " + g.string() + " --json --play-probe 0 " + args, &o, "vj_arcs"), 0) << o;
    const auto at = o.find("\"max_undesired_rotation_rad\":");
    return at == std::string::npos ? -1.0 : std::stod(o.substr(at + 29));
  };
  const double file = rotation(""), drawn = rotation("--walls-dxf " + dxf.string() + " --strict");
  EXPECT_GT(file, 0.1);
  EXPECT_NEAR(drawn, file, 1e-12);  // the arc read exactly: no chords
}
