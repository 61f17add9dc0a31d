// synthesize()'s steps, each alone (synth/search/synthesis_steps.hpp; issue 25, item 5): the
// certificate, the nominal start, the search, the re-check from the file and the explanation of a
// failure, each against what it promises.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "objectives/evaluate.hpp"
#include "synth/joints/registry.hpp"
#include "synth/search/load_relative_radii.hpp"
#include "synth/search/synthesis_steps.hpp"
#include "synth/spec_file/read_spec.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::synthesis;
using namespace vj::test;

namespace {
Spec default_spec() {
  std::ifstream in(std::string(VJ_SPECS) + "/default.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_spec(ss.str(), "default.json");
}
// Eq. 5.1 cannot hold anywhere in this box: ch1 / ch2 >= 1 > tan(30 deg).
Spec eq51_impossible() {
  Spec s = default_spec();
  s.theta = 30.0 * kDeg;
  s.ch1 = {10.0, 16.0};
  s.ch2 = {8.0, 10.0};
  return s;
}
}  // namespace

// Step 1. Only a family's own certificate proves there is no design: P2P2's Eq. 5.1 over the box,
// said with its numbers; none on the default spec, and none from a family that has no certificate.
TEST(SynthesisSteps, NoDesignIsProvedOnlyByTheFamilysCertificate) {
  const JointFamily& p2p2 = joint_family("P2P2", "type");
  const JointFamily& p1p1 = joint_family("P1P1", "type");
  EXPECT_FALSE(proved_impossible(default_spec(), p2p2).has_value());
  const std::optional<NoDesign> none = proved_impossible(eq51_impossible(), p2p2);
  ASSERT_TRUE(none.has_value());
  EXPECT_NE(none->reason.find("Eq. 5.1"), std::string::npos) << none->reason;
  EXPECT_FALSE(none->advice.empty());
  ASSERT_FALSE(p1p1.no_design);
  EXPECT_FALSE(proved_impossible(eq51_impossible(), p1p1).has_value());
}

// Step 2. The start: every radius equal (the largest contact's need), at least the load-derived
// minimum of every contact at the start's own geometry and within 1% of it; rated once, as
// assess() rates the same design (the rating is a function of the design).
TEST(SynthesisSteps, TheNominalStartSizesEveryRadiusForItsLoadAndIsRatedAsItsDesign) {
  const Spec s = default_spec();
  for (const char* type : {"P2P2", "P1P1"}) {
    const JointFamily& f = joint_family(type, "type");
    const Start st = nominal_start(s, f);
    ASSERT_EQ(st.vars.size(), st.x.size()) << type;
    const JointParams p = f.params(s, st.vars, st.x);
    double need = 0.0;
    for (const ContactLoad& c : loads_of(s, f, p).contacts) need = std::max(need, c.min_radius);
    ASSERT_GT(need, 0.0) << type;
    const LoadRelativeRadii radii(s, f, st.vars);
    int n = 0;
    for (std::size_t k = 0; k < st.vars.size(); ++k) {
      if (!radii.is_radius(k)) continue;
      ++n;
      EXPECT_GE(st.x[k], need) << type << " " << st.vars[k].name();
      EXPECT_LE(st.x[k], 1.01 * need) << type << " " << st.vars[k].name();
    }
    EXPECT_EQ(n, f.synthesis_contacts) << type << ": a radius per contact";
    double first = -1.0;
    for (std::size_t k = 0; k < st.vars.size(); ++k)
      if (radii.is_radius(k)) {
        if (first < 0.0) first = st.x[k];
        EXPECT_EQ(st.x[k], first) << type << ": all radii start equal";
      }
    const Assessment again = assess(s, f, p, Depth::nominal, kInf);
    EXPECT_EQ(again.trial.value, st.nominal.trial.value) << type;
    EXPECT_EQ(again.trial.violation, st.nominal.trial.violation) << type;
  }
}

// Step 3. The search never returns worse than the start, spends no more than the budget (the
// nominal counted), and gives the same design for the same seed.
TEST(SynthesisSteps, TheSearchIsNeverWorseThanItsStartWithinItsBudgetAndRepeatable) {
  Spec s = default_spec();
  s.optimizer.max_evaluations = 40;
  const JointFamily& f = joint_family("P2P2", "type");
  const Start st = nominal_start(s, f);
  int evaluations = 1, again_evaluations = 1;
  std::vector<std::string> lines;
  const Chain c = search_chains(s, f, st, evaluations, [&](const std::string& l) { lines.push_back(l); });
  EXPECT_FALSE(better(st.nominal.trial, c.best));
  EXPECT_LE(evaluations, s.optimizer.max_evaluations);
  EXPECT_GT(evaluations, 1);
  EXPECT_EQ(lines.back().rfind("the better chain: ", 0), 0u) << lines.back();
  const Chain again = search_chains(s, f, st, again_evaluations, [](const std::string&) {});
  EXPECT_EQ(again.best_x, c.best_x);
  EXPECT_EQ(again_evaluations, evaluations);
}

// Step 4. The re-check rates the design as read back from its geometry file: the objective is
// the larger of the file's slice measure and its reachable bound, computed here on their own. A
// design that cannot be built is said so, and nothing else.
TEST(SynthesisSteps, TheRecheckRatesTheFileAsReadBackAndSaysWhatCannotBeBuilt) {
  const Spec s = default_spec();
  const JointFamily& f = joint_family("P2P2", "type");
  const Start st = nominal_start(s, f);
  SynthResult res;
  res.type = "P2P2";
  Assessment a;
  std::optional<GeometryFile> zero_play;
  ASSERT_TRUE(recheck(s, f, f.params(s, st.vars, st.x), res, a, zero_play));
  const Evaluation ev = evaluate_exact(res.geometry.joint);
  const ReachResult rr = reachable_rotation(res.geometry.joint, ev, synthesis_reach_options());
  EXPECT_EQ(res.objective, std::max(ev.max_rotation, combine_measures(res.geometry.joint, ev, rr).reachable_upper));
  EXPECT_EQ(res.geometry.length_unit, "mm");
  EXPECT_FALSE(zero_play.has_value());  // no play: no twin
  EXPECT_EQ(res.ok, a.trial.feasible());

  JointParams unbuildable = f.params(s, st.vars, st.x);
  unbuildable.radii = {1.0, 1.0};  // P2P2 has four contacts: its generator refuses two radii
  SynthResult bad;
  Assessment b;
  EXPECT_FALSE(recheck(s, f, unbuildable, bad, b, zero_play));
  EXPECT_EQ(bad.outcome, Outcome::cannot_be_built);
  EXPECT_FALSE(bad.buildable);
  ASSERT_EQ(bad.constraints.size(), 1u);
  EXPECT_EQ(bad.constraints[0].name.rfind("can be built: ", 0), 0u) << bad.constraints[0].name;
}

// Step 5. A design that breaks checks: one finding a broken check, in its words, and advice only
// where a change was re-checked on the design (1 mm plates cannot carry the default loads).
TEST(SynthesisSteps, AFailureIsExplainedByEveryBrokenCheckAndReCheckedAdvice) {
  Spec s = default_spec();
  s.thickness = 1.0;
  const JointFamily& f = joint_family("P2P2", "type");
  const Start st = nominal_start(s, f);
  ASSERT_FALSE(st.nominal.trial.feasible());
  SynthResult res;
  explain_none_found(s, f, st, st.x, st.nominal, res);
  EXPECT_EQ(res.outcome, Outcome::none_found);
  std::vector<std::string> broken;
  for (const ConstraintCheck& c : st.nominal.checks)
    if (!c.satisfied) broken.push_back(finding_words(c));
  EXPECT_EQ(res.findings, broken);
  EXPECT_NE(res.finding.find("too small for its load"), std::string::npos) << res.finding;
  ASSERT_FALSE(res.advice.empty());
  for (const Advice& ad : res.advice) EXPECT_TRUE(ad.verified) << ad.words;
  EXPECT_NE(violated_words(st.nominal.checks).find("violated: "), std::string::npos);
}

// Step 5, a pin the spec's range cannot make large enough: at theta 80 deg the default loads need
// c1 and c2 above the spec's 2.5 mm, and the advice names radius.max with the number. Taken as
// advised, synthesis (the same budget and seed) then finds a valid design: the advice is checked
// by the run a designer would make, not only on the regrown design it was verified on.
TEST(SynthesisSteps, APinTheRangeCannotMakeLargeEnoughIsAdvisedALargerRadiusMax) {
  Spec s = default_spec();
  s.theta = 80.0 * kDeg;
  const SynthResult r = synthesize(s, "P2P2");
  ASSERT_FALSE(r.ok);
  ASSERT_EQ(r.outcome, Outcome::none_found);
  EXPECT_NE(r.finding.find("too small for its load (radius 2.5 mm"), std::string::npos) << r.finding;
  const Advice* radius = nullptr;
  for (const Advice& ad : r.advice)
    if (ad.field == "radius.max") radius = &ad;
  ASSERT_NE(radius, nullptr) << "advice: " << r.advice.size();
  EXPECT_TRUE(radius->verified);
  EXPECT_EQ(radius->from, 2.5);
  EXPECT_GT(radius->to, 2.5);
  Spec advised = s;
  advised.radius.hi = radius->to;
  const SynthResult again = synthesize(advised, "P2P2");
  EXPECT_TRUE(again.ok) << again.message;
}
