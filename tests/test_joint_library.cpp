// The thesis's validity tables computed (issue 3): every verdict here comes from the evaluator
// on a generated joint, and is compared with what the thesis's text and tables say.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "objectives/evaluate.hpp"
#include "synth/search/classify.hpp"
#include "objectives/blocked.hpp"
#include "synth/io/input_error.hpp"
#include "synth/output/svg_drawing.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

namespace {
JointVariant variant(const std::string& type, int variation) {
  for (const JointVariant& v : joint_variants())
    if (v.type == type && v.variation == variation) return v;
  throw std::runtime_error("no variant");
}
JointParams params(double theta_deg, double r = 0.0, double ch1 = 1.0, double ch2 = 1.0) {
  JointParams p;
  p.theta = theta_deg * kDeg;
  p.radius = r;
  p.ch1 = ch1;
  p.ch2 = ch2;
  return p;
}
}  // namespace

// Tables 5.1 and 5.5, with the thesis's reasons.
TEST(JointLibrary, PointContactVerdictsMatchTheThesis) {
  for (double th : {45.0, 60.0, 75.0}) {
    const JointParams p = params(th);
    const Classification v1 = classify(variant("P1P1", 1), p, false);
    EXPECT_FALSE(v1.valid);
    EXPECT_NE(v1.reason.find("interference"), std::string::npos) << v1.reason;
    const Classification v2 = classify(variant("P1P1", 2), p, false);
    EXPECT_FALSE(v2.valid);
    EXPECT_NE(v2.reason.find("under-constrained"), std::string::npos) << v2.reason;
    // The rotation is in the second pair: none in channel 1, free in channel 2.
    double before = 0.0, after = 0.0;
    for (const ProfilePoint& q : v2.eval.profile) {
      const double peak = std::max(q.psi_plus, -q.psi_minus);
      if (q.x < -0.05) before = std::max(before, peak);
      else if (q.x > 0.05) after = std::max(after, peak);
    }
    EXPECT_LT(before, kRotationTol) << th;
    EXPECT_GE(after, v2.eval.psi_limit - 1e-9) << th;
    EXPECT_TRUE(classify(variant("P1P1", 3), p, false).valid) << th;
    const Classification p12 = classify(variant("P1P2", 1), p, false);
    EXPECT_FALSE(p12.valid);
    EXPECT_NE(p12.reason.find("interference: contact c2"), std::string::npos) << p12.reason;
    EXPECT_TRUE(classify(variant("P1P2", 2), p, false).valid) << th;
    EXPECT_TRUE(classify(variant("P2P1", 2), p, false).valid) << th;
    // P2P2 at ch1 = ch2 needs theta > 45 (Eq. 5.1; at equality c4 stands right under c2, a
    // degenerate pair that the evaluator finds turning).
    EXPECT_EQ(classify(variant("P2P2", 1), p, false).valid, th > 45.0) << th;
  }
}

TEST(JointLibrary, ContactCountsAndRedundancy) {
  const JointParams p = params(60.0);
  EXPECT_EQ(classify(variant("P1P1", 2), p, false).contact_count, 2);
  EXPECT_FALSE(classify(variant("P1P1", 2), p, false).redundant);
  EXPECT_EQ(classify(variant("P1P1", 3), p, false).contact_count, 3);
  EXPECT_TRUE(classify(variant("P1P1", 3), p, false).redundant);
  EXPECT_EQ(classify(variant("P1P2", 2), p, false).contact_count, 5);
  EXPECT_TRUE(classify(variant("P2P2", 1), p, false).redundant);
}

// Eq. 5.1 as a boundary the sweep finds, to 0.01 degree, at several width ratios.
TEST(JointLibrary, Eq51BoundaryFromTheSweep) {
  for (double ratio : {0.5, 1.0, 2.0})
    EXPECT_NEAR(p2p2_theta_boundary(ratio, 1.0) / kDeg, std::atan(ratio) / kDeg, 0.01) << ratio;
}

// Channel 2 has the same requirement as channel 1 (a contact between the opposite pair), which
// the thesis does not state: along channel 2, c4 lies between c1 and c2 iff ch1 > (ch2/2) sin(2 theta).
TEST(JointLibrary, P2P2ChannelTwoCondition) {
  const double ratio = 0.4;
  const ThetaIntervals t = valid_theta_intervals(variant("P2P2", 1), params(45.0, 0.0, ratio, 1.0), false, 1.0 * kDeg);
  ASSERT_EQ(t.valid.size(), 2u);
  const double band = 0.5 * std::asin(2.0 * ratio);
  EXPECT_NEAR(t.valid[0].first / kDeg, std::atan(ratio) / kDeg, 0.01);
  EXPECT_NEAR(t.valid[0].second / kDeg, band / kDeg, 0.01);
  EXPECT_NEAR(t.valid[1].first / kDeg, 90.0 - band / kDeg, 0.01);
}

