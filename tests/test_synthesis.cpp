// Synthesis (issue 4): spec validation, loads to sizes with hand-computable answers, and the
// optimizer's promises (never worse than the nominal, constraints re-checked, deterministic).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <tuple>
#include <sstream>

#include "objectives/equilibrium.hpp"
#include "objectives/evaluate.hpp"
#include "synth/io/input_error.hpp"
#include "synth/joints/registry.hpp"
#include "synth/joints/pairs.hpp"
#include "synth/search/assessment.hpp"
#include "synth/search/compare.hpp"
#include "synth/mechanics/sizing.hpp"
#include "synth/spec_file/read_spec.hpp"
#include "synth/search/synthesis_steps.hpp"
#include "synth/search/synthesize.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

namespace {
// A spec shipped in specs/, as text.
std::string spec_text(const std::string& file) {
  std::ifstream in(std::string(VJ_SPECS) + "/" + file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
std::string default_spec_text() { return spec_text("default.json"); }
// The result's advice on `field`, or null.
const Advice* advice_for(const SynthResult& r, const std::string& field) {
  for (const Advice& a : r.advice)
    if (a.field == field) return &a;
  return nullptr;
}
std::string problems(const std::string& text) {
  try {
    parse_spec(text, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::runtime_error("test: no " + from);
  return s.replace(at, from.size(), to);
}
}  // namespace

TEST(Spec, DefaultParses) {
  const Spec s = parse_spec(default_spec_text(), "default.json");
  EXPECT_EQ(s.name, "default");
  EXPECT_EQ(s.types.size(), 3u);
  EXPECT_EQ(s.loads.size(), 2u);
  EXPECT_NEAR(s.theta, 60.0 * kDeg, 1e-12);
}

TEST(Spec, EveryProblemNamedAtOnce) {
  std::string t = default_spec_text();
  t = replaced(t, "\"force\": [0, -400]", "\"force\": [0, -400, 3]");
  t = replaced(t, "\"theta_deg\": 60", "\"theta_deg\": 95");
  t = replaced(t, "\"nu\": 0.30", "\"nu\": 0.7");
  t = replaced(t, "\"types\": [\"P1P1\", \"P1P2\", \"P2P2\"]", "\"types\": [\"P1P1\", \"P3\"]");
  t = replaced(t, "\"max_evaluations\": 240", "\"max_evaluations\": 2.5");
  const std::string p = problems(t);
  EXPECT_NE(p.find("loads[0].force: expected 2 numbers [x, y], got [0,-400,3]"), std::string::npos) << p;
  EXPECT_NE(p.find("theta_deg: expected an angle from 1 to 89 degrees, got 95"), std::string::npos) << p;
  EXPECT_NE(p.find("materials.pin.nu: expected Poisson's ratio in (-1, 0.5), got 0.7"), std::string::npos) << p;
  EXPECT_NE(p.find("types[1]: expected one of"), std::string::npos) << p;
  EXPECT_NE(p.find("optimizer.max_evaluations: expected a whole number"), std::string::npos) << p;
  EXPECT_NE(problems(replaced(default_spec_text(), "\"min\": 10, \"max\": 16", "\"min\": 16, \"max\": 10")).find("channels.ch1: expected min <= max"),
            std::string::npos);
  EXPECT_NE(problems("{}").find("theta_deg: missing"), std::string::npos);
  EXPECT_NE(problems("[1]").find("expected an object"), std::string::npos);
}

// Hertz against Roark's form for a cylinder on a flat (Roark's Formulas, Table 14.1, case 2b):
// sigma_c = 0.798 sqrt(p / (K_D C_E)), K_D = D = 2R, C_E = (1 - nu1^2)/E1 + (1 - nu2^2)/E2;
// and p_max = 2 P' / (pi b) between the peak pressure and the half-width (Johnson 4.43).
TEST(Sizing, HertzLinePressureMatchesTextbookForms) {
  const Material steel{210000.0, 0.3, 1000.0, 200.0}, alu{70000.0, 0.33, 400.0, 0.0};
  for (auto [a, b] : {std::pair{steel, steel}, {steel, alu}}) {
    const double e_star = effective_modulus(a, b), load = 100.0, r = 5.0;
    const double ce = (1 - a.nu * a.nu) / a.E + (1 - b.nu * b.nu) / b.E;
    const double roark = 0.798 * std::sqrt(load / (2.0 * r * ce));
    EXPECT_NEAR(hertz_line_pressure(load, e_star, r), roark, 2e-3 * roark);
    const double half = hertz_half_width(load, e_star, r);
    EXPECT_NEAR(hertz_line_pressure(load, e_star, r), 2.0 * load / (kPi * half), 1e-9);
  }
  // Steel on steel, P' = 100 N/mm, R = 5 mm: E* = 115385 MPa, p_max = 857.1 MPa.
  EXPECT_NEAR(hertz_line_pressure(100.0, effective_modulus(steel, steel), 5.0), 857.1, 0.1);
}

TEST(Sizing, MinRadiusInvertsThePressure) {
  Spec s = parse_spec(default_spec_text(), "d");
  const double f = 800.0, r = min_radius_for_force(f, s);
  const double p = hertz_line_pressure(f / s.thickness, effective_modulus(s.pin, s.link), r);
  const double shear = f / (kPi * r * r);
  EXPECT_LE(p, std::min(s.pin.allowable_pressure, s.link.allowable_pressure) * (1 + 1e-9));
  EXPECT_LE(shear, s.pin.allowable_shear * (1 + 1e-9));
  EXPECT_TRUE(std::fabs(p / std::min(s.pin.allowable_pressure, s.link.allowable_pressure) - 1) < 1e-9 ||
              std::fabs(shear / s.pin.allowable_shear - 1) < 1e-9);  // one of them is active
}

// A zero-play P2 pair (top contacts at (+-.4, .6), bottom one at (0, -.6), r = .12, slot 1.44):
// a load up F is taken by the top contacts, F/2 each; with a moment M about the origin,
// F/2 - M/.8 and F/2 + M/.8 (moment balance about the origin, arms +-.4); a load down by the
// bottom contact alone. The actuator along x carries nothing of a vertical load.
TEST(Equilibrium, P2PairByHand) {
  PairParams pp;
  pp.height = 1.44;
  pp.length = 20.0;
  const Joint j = make_p2_pair(pp).joint;
  const Pose q{-1.0, 0.0, 0.0};
  const double F = 100.0, M = 8.0;
  EquilibriumResult up = solve_equilibrium(j, q, {0.0, F}, 0.0, {0.0, 0.0}, 1e-7);
  ASSERT_TRUE(up.carried);
  EXPECT_EQ(up.active, 3);
  EXPECT_TRUE(up.indeterminate);  // 3 contacts + the actuator: 4 unknowns, 3 equations
  EXPECT_NEAR(up.force[0], F / 2, 1e-9);
  EXPECT_NEAR(up.force[1], F / 2, 1e-9);
  EXPECT_NEAR(up.force[2], 0.0, 1e-9);
  EXPECT_NEAR(up.actuator, 0.0, 1e-9);
  EquilibriumResult twist = solve_equilibrium(j, q, {0.0, F}, M, {0.0, 0.0}, 1e-7);
  ASSERT_TRUE(twist.carried);
  EXPECT_NEAR(twist.force[0], F / 2 - M / 0.8, 1e-9);
  EXPECT_NEAR(twist.force[1], F / 2 + M / 0.8, 1e-9);
  EquilibriumResult down = solve_equilibrium(j, q, {0.0, -F}, 0.0, {0.0, 0.0}, 1e-7);
  ASSERT_TRUE(down.carried);
  EXPECT_NEAR(down.force[2], F, 1e-9);
  // Along the slot, the actuator carries the load.
  EquilibriumResult along = solve_equilibrium(j, q, {-30.0, 0.0}, 0.0, {0.0, 0.0}, 1e-7);
  EXPECT_NEAR(along.actuator, 30.0, 1e-9);
}

TEST(Equilibrium, ALoadNoContactCanTakeIsReported) {
  Joint j = two_contacts_in_slot(1.0, 0.3, 0.1);  // play: no contact touches at the desired pose
  const EquilibriumResult r = solve_equilibrium(j, Pose{-0.5, 0.0, 0.0}, {0.0, 10.0}, 0.0, {0.0, 0.0}, 1e-7);
  EXPECT_FALSE(r.carried);
  EXPECT_EQ(r.active, 0);
}

TEST(Synthesis, NeverWorseThanNominalAndConstraintsHold) {
  Spec s = parse_spec(default_spec_text(), "d");
  s.optimizer.max_evaluations = 40;
  const SynthResult r = synthesize(s, "P2P2");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_LE(r.objective, r.nominal_objective + 1e-9);
  for (const ConstraintCheck& c : r.constraints) EXPECT_TRUE(c.satisfied) << c.name;
  // The result re-read from its geometry file evaluates to what the summary reports.
  const GeometryFile back = parse_geometry(geometry_to_json(r.geometry).dump(), "again");
  EXPECT_NEAR(evaluate_exact(back.joint).max_rotation, r.eval.max_rotation, 1e-12);
  // Every contact within its allowable pressure.
  for (const ContactLoad& c : r.loads.contacts)
    EXPECT_LE(c.peak_pressure, std::min(s.pin.allowable_pressure, s.link.allowable_pressure) * (1 + 1e-9)) << c.name;
}

// A radius per contact (P2P2): each center where it touches its two walls, so the straight
// sections keep zero play; a smaller pin at the convex corner (c2) turns the link less.
TEST(Synthesis, P2P2RadiusPerContact) {
  JointParams p;
  p.theta = 60.0 * kDeg;
  p.radius = 0.1;
  const Evaluation same = evaluate_exact(make_joint("P2P2", 1, p).joint);
  p.radii = {0.1, 0.05, 0.1, 0.1};
  const GeometryFile g = make_joint("P2P2", 1, p);
  EXPECT_EQ(circle_radius(g.joint.contacts[1].shape), 0.05);
  const Evaluation ev = evaluate_exact(g.joint);
  EXPECT_FALSE(ev.blocked);
  for (const ProfilePoint& q : ev.profile) {
    if (std::fabs(q.x) > 0.3) {
      EXPECT_LT(std::max(q.psi_plus, -q.psi_minus), 1e-6) << q.x;
    }
  }
  EXPECT_LT(ev.max_rotation, same.max_rotation);
}

// The P1P1 and P1P2 generators take a radius per contact too, with zero play kept.
TEST(Synthesis, P1TypesRadiusPerContact) {
  JointParams p;
  p.theta = 60.0 * kDeg;
  p.radius = 0.1;
  for (auto [type, var, radii] : {std::tuple{"P1P1", 3, std::vector<double>{0.1, 0.06, 0.08}},
                                  {"P1P2", 2, std::vector<double>{0.1, 0.07, 0.1, 0.05, 0.09}}}) {
    JointParams q = p;
    q.radii = radii;
    const GeometryFile g = make_joint(type, var, q);
    for (std::size_t i = 0; i < radii.size(); ++i) EXPECT_EQ(circle_radius(g.joint.contacts[i].shape), radii[i]);
    const Evaluation ev = evaluate_exact(g.joint);
    EXPECT_FALSE(ev.blocked) << type << ": " << ev.block.what;
    for (const ProfilePoint& pt : ev.profile) {
      EXPECT_TRUE(pt.desired_feasible) << type << " x " << pt.x;
      if (pt.x < -0.5) {
        EXPECT_LT(std::max(pt.psi_plus, -pt.psi_minus), 1e-3) << type << " x " << pt.x;  // channel 1: held
      }
    }
  }
}

// P1P1's family has one common radius; synthesis searches a radius per contact from the start (the
// common one split, synthesize.cpp). On specs/push_only.json no design carries "push across": just
// past the transition only c1 and c3 hold the link, on one normal (the test below), so the search
// ends with no valid design, and says which load case breaks; its design still has a radius per
// contact, each within the spec's range.
TEST(Synthesis, P1P1SearchesARadiusPerContact) {
  const Spec s = parse_spec(spec_text("push_only.json"), "push_only.json");
  const SynthResult r = synthesize(s, "P1P1");
  EXPECT_EQ(std::count(r.design_names.begin(), r.design_names.end(), "radius"), 0);
  for (const char* n : {"radius_c1", "radius_c2", "radius_c3"}) {
    const auto at = std::find(r.design_names.begin(), r.design_names.end(), n) - r.design_names.begin();
    ASSERT_LT(static_cast<std::size_t>(at), r.design.size()) << n;
    EXPECT_GE(r.design[static_cast<std::size_t>(at)], s.radius.lo) << n;
    EXPECT_LE(r.design[static_cast<std::size_t>(at)], s.radius.hi) << n;
  }
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.outcome, Outcome::none_found);
  EXPECT_NE(r.finding.find("push across"), std::string::npos) << r.finding;
}

// Why P1P1 carries no load across its second channel there: variation 3 places c3 = c1 - ch1 n
// (n the normal of channel 2; c3 moves along it with its own radius), so just past the transition,
// before c2 reaches its wall, c1 and c3 hold the link from either side on one normal line, which
// passes the reference point at h sin(theta) (h = ch1 / 2). A rotation about that line is stopped
// only at second order (the slice there is the desired pose to the touching tolerance), and a
// force across the path through the reference point has a moment about it that nothing balances.
// The design is the one synthesis ends with on specs/push_only.json at its budget.
TEST(Synthesis, P1P1IsHeldByOnePairOnOneNormalPastTheTransition) {
  const Spec s = parse_spec(spec_text("push_only.json"), "push_only.json");
  const JointFamily& f = joint_family("P1P1", "type");
  const std::vector<DesignVariable> vars = synthesis::nominal_start(s, f).vars;  // a radius per contact
  std::vector<double> x;
  for (const DesignVariable& v : vars) {
    const std::string n = v.name();
    x.push_back(n == "ch1" ? 10.0 : n == "offset_extra" ? 0.0 : n == "start_offset_extra" ? 0.3122 : n == "radius_c2" ? 2.2548 : 2.5);
  }
  const GeometryFile g = f.make(f.synthesis_variation, f.params(s, vars, x));
  const Joint& j = g.joint;
  const double at = 1.84, h = 5.0, theta = s.theta;
  const EquilibriumResult eq = solve_equilibrium(j, Pose{at, desired_y(j, at), 0.0}, {0.0, -400.0}, 0.0, {0.0, 0.0}, 1e-7 * joint_scale(j));
  ASSERT_EQ(eq.active, 2);
  EXPECT_EQ(eq.touching[0].index, 0u);  // c1
  EXPECT_EQ(eq.touching[1].index, 2u);  // c3
  EXPECT_NEAR(dot(eq.touching[0].normal, eq.touching[1].normal), -1.0, 1e-12);
  const Vec2 n = eq.touching[0].normal;
  EXPECT_NEAR(std::fabs(cross(eq.touching[0].arm, n)), h * std::sin(theta), 1e-9);
  EXPECT_NEAR(std::fabs(cross(eq.touching[1].arm, n)), h * std::sin(theta), 1e-9);
  EXPECT_FALSE(eq.carried);
  // Held there: the slice near x turns by no more than the touching tolerance allows.
  const Evaluation ev = evaluate_exact(j);
  for (const ProfilePoint& pt : ev.profile)
    if (std::fabs(pt.x - at) < 0.2) EXPECT_LT(std::max(pt.psi_plus, -pt.psi_minus), 1e-5) << pt.x;
}

TEST(Synthesis, DeterministicForASeed) {
  Spec s = parse_spec(default_spec_text(), "d");
  s.optimizer.max_evaluations = 30;
  const SynthResult a = synthesize(s, "P2P2"), b = synthesize(s, "P2P2");
  ASSERT_EQ(a.design.size(), b.design.size());
  for (std::size_t k = 0; k < a.design.size(); ++k) EXPECT_EQ(a.design[k], b.design[k]);
}

// The schedule is the same whatever the budget, which only cuts it (issue 10, item 5): a run is the
// first part of a longer one with the same seed, so more evaluations never give a worse design.
// The budget is shared by two chains (the nominal design, then half each); at 241 and 300 each
// chain's first round (119 evaluations) is whole, and the second round begins (a new global stage,
// seed + 1, and a local stage).
TEST(Synthesis, ALargerBudgetIsNeverWorse) {
  Spec s = parse_spec(default_spec_text(), "d");
  double last = kInf;
  std::vector<std::vector<std::string>> lines;
  for (int budget : {60, 241, 300}) {
    s.optimizer.max_evaluations = budget;
    lines.emplace_back();
    const SynthResult r = synthesize(s, "P2P2", [&](const std::string& l) { lines.back().push_back(l); });
    ASSERT_TRUE(r.ok) << budget;
    EXPECT_EQ(r.evaluations, budget);
    EXPECT_LE(r.objective, last) << budget;
    last = r.objective;
  }
  // The prefix itself: the 241 and 300 runs share the first chain's first round stage for stage
  // (nominal, global, local: the same best after the same count); a budget split in proportion
  // differs there.
  ASSERT_GE(lines[1].size(), 3u);
  ASSERT_GE(lines[2].size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(lines[1][k], lines[2][k]) << k;
}

// The faces' probe (synth/search/search_chains.cpp): after each round's global stage, each
// coordinate of the best design at both ends of its range. With a third load case set (a pull back,
// a lift, a twist back), the best P2P2 has c4 at the spec's largest radius, and the three runs of
// 12,000 evaluations found 1.2545 deg, two of them a basin with c4 at its load minimum, 1.2844
// (docs/synthesis.md, "The seed table"). Seed 2 at the default budget lands in that basin without
// the probe (c4 0.61 mm, 1.2847 deg) and leaves it with it.
TEST(Synthesis, TheFacesProbeTakesARadiusToTheFarFace) {
  Spec s = parse_spec(default_spec_text(), "d");
  s.loads = {{"pull back", {-300.0, 0.0}, 0.0, {0.0, 0.0}}, {"lift", {0.0, 300.0}, 0.0, {0.0, 0.0}},
             {"twist back", {0.0, -100.0}, -1200.0, {-2.0, 0.0}}};
  s.optimizer.seed = 2;
  const SynthResult r = synthesize(s, "P2P2");
  ASSERT_TRUE(r.ok) << r.message;
  std::size_t c4 = r.design_names.size();
  for (std::size_t k = 0; k < r.design_names.size(); ++k)
    if (r.design_names[k] == "radius_c4") c4 = k;
  ASSERT_LT(c4, r.design.size());
  EXPECT_EQ(r.design[c4], s.radius.hi);
  EXPECT_LT(r.objective * kRadToDeg, 1.2545 + 0.02);
}

// The bisections toward a constraint's edge (synth/search/search_chains.cpp): at 75 deg the best
// P2P2 of specs/default.json sits where c2, at the spec's largest radius, meets its load's need,
// and a step further the design breaks the load check. The three runs of 12,000 evaluations found
// 5.013175 deg; seed 2 at the default budget stops 0.07 deg above it without the bisections
// (5.0831) and comes within 0.02 deg with them.
TEST(Synthesis, TheEdgeBisectionsReachAConstraintThatSteps) {
  Spec s = parse_spec(default_spec_text(), "d");
  s.theta = 75.0 * kDegToRad;
  s.optimizer.seed = 2;
  const SynthResult r = synthesize(s, "P2P2");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_LT(r.objective * kRadToDeg, 5.013175 + 0.02);
}

// The search rates designs with a work limit of 5,000 (search_reach_options); the result is
// re-checked with 200,000, from its geometry file as written. On the default spec the two agree
// to 1e-6 deg for both valid types, as the progress line and the table show them (the re-read
// file's numbers move the last digits: P1P1 differs by 3e-9 deg).
TEST(Synthesis, TheSearchsRatingOfTheResultIsTheReportedObjective) {
  for (const char* spec : {"default.json", "push_only.json"}) {
    const Spec s = parse_spec(spec_text(spec), spec);
    const SynthResult r = synthesize(s, "P2P2");
    ASSERT_TRUE(r.ok) << spec << ": " << r.message;
    EXPECT_NEAR(r.search_objective * kRadToDeg, r.objective * kRadToDeg, 1e-6) << spec;
    EXPECT_TRUE(r.reach.tight) << spec;
  }
}

// Issue 10, item 5: the default budget's result is within 0.02 deg of what four times the budget
// finds with the same seed (the load-relative radii, the DYCORS stage and the two chains; with
// crs2, radii in mm and one chain, 120 evaluations read 1.380 deg here, against 1.216 at 500).
TEST(Synthesis, TheDefaultBudgetIsNearALargerOnes) {
  Spec s = parse_spec(default_spec_text(), "d");
  ASSERT_EQ(s.optimizer.max_evaluations, 240);
  const SynthResult small = synthesize(s, "P2P2");
  s.optimizer.max_evaluations = 960;
  const SynthResult large = synthesize(s, "P2P2");
  ASSERT_TRUE(small.ok && large.ok);
  EXPECT_LE(large.objective, small.objective);
  EXPECT_LT((small.objective - large.objective) * kRadToDeg, 0.02) << small.objective * kRadToDeg << " " << large.objective * kRadToDeg;
}

// Two chains share the budget; the better one's design is the result. P2P2 on push_only.json at
// 120 evaluations: the two chains end apart, and its value is the
// result's (read from each chain's last progress line, 4 decimals).
TEST(Synthesis, TheBetterChainIsKept) {
  Spec s = parse_spec(spec_text("push_only.json"), "push_only.json");
  s.optimizer.max_evaluations = 120;
  std::vector<std::string> lines;
  const SynthResult r = synthesize(s, "P2P2", [&](const std::string& l) { lines.push_back(l); });
  ASSERT_TRUE(r.ok) << r.message;
  double last[2] = {kInf, kInf};
  for (const std::string& l : lines)
    for (int c = 0; c < 2; ++c)
      if (l.rfind("P2P2: chain " + std::to_string(c + 1) + ": ", 0) == 0 && l.find("<= ") != std::string::npos)
        last[c] = std::stod(l.substr(l.find("<= ") + 3));
  ASSERT_LT(last[0], kInf);
  ASSERT_LT(last[1], kInf);
  EXPECT_NE(last[0], last[1]);
  EXPECT_NEAR(r.search_objective * kRadToDeg, std::min(last[0], last[1]), 1e-4);
  EXPECT_EQ(lines.back().find("P2P2: re-evaluated"), 0u);
  const std::string winner = last[1] < last[0] ? "2" : "1";
  EXPECT_NE(std::find(lines.begin(), lines.end(), "P2P2: the better chain: " + winner), lines.end());
}

TEST(Synthesis, AnImpossibleLoadIsAnError) {
  Spec s = parse_spec(default_spec_text(), "d");
  s.optimizer.max_evaluations = 15;
  s.loads[0].force = {0.0, -1e7};  // needs a radius far above the spec's 2.5 mm
  const SynthResult r = synthesize(s, "P2P2");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find(">= its load-derived minimum"), std::string::npos) << r.message;
}

// Compare (issue 5): the valid type with the least rotation is recommended, an invalid one says
// what it breaks, and the JSON list carries the contract's fields.
TEST(Compare, RecommendsTheValidTypeWithLeastRotation) {
  Spec s = parse_spec(default_spec_text(), "d");
  s.optimizer.max_evaluations = 20;
  std::vector<SynthResult> results = {synthesize(s, "P1P2"), synthesize(s, "P2P2")};
  const std::vector<ComparisonRow> rows = compare_types(s, results);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_FALSE(rows[0].valid);  // P1P2 escapes, and the "twist" case is not carried
  // Issue 27, item 4: the finding in words, not the check's name.
  EXPECT_NE(rows[0].reason.find("no valid design found: "), std::string::npos) << rows[0].reason;
  EXPECT_NE(rows[0].reason.find("cannot carry load case \"twist\""), std::string::npos) << rows[0].reason;
  EXPECT_EQ(rows[0].reason.find("every load case carried"), std::string::npos) << rows[0].reason;
  EXPECT_EQ(rows[0].outcome, "no valid design found");
  EXPECT_TRUE(rows[1].valid);
  EXPECT_TRUE(rows[1].recommended);
  const nlohmann::json j = comparison_json(rows);
  for (const char* k : {"type", "valid", "max_undesired_rotation_deg", "recommended"}) EXPECT_TRUE(j[1].contains(k)) << k;
  EXPECT_LE(rows[1].peak_pressure, rows[1].allowable_pressure * (1 + 1e-9));
}

// The recommendation rule on made-up results: least rotation wins; within 5%, fewer contacts.
TEST(Compare, RankingRule) {
  Spec s = parse_spec(default_spec_text(), "d");
  auto fake = [](const std::string& type, double rot_deg, int contacts) {
    SynthResult r;
    r.type = type;
    r.ok = true;
    r.objective = rot_deg * kDeg;  // a valid design's objective is its rotation, max(slice, reachable upper)
    r.eval.max_rotation = r.measures.slice = 0.8 * rot_deg * kDeg;
    r.measures.reachable_upper = rot_deg * kDeg;
    for (int i = 0; i < contacts; ++i) r.geometry.joint.contacts.push_back({"c", {double(i), 0.0}, 0.5});
    r.loads.contacts.resize(contacts);
    return r;
  };
  auto best = [&](const std::vector<SynthResult>& rs) {
    for (const ComparisonRow& row : compare_types(s, rs))
      if (row.recommended) return row.type;
    return std::string("none");
  };
  EXPECT_EQ(best({fake("P1P1", 3.0, 3), fake("P2P2", 2.0, 4)}), "P2P2");
  EXPECT_EQ(best({fake("P1P1", 1.0, 3), fake("P2P2", 2.0, 4)}), "P1P1");
  EXPECT_EQ(best({fake("P2P2", 2.0, 4), fake("P1P1", 2.05, 3)}), "P1P1");  // within 5%: fewer contacts
  SynthResult bad = fake("P1P2", 0.5, 5);
  bad.ok = false;
  EXPECT_EQ(best({bad, fake("P2P2", 2.0, 4)}), "P2P2");  // an invalid type is never recommended
  // The table gives an invalid design's rotation, not its penalised objective.
  bad.objective = 10.0 + 0.5 * kDeg;
  EXPECT_NEAR(compare_types(s, {bad}).front().rotation_deg, 0.5, 1e-12);
}

// Which checks are active (within 1% of their bound) is read from the check's kind, not guessed
// from its numbers: a radius of exactly 1 mm at a bound of 1 mm is active, a condition never is.
TEST(Compare, ActiveConstraintsAreQuantitiesEvenAtOne) {
  Spec s = parse_spec(default_spec_text(), "d");
  SynthResult r;
  r.type = "P2P2";
  r.ok = true;
  r.geometry.joint.contacts.push_back({"c1", {0.0, 0.0}, 1.0});
  r.loads.contacts.resize(1);
  r.constraints = {contact_check("radius", "c1", ">= the spec's minimum [mm]", 1.0, ">=", 1.0),
                   holds("every load case carried", true)};
  const std::vector<ComparisonRow> rows = compare_types(s, {r});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].active, std::vector<std::string>{"radius of c1 >= the spec's minimum [mm]"});
}

namespace {
// A toy family defined in this file alone: a straight slot of center-line spacing ch1 with three
// contacts touching its walls (zero play), two above and one below, as a P2 pair. It registers
// through the same call a new joint type would use (docs/architecture.md).
JointFamily toy_slot_family() {
  JointFamily f;
  f.name = "TOY-SLOT";
  f.description = "a test's straight P2 slot";
  f.variations = {{1, true, "a zero-play P2 pair"}};
  f.pair1_needs = 3;
  f.pair2_needs = 3;
  f.make = [](int, const JointParams& p) {
    GeometryFile g;
    const double h = 0.5 * p.ch1, r = p.radius, far = 20.0 * p.ch1;
    g.joint.theta = p.theta;
    g.joint.walls = {Wall{{{-far, h + r}, {far, h + r}, {far, h + r + far}, {-far, h + r + far}}, true},
                     Wall{{{-far, -h - r - far}, {far, -h - r - far}, {far, -h - r}, {-far, -h - r}}, true}};
    g.joint.contacts = {{"c1", {-p.ch1, h}, r}, {"c2", {p.ch1, h}, r}, {"c3", {0.0, -h}, r}};
    g.joint.window = Interval{-p.ch1, 0.0};
    g.generator = {{"type", "TOY-SLOT"}, {"variation", 1}};
    return g;
  };
  f.synthesis_variation = 1;
  f.synthesis_contacts = 3;
  f.design = [](const Spec& s) {
    std::vector<DesignVariable> v;
    add_if_free(v, DesignKind::ch1, s.ch1, s.ch1.lo);
    add_if_free(v, DesignKind::radius, s.radius, s.radius.lo);
    return v;
  };
  f.params = [](const Spec& s, const std::vector<DesignVariable>& v, const std::vector<double>& x) {
    return design_point(s, v, x, 3).params;
  };
  f.constraints = [](const Spec&, const JointParams& p) {
    return std::vector<ConstraintCheck>{check("toy: ch1 >= 4 radius [mm]", p.ch1, ">=", 4.0 * p.radius)};
  };
  f.recommendation_note = "the toy slot has no second direction";
  return f;
}
}  // namespace

TEST(Registry, AFamilyRegisteredFromATestIsSpecifiedSynthesizedAndCompared) {
  static const JointFamily& toy = register_family(toy_slot_family());
  EXPECT_THROW(register_family(toy_slot_family()), std::invalid_argument);  // a name once
  // The spec validator reads the registry: the toy is a type a spec may ask for.
  std::string text = default_spec_text();
  text.replace(text.find("\"types\": [\"P1P1\", \"P1P2\", \"P2P2\"]"), 33, "\"types\": [\"TOY-SLOT\", \"P2P2\"]");
  Spec s = parse_spec(text, "toy.json");
  ASSERT_EQ(s.types, (std::vector<std::string>{"TOY-SLOT", "P2P2"}));
  s.optimizer.max_evaluations = 30;
  const SynthResult r = synthesize(s, toy.name);
  EXPECT_EQ(r.type, "TOY-SLOT");
  // Its design vector is the toy's (its common radius split per contact before the search).
  EXPECT_EQ(r.design_names, (std::vector<std::string>{"ch1", "radius_c1", "radius_c2", "radius_c3"}));
  // Its own constraint is checked, on the result's parameters.
  const auto own = std::find_if(r.constraints.begin(), r.constraints.end(), [](const ConstraintCheck& c) { return c.name.rfind("toy:", 0) == 0; });
  ASSERT_NE(own, r.constraints.end());
  EXPECT_DOUBLE_EQ(own->value, r.design[0]);
  ASSERT_TRUE(r.ok) << r.message;
  // Zero play, two contacts on one wall and one on the other: the link cannot turn (closed form 0).
  EXPECT_LT(r.eval.max_rotation, 1e-6);
  // Compare reads its redundancy and note from the registry: 3 contacts is what a P2 pair needs.
  const std::vector<ComparisonRow> rows = compare_types(s, {r});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_FALSE(rows[0].redundant);
  EXPECT_NE(rows[0].reason.find("the toy slot has no second direction"), std::string::npos) << rows[0].reason;
  // Unknown or unsynthesizable names are refused with the registry's list.
  EXPECT_THROW(synthesize(s, "P2P1"), InputError);
  EXPECT_THROW(synthesize(s, "NOPE"), InputError);
}

// Issue 27, item 3: P2P2 needs sin(2 theta)/2 < ch1/ch2 < tan(theta) (Eq. 5.1 and the channel-2
// condition); over the spec's box ch1/ch2 spans [ch1.lo / ch2.hi, ch1.hi / ch2.lo]. At theta 30 deg
// with ch1 in [10, 16] and ch2 in [8, 10] it is at least 1 > tan 30 = 0.577: proved impossible with
// no search, the advice exact; with ch2.max as advised a design exists and meets Eq. 5.1.
TEST(Synthesis, NoDesignExistsIsProvedWhenEq51FailsOverTheBox) {
  Spec s = parse_spec(default_spec_text(), "d");
  s.theta = 30.0 * kDegToRad;
  s.ch1 = {10.0, 16.0};
  s.ch2 = {8.0, 10.0};
  s.optimizer.max_evaluations = 20;
  const SynthResult r = synthesize(s, "P2P2");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.outcome, Outcome::none_exists);
  EXPECT_EQ(r.evaluations, 0);
  EXPECT_NE(r.finding.find("Eq. 5.1 needs ch1/ch2 < tan(theta) = 0.57735"), std::string::npos) << r.finding;
  const Advice* ch2 = advice_for(r, "channels.ch2.max");
  ASSERT_NE(ch2, nullptr);
  // ch1.lo / ch2.max at the middle of (sin(2 theta)/2, tan(theta)) = (0.433, 0.577), rounded up.
  EXPECT_EQ(ch2->to, round_up3(10.0 / (0.25 * std::sin(2.0 * s.theta) + 0.5 * std::tan(s.theta))));
  EXPECT_GT(ch2->to, 10.0 / std::tan(s.theta));  // 17.32: Eq. 5.1's own edge
  Spec at_bound = s;
  at_bound.ch2.hi = 10.0 / std::tan(s.theta) * (1.0 - 1e-9);
  EXPECT_EQ(synthesize(at_bound, "P2P2").outcome, Outcome::none_exists);
  Spec advised = s;
  advised.ch2.hi = ch2->to;
  // The region is a corner of the box (ch1 < 11.4 mm, ch2 > 17.3 mm): the nominal design starts
  // there (feasibility first), so the 20 evaluations find a design meeting Eq. 5.1.
  const SynthResult ok = synthesize(advised, "P2P2");
  EXPECT_NE(ok.outcome, Outcome::none_exists);
  for (const ConstraintCheck& c : ok.constraints)
    if (c.id == "eq_5_1") EXPECT_TRUE(c.satisfied) << c.value << " " << c.bound;
}

