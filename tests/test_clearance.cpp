// Clearance as a design input (issue 22, item 1): the walls placed as for contacts of radius
// r + c, the contacts keeping r, so c is the play per side. Checked against closed forms: the
// chapter 4 P2 pair (point contacts at (+-0.4, 0.6), (0, -0.6) in a slot 1.2 + 2c high) turns
// atan2(0.4, 1.2) - acos((1.2 + 2c) / hypot(0.4, 1.2)); the P1 pair (contacts at (0, +-(H/2 + r + c))
// about a rail of height H) turns acos((H/2 + r) / (H/2 + r + c)) while both stay over the rail.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "geometry/distance.hpp"
#include "objectives/evaluate.hpp"
#include "synth/io/input_error.hpp"
#include "synth/joints/pairs.hpp"
#include "synth/joints/registry.hpp"
#include "synth/mechanics/sizing.hpp"
#include "synth/search/synthesize.hpp"
#include "synth/spec_file/read_spec.hpp"
#include "cli_run.hpp"
#include "worlds.hpp"
#include "text_file.hpp"

using namespace vj;

TEST(Clearance, TheChapter4PairsTurnAsTheirClosedForms) {
  const double L = std::hypot(0.4, 1.2);
  for (double c : {0.002, 0.01, 0.02, 0.03}) {  // below (L - 1.2) / 2 = 0.0325, where the P2 pair jams no more
    PairParams p;
    p.radius = 0.0;
    p.height = 1.2;
    p.clearance = c;
    const Evaluation e = evaluate_exact(make_p2_pair(p).joint);
    EXPECT_NEAR(e.max_rotation, std::atan2(0.4, 1.2) - std::acos((1.2 + 2 * c) / L), 1e-8) << c;
  }
  for (double c : {0.005, 0.01, 0.05}) {
    PairParams p;
    p.clearance = c;
    EvalOptions o;
    o.window = Interval{-0.5, -0.3};  // both contacts over the rail (away from its ends, where they can round its corners)
    const Evaluation e = evaluate_exact(make_p1_pair(p).joint, o);
    EXPECT_NEAR(e.max_rotation, std::acos((0.5 * p.height + p.radius) / (0.5 * p.height + p.radius + c)), 1e-8) << c;
  }
}

TEST(Clearance, EveryFamilysContactsStandTheClearanceOffTheirWalls) {
  // At q = 0 a contact that touches a wall with no clearance (its nearest wall r away) stands
  // exactly r + c off its nearest wall with clearance c, and no contact comes nearer than r + c,
  // for every family and variation; the contacts keep their radius and the generator records c.
  auto nearest = [](const Joint& j, std::size_t i) {
    double d = std::numeric_limits<double>::infinity();
    for (const Wall& w : j.walls) d = std::min(d, point_wall_distance(j.contacts[i].center, w).distance);
    return d;
  };
  int touching = 0;
  for (const JointFamily* f : joint_families())
    for (const Variation& v : f->variations) {
      JointParams p;
      p.radius = 0.1;
      const GeometryFile none = make_checked_joint(f->name, v.number, p, FieldStyle::cli);
      p.clearance = 0.02;
      const GeometryFile g = make_checked_joint(f->name, v.number, p, FieldStyle::cli);
      EXPECT_EQ(g.generator["parameters"].value("clearance", -1.0), 0.02) << f->name;
      ASSERT_EQ(g.joint.contacts.size(), none.joint.contacts.size());
      for (std::size_t i = 0; i < g.joint.contacts.size(); ++i) {
        const std::string what = f->name + " v" + std::to_string(v.number) + " " + g.joint.contacts[i].name;
        EXPECT_EQ(circle_radius(g.joint.contacts[i].shape), 0.1) << what;
        EXPECT_GE(nearest(g.joint, i), 0.12 - 1e-12) << what;
        if (std::fabs(nearest(none.joint, i) - 0.1) > 1e-12) continue;
        ++touching;
        EXPECT_NEAR(nearest(g.joint, i), 0.12, 1e-12) << what;
      }
    }
  EXPECT_GT(touching, 10);
}