TEST(JointLibrary, CircularRotationGrowsWithRadius) {
  for (const char* type : {"P1P1", "P2P2"}) {
    const JointVariant v = variant(type, std::string(type) == "P1P1" ? 3 : 1);
    double previous = 0.0;
    for (double r : {0.03, 0.06, 0.1}) {
      const Classification c = classify(v, params(60.0, r), true);
      ASSERT_TRUE(c.valid) << type << " " << c.reason;
      EXPECT_GT(c.eval.max_rotation, previous) << type << " r=" << r;
      previous = c.eval.max_rotation;
    }
  }
}

// The smallest end offset that keeps c2 clear is r tan(theta/2) (docs/joints.md); Eq. 6.1's
// r cos(theta) agrees only at cos = tan(theta/2) (51.8 deg): above, a joint built with it is blocked.
TEST(JointLibrary, Eq61OffsetAgainstTheEvaluator) {
  for (double th : {30.0, 45.0, 60.0, 75.0}) {
    const JointParams p = params(th, 0.1);
    for (const char* type : {"P1P1", "P1P2"}) {
      const JointVariant v = variant(type, std::string(type) == "P1P1" ? 3 : 2);
      EXPECT_NEAR(smallest_clear_offset(v, p), 0.1 * std::tan(0.5 * th * kDeg), 1e-8) << type << " " << th;
      JointParams eq = p;
      eq.offset = 0.1 * std::cos(th * kDeg);
      const GeometryFile g = make_joint(v.type, v.variation, eq);
      const bool blocked = check_desired_path(g.joint, *g.joint.window, 1e-10).blocked;
      EXPECT_EQ(blocked, th > 51.83) << type << " " << th;
    }
  }
}

TEST(JointLibrary, P2P1IsP1P2Reversed) {
  const GeometryFile a = make_joint("P1P2", 2, params(60.0, 0.05));
  const GeometryFile b = make_joint("P2P1", 2, params(60.0, 0.05));
  ASSERT_EQ(a.joint.contacts.size(), b.joint.contacts.size());
  // The mirror keeps distances between contacts.
  for (std::size_t i = 0; i < a.joint.contacts.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      EXPECT_NEAR(norm(a.joint.contacts[i].center - a.joint.contacts[k].center),
                  norm(b.joint.contacts[i].center - b.joint.contacts[k].center), 1e-12);
  EXPECT_FALSE(evaluate_exact(b.joint).blocked);
}

TEST(JointLibrary, DrawingShowsWallsContactsAndTheBlock) {
  const GeometryFile ok = make_joint("P2P2", 1, params(60.0, 0.1));
  const std::string svg = draw_joint_svg(ok.joint, nullptr, {});
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("<polygon points"), std::string::npos);
  for (const char* name : {">c1<", ">c2<", ">c3<", ">c4<"}) EXPECT_NE(svg.find(name), std::string::npos) << name;
  EXPECT_EQ(svg.find("BLOCKED"), std::string::npos);
  const GeometryFile bad = make_joint("P1P2", 1, params(60.0, 0.1));
  Evaluation ev;
  ev.block = check_desired_path(bad.joint, *bad.joint.window, 1e-10);
  ev.blocked = ev.block.blocked;
  ASSERT_TRUE(ev.blocked);
  const std::string svg2 = draw_joint_svg(bad.joint, &ev, {});
  EXPECT_NE(svg2.find("BLOCKED: contact c2"), std::string::npos);
  EXPECT_NE(svg2.find("#e74c3c"), std::string::npos);  // the culprit filled red
}