// Issue 27, items 3 and 4: 1 mm plates cannot carry the default loads on pins of at most 2.5 mm
// (Hertz line contact: the radius needed falls as 1 / thickness). The status names the finding,
// and the advice, re-checked on the design found, is the thickness that makes every radius meet
// its minimum: thickness * max(need / radius) with the 0.1% margin, rounded up to 3 digits.
TEST(Synthesis, NoDesignFoundSaysWhatBreaksAndAdvisesAReCheckedChange) {
  Spec s = parse_spec(default_spec_text(), "d");
  s.thickness = 1.0;
  s.optimizer.max_evaluations = 30;
  const SynthResult r = synthesize(s, "P2P2");
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.outcome, Outcome::none_found);
  EXPECT_EQ(r.finding.find("c"), 0u) << r.finding;
  EXPECT_NE(r.finding.find("too small for its load"), std::string::npos) << r.finding;
  double need = 1.0;
  for (const ConstraintCheck& c : r.constraints)
    if (c.id == "load_radius" && !c.satisfied) need = std::max(need, c.bound / c.value);
  const Advice* t = advice_for(r, "thickness");
  ASSERT_NE(t, nullptr) << "advice: " << r.advice.size();
  EXPECT_TRUE(t->verified);
  EXPECT_EQ(t->to, round_up3(need * 1.001));
  EXPECT_GT(t->to, need);
}