TEST(Clearance, EachChannelCanHaveItsOwnPlay) {
  // clearance 0.01 in channel 1, clearance2 0.03 in channel 2: a contact that touches a face with
  // no play (its nearest wall r away) stands r + 0.01 off when that face runs along x (channel
  // 1's direction) and r + 0.03 when it runs along theta (channel 2's), at q = 0 and on the desired
  // path at the window's far end. Every family and variation.
  struct Near {
    double distance = std::numeric_limits<double>::infinity();
    Vec2 along;  // the nearest edge's direction
    std::size_t wall = 0, edge = 0;
  };
  auto nearest = [](const Joint& j, Vec2 at) {
    Near n;
    for (std::size_t k = 0; k < j.walls.size(); ++k) {
      const Wall& w = j.walls[k];
      const PointWallResult r = point_wall_distance(at, w);
      if (r.distance < n.distance) n = {r.distance, w.edge_end(r.edge) - w.edge_start(r.edge), k, r.edge};
    }
    return n;
  };
  // The distance to that same face with play (its index unchanged: moving faces adds no vertex here).
  auto to_face = [](const Joint& j, const Near& n, Vec2 at) {
    const Wall& w = j.walls[n.wall];
    return point_segment_distance(at, w.edge_start(n.edge), w.edge_end(n.edge)).distance;
  };
  int along_x = 0, along_theta = 0;
  for (const JointFamily* f : joint_families())
    for (const Variation& v : f->variations) {
      JointParams p;
      p.radius = 0.1;
      p.theta = 60.0 * kDegToRad;
      const GeometryFile none = make_checked_joint(f->name, v.number, p, FieldStyle::cli);
      p.clearance = 0.01;
      p.clearance2 = 0.03;
      const GeometryFile g = make_checked_joint(f->name, v.number, p, FieldStyle::cli);
      EXPECT_EQ(g.generator["parameters"].value("clearance_channel2", -1.0), 0.03) << f->name;
      const double x = none.joint.window->hi;
      const Vec2 u2{std::cos(p.theta), std::sin(p.theta)};
      for (const Vec2 shift : {Vec2{0.0, 0.0}, Vec2{x, x * std::tan(p.theta)}})
        for (std::size_t i = 0; i < g.joint.contacts.size(); ++i) {
          const std::string what = f->name + " v" + std::to_string(v.number) + " " + g.joint.contacts[i].name;
          const Vec2 at = g.joint.contacts[i].center + shift;
          ASSERT_EQ(g.joint.walls.size(), none.joint.walls.size());
          const Near was = nearest(none.joint, at);
          if (std::fabs(was.distance - 0.1) > 1e-12) continue;
          const Vec2 u = was.along * (1.0 / norm(was.along));
          if (std::fabs(u.y) < 1e-12) {
            ++along_x;
            EXPECT_NEAR(to_face(g.joint, was, at), 0.11, 1e-12) << what << " at x = " << shift.x;
          } else if (std::fabs(cross(u, u2)) < 1e-12) {
            ++along_theta;
            EXPECT_NEAR(to_face(g.joint, was, at), 0.13, 1e-12) << what << " at x = " << shift.x;
          }
        }
    }
  EXPECT_GT(along_x, 10);
  EXPECT_GT(along_theta, 4);
}

TEST(Clearance, ASpecGivesThePlayPerChannelOrForBoth) {
  nlohmann::json js = nlohmann::json::parse(test::read_text(std::string(VJ_SPECS) + "/default.json"));
  js["clearance"] = {{"channel1", 0.02}, {"channel2", 0.05}};
  const Spec s = parse_spec(js.dump(), "c.json");
  EXPECT_EQ(s.clearance, 0.02);
  ASSERT_TRUE(s.clearance2);
  EXPECT_EQ(*s.clearance2, 0.05);
  js["clearance"] = 0.03;
  EXPECT_FALSE(parse_spec(js.dump(), "c.json").clearance2);
  for (const nlohmann::json& bad : {nlohmann::json{{"channel1", 0.02}}, nlohmann::json{{"channel1", 0.02}, {"channel2", -1}},
                                    nlohmann::json{{"channel1", 0.02}, {"channel2", 0.01}, {"channel3", 0.0}}}) {
    js["clearance"] = bad;
    try {
      parse_spec(js.dump(), "c.json");
      ADD_FAILURE() << bad.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("c.json: clearance."), std::string::npos) << e.what();
    }
  }
}