// A small rotation is drawn larger, and the figure says by how much (issue 13): the 1.5 deg pose
// drawn 7 times larger puts its contacts where a true 10.5 deg pose puts them.
TEST(JointLibrary, SmallRotationsAreDrawnExaggeratedAndSaySo) {
  EXPECT_EQ(drawn_rotation_factor({{0.0, 0.0, 1.5 * kDegToRad}}), 7.0);   // round(10 / 1.5)
  EXPECT_EQ(drawn_rotation_factor({{0.0, 0.0, -0.2 * kDegToRad}}), 20.0); // at most 20 times
  EXPECT_EQ(drawn_rotation_factor({{0.0, 0.0, 6.0 * kDegToRad}}), 1.0);   // big enough to see
  EXPECT_EQ(drawn_rotation_factor({}), 1.0);
  const GeometryFile g = make_joint("P2P2", 1, params(60.0, 0.1));
  auto highlighted = [](const std::string& svg) {  // the orange pose's elements
    std::string out;
    std::istringstream is(svg);
    for (std::string line; std::getline(is, line);)
      if (line.find("at the highlighted pose") != std::string::npos || line.find("stroke=\"#d35400\" stroke-width=\"1.2\"") != std::string::npos)
        out += line + "\n";
    return out;
  };
  DrawOptions small, big, truth;
  small.highlight = {{-0.05, 0.01, 1.5 * kDegToRad}};
  big.highlight = {{-0.05, 0.01, 10.5 * kDegToRad}};
  truth = small;
  truth.exaggerate = 1.0;
  const std::string s_small = draw_joint_svg(g.joint, nullptr, small), s_big = draw_joint_svg(g.joint, nullptr, big);
  ASSERT_FALSE(highlighted(s_small).empty());
  EXPECT_EQ(highlighted(s_small), highlighted(s_big));
  EXPECT_NE(s_small.find("psi = 1.5 deg, its rotation drawn 7 times larger"), std::string::npos);
  EXPECT_EQ(s_big.find("times larger"), std::string::npos);
  const std::string s_truth = draw_joint_svg(g.joint, nullptr, truth);
  EXPECT_NE(highlighted(s_truth), highlighted(s_small));
  EXPECT_EQ(s_truth.find("times larger"), std::string::npos);
}

// The two views of the path must agree: a joint whose swept path is clear has its desired pose
// feasible in every slice of the profile (this caught a near-vertical-edge bug in the slices).
TEST(JointLibrary, ClearPathMeansFeasibleDesiredPoses) {
  for (const JointVariant& v : joint_variants())
    for (double th : {50.0, 60.0, 75.0})
      for (double r : {0.0, 0.05, 0.1}) {
        GeometryFile g;
        try {
          g = make_joint(v.type, v.variation, params(th, r));
        } catch (const InputError&) {
          continue;  // not buildable at these values (stated by the generator)
        }
        const Evaluation ev = evaluate_exact(g.joint);
        if (ev.blocked) continue;
        for (const ProfilePoint& p : ev.profile)
          EXPECT_TRUE(p.desired_feasible) << v.type << " v" << v.variation << " theta " << th << " r " << r << " x " << p.x;
      }
}

// The docs' crossing of Eq. 6.1's r cos(theta) and the clearance r tan(theta/2) (issue 13: both
// said 51.8 deg): read from README.md and docs/joints.md and compared with the root of
// cos(theta) = tan(theta/2), found by bisection, and with the evaluator, which needs the larger.
TEST(JointLibrary, DocumentedEq61CrossingIsTheRoot) {
  double lo = 1.0, hi = 89.0;
  for (int k = 0; k < 200; ++k) {
    const double m = 0.5 * (lo + hi);
    (std::cos(m * kDeg) > std::tan(0.5 * m * kDeg) ? lo : hi) = m;
  }
  auto number_before = [](const std::string& file, const std::string& after) {
    std::ifstream in(std::string(VJ_SPECS) + "/../" + file);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    for (char& c : text) if (c == '\n') c = ' ';
    const auto at = text.find(after);
    if (at == std::string::npos) return -1.0;
    std::size_t b = at;
    while (b > 0 && (std::isdigit(static_cast<unsigned char>(text[b - 1])) || text[b - 1] == '.')) --b;
    return std::atof(text.substr(b, at - b).c_str());
  };
  EXPECT_NEAR(number_before("docs/joints.md", " deg (where cos(theta) = tan(theta/2))"), lo, 0.005);
  EXPECT_NEAR(number_before("README.md", " degrees (the evaluator needs `r tan(theta/2)`)"), lo, 0.005);
  // Either side of it, the evaluator's smallest clear offset follows r tan(theta/2), so Eq. 6.1 is
  // more than enough just below the root and too little just above.
  JointParams p;
  p.radius = 0.1;
  for (double th : {lo - 1.0, lo + 1.0}) {
    p.theta = th * kDeg;
    const double found = smallest_clear_offset(variant("P1P1", 3), p);
    EXPECT_EQ(found <= p.radius * std::cos(p.theta), th < lo) << th;
  }
}