// Issue 27, item 3: a size limit no P2P2 can meet, proved over the box. c1 and c2 sit across
// channel 1 with their centers ch1 apart, so the contacts' extent is at least ch1 + 2 r: 10 + 2 x
// 0.5 = 11 mm against max_size 10.5 is no design, with no search; max_size 11 admits the least one.
TEST(Synthesis, NoDesignExistsIsProvedWhenTheSizeLimitCannotHoldTheChannel) {
  Spec s = parse_spec(default_spec_text(), "d");
  s.max_size = 10.5;
  s.optimizer.max_evaluations = 20;
  const SynthResult r = synthesize(s, "P2P2");
  EXPECT_EQ(r.outcome, Outcome::none_exists);
  EXPECT_EQ(r.evaluations, 0);
  EXPECT_NE(r.finding.find("at least ch1 + 2 radius = 11 mm"), std::string::npos) << r.finding;
  const Advice* size = advice_for(r, "max_size");
  ASSERT_NE(size, nullptr);
  EXPECT_EQ(size->to, 11.0);
  // Every design the search makes has at least that extent (the bound is a bound).
  Spec roomy = s;
  roomy.max_size = 60.0;
  const SynthResult ok = synthesize(roomy, "P2P2");
  for (const ConstraintCheck& c : ok.constraints)
    if (c.id == "extent") EXPECT_GE(c.value, 11.0);
  Spec at = s;
  at.max_size = 11.0;
  EXPECT_NE(synthesize(at, "P2P2").outcome, Outcome::none_exists);
}