TEST(Clearance, P2P2TurnsMoreAsItsClearanceGrows) {
  // docs/joints.md's curve: P2P2 at theta 60, ch1 12, ch2 15, r 1.2 (mm), clearance 0 to 0.2.
  JointParams p = test::mm_p2p2();
  const double none = evaluate_exact(make_joint("P2P2", 1, p).joint).max_rotation;
  double last = none;
  for (double c : {0.01, 0.05, 0.1, 0.2}) {
    p.clearance = c;
    const double now = evaluate_exact(make_joint("P2P2", 1, p).joint).max_rotation;
    EXPECT_GT(now, last) << c;
    last = now;
  }
  EXPECT_NEAR(none * kRadToDeg, 1.42071, 1e-5);
  EXPECT_NEAR(last * kRadToDeg, 5.31912, 1e-5);  // docs/joints.md
}

TEST(Clearance, ANegativeClearanceIsRefusedByName) {
  JointParams p;
  p.clearance = -0.01;
  try {
    make_checked_joint("P2P2", 1, p, FieldStyle::python);
    ADD_FAILURE() << "a negative clearance was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("clearance: expected a play per side >= 0"), std::string::npos) << e.what();
  }
  std::string out;
  EXPECT_EQ(vj::test::run_vjsynth("geometry P1 --clearance -1", &out, "vj_clearance"), 2) << out;
  EXPECT_NE(out.find("--clearance: expected a play per side >= 0"), std::string::npos) << out;
  EXPECT_EQ(vj::test::run_vjsynth("geometry P2P2 --clearance nan", &out, "vj_clearance"), 2) << out;
}

TEST(Clearance, SynthesisMakesEveryDesignWithTheSpecsPlayAndSaysWhatItCosts) {
  // specs/default.json with 0.05 mm of play a side: P2P2's result keeps every constraint
  // (Eq. 6.1 taken for the radius its walls are placed for, r + c), its pins stand c off the walls
  // they run against, and the same design made with no play turns less.
  std::ifstream in(std::string(VJ_SPECS) + "/default.json");
  std::stringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  t.insert(t.find('{') + 1, "\"clearance\": 0.05,");
  Spec s = parse_spec(t, "default+clearance");
  ASSERT_EQ(s.clearance, 0.05);
  s.optimizer.max_evaluations = 40;
  // (P1P1 has no valid design on this spec: its P1 pairs alone hold the link on stretches of the
  // path, where a moment is borne only at second order; docs/synthesis.md.)
  for (const std::string type : {"P2P2"}) {
    const SynthResult r = synthesize(s, type);
    ASSERT_TRUE(r.ok) << type << ": " << r.message;
    for (const ConstraintCheck& c : r.constraints) EXPECT_TRUE(c.satisfied) << type << ": " << c.name;
    EXPECT_EQ(r.clearance, 0.05);
    // The loads are borne (as with no play): the pins carry forces and are sized for them.
    double peak = 0.0;
    for (const ContactLoad& l : r.loads.contacts) peak = std::max(peak, l.peak_force);
    EXPECT_GT(peak, 0.0) << type << ": no contact bears the loads, so none was checked";
    EXPECT_GT(r.loads.poses, 0) << type;
    // Borne as made: on the joint with its play, where each load case moves the link (the same
    // design made with no play bears them 0.5% differently here).
    const LoadReport as_made = analyse_loads(r.geometry.joint, s, &r.eval);
    EXPECT_EQ(as_made.settled, as_made.poses) << type << ": with play the link moves at every pose before it bears";
    for (std::size_t i = 0; i < r.loads.contacts.size(); ++i)
      EXPECT_NEAR(r.loads.contacts[i].peak_force, as_made.contacts[i].peak_force, 1e-6 * peak) << type << " contact " << i;
    EXPECT_LT(r.zero_clearance_slice, r.eval.max_rotation) << type;
    int at_c = 0;
    for (const Contact& k : r.geometry.joint.contacts) {
      double d = std::numeric_limits<double>::infinity();
      for (const Wall& w : r.geometry.joint.walls) d = std::min(d, point_wall_distance(k.center, w).distance);
      EXPECT_GE(d - circle_radius(k.shape), 0.05 - 1e-9) << type << " " << k.name;
      at_c += std::fabs(d - circle_radius(k.shape) - 0.05) < 1e-9;
    }
    EXPECT_GE(at_c, 1) << type;
  }
  // A negative clearance in a spec is refused by name.
  std::string bad = text.str();
  bad.insert(bad.find('{') + 1, "\"clearance\": -0.1,");
  try {
    parse_spec(bad, "s.json");
    ADD_FAILURE() << "a negative clearance was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("clearance: expected a play per side from 0 to 100,000 mm"), std::string::npos) << e.what();
  }
}