// A design whose reachable bracket is still open to the limit when the work limit stops it is not
// valid ("may escape"): valid, its objective would read the 45 deg limit (the shape table's P1P1
// with capsules at 45 deg did, before). Escapes proved or a slice at the limit: "escapes" alone.
TEST(Synthesis, ADesignThatMayEscapeIsNotValid) {
  using vj::synthesis::path_checks;
  Evaluation ev;
  ReachResult open;
  open.may_escape = true;
  auto failed = [](const std::vector<ConstraintCheck>& checks) {
    std::vector<std::string> ids;
    for (const ConstraintCheck& c : checks)
      if (!c.satisfied) ids.push_back(c.id);
    return ids;
  };
  EXPECT_EQ(failed(path_checks(ev, open)), std::vector<std::string>{"may_escape"});
  ReachResult decided;
  EXPECT_TRUE(failed(path_checks(ev, decided)).empty());
  ReachResult escapes;
  escapes.escapes = true;
  EXPECT_EQ(failed(path_checks(ev, escapes)), std::vector<std::string>{"escapes"});
  ev.rotation_unbounded = true;
  EXPECT_EQ(failed(path_checks(ev, open)), std::vector<std::string>{"escapes"});
  ev.rotation_unbounded = false;
  ev.blocked = true;
  EXPECT_EQ(failed(path_checks(ev, decided)), std::vector<std::string>{"blocked"});
}
