// Synthesis's load-relative radii (synth/search/load_relative_radii.hpp): at u = 0 each radius is
// its own load-derived minimum (with the margin), as a fixed point of the loads it makes; at u = 1
// the spec's maximum; search() inverts design().
#include <gtest/gtest.h>

#include <cmath>

#include "objectives/evaluate.hpp"
#include "synth/joints/registry.hpp"
#include "synth/search/load_relative_radii.hpp"
#include "synth/search/synthesis_steps.hpp"
#include "synth/spec_file/read_spec.hpp"

using namespace vj;

namespace {

struct Fixture {
  Spec spec = read_spec_file(VJ_SPECS "/default.json");
  const JointFamily& family = joint_family("P2P2", "type");
  std::vector<DesignVariable> vars = family.design(spec);
  LoadRelativeRadii radii{spec, family, vars};
  std::vector<double> nominal;  // the family's nominal design vector
  Evaluation profile;           // its slice evaluation
  LoadReport loads;

  Fixture() {
    for (const DesignVariable& v : vars) nominal.push_back(v.nominal);
    const GeometryFile g = family.make(family.synthesis_variation, family.params(spec, vars, nominal));
    EvalOptions eo;
    eo.refine_translation = false;
    profile = evaluate_exact(g.joint, eo);
    loads = analyse_loads(g.joint, spec, &profile);
  }
  LoadReport loads_at(const std::vector<double>& x) const {
    const GeometryFile g = family.make(family.synthesis_variation, family.params(spec, vars, x));
    return analyse_loads(g.joint, spec, &profile);
  }
};

}  // namespace

TEST(LoadRelativeRadii, TheBoxIsUnitForRadiiAndTheRangeOtherwise) {
  Fixture f;
  std::vector<double> lo, hi;
  f.radii.box(lo, hi);
  ASSERT_EQ(lo.size(), f.vars.size());
  for (std::size_t k = 0; k < f.vars.size(); ++k) {
    EXPECT_EQ(lo[k], f.radii.is_radius(k) ? 0.0 : f.vars[k].lo);
    EXPECT_EQ(hi[k], f.radii.is_radius(k) ? 1.0 : f.vars[k].hi);
  }
}

// At u = 0 each radius equals the margin times the minimum its own loads need (or the spec's
// minimum, where that is larger): the placement is a fixed point, to 1e-9 mm. The loads move as
// the radii do (the centers move), so one placement from the nominal's minima is not one.
TEST(LoadRelativeRadii, AtTheFaceEachRadiusIsItsOwnMinimum) {
  Fixture f;
  std::vector<double> lo, hi;
  f.radii.box(lo, hi);
  std::vector<double> u = f.nominal;
  for (std::size_t k = 0; k < u.size(); ++k)
    if (f.radii.is_radius(k)) u[k] = 0.0;
  u[0] = f.vars[0].hi;  // ch1 at its largest, away from the nominal
  const std::vector<double> m0 = f.radii.minima(f.loads);
  const std::vector<double> x = f.radii.design(u, m0, f.profile);
  const std::vector<double> m = f.radii.minima(f.loads_at(x));
  bool moved = false;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!f.radii.is_radius(k)) {
      EXPECT_EQ(x[k], u[k]);
      continue;
    }
    EXPECT_NEAR(x[k], m[k], 1e-9) << f.vars[k].name();
    moved = moved || std::fabs(m[k] - m0[k]) > 1e-6;
  }
  EXPECT_TRUE(moved) << "the test needs minima that move with the design";
  EXPECT_FALSE(f.radii.short_of_load(x, f.loads_at(x)));
}

TEST(LoadRelativeRadii, AtTheFarFaceTheSpecsMaximumAndSearchInvertsDesign) {
  Fixture f;
  std::vector<double> u = f.nominal;
  const double shares[] = {1.0, 0.25, 0.5, 0.8};
  int i = 0;
  for (std::size_t k = 0; k < u.size(); ++k)
    if (f.radii.is_radius(k)) u[k] = shares[i++ % 4];
  const std::vector<double> x = f.radii.design(u, f.radii.minima(f.loads), f.profile);
  const std::vector<double> m = f.radii.minima(f.loads_at(x));
  const std::vector<double> back = f.radii.search(x, m);
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (f.radii.is_radius(k) && u[k] == 1.0) EXPECT_EQ(x[k], f.vars[k].hi);
    EXPECT_NEAR(back[k], u[k], 1e-8) << f.vars[k].name();
  }
}

// A radius below its minimum is short of load; at the spec's maximum it is not (nothing to gain).
TEST(LoadRelativeRadii, ShortOfLoad) {
  Fixture f;
  std::vector<double> x = f.nominal;
  for (std::size_t j = 0; j < x.size(); ++j)  // every radius at its minimum in f.loads
    if (f.radii.is_radius(j)) x[j] = f.loads.contacts[static_cast<std::size_t>(f.vars[j].contact)].min_radius;
  EXPECT_FALSE(f.radii.short_of_load(x, f.loads));
  std::size_t k = 0;
  while (!f.radii.is_radius(k)) ++k;
  const int c = f.vars[k].contact;
  x[k] = 0.5 * f.loads.contacts[static_cast<std::size_t>(c)].min_radius;
  EXPECT_TRUE(f.radii.short_of_load(x, f.loads));
  x[k] = f.loads.contacts[static_cast<std::size_t>(c)].min_radius;
  EXPECT_FALSE(f.radii.short_of_load(x, f.loads));
}

// Passes that do not settle go on upward only, so the design they end with meets its own loads.
// P1P1 on specs/default.json: the load moves between c2 and c3 as their radii change, and the
// minima swapped back and forth through every pass (each pass a radius 0.89 mm from the last);
// ended on one of the two, a radius fell short of what the other needs. Every design of a small
// grid over the search box ends with no radius short of its load.
TEST(LoadRelativeRadii, PassesThatDoNotSettleEndMeetingTheirOwnLoads) {
  const Spec spec = read_spec_file(VJ_SPECS "/default.json");
  const JointFamily& family = joint_family("P1P1", "type");
  const synthesis::Start start = synthesis::nominal_start(spec, family);
  const LoadRelativeRadii radii(spec, family, start.vars);
  std::vector<double> lo, hi;
  radii.box(lo, hi);
  const std::vector<double> m0 = radii.minima(start.nominal.loads);
  int cycled = 0;
  for (const double share : {0.0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1.0}) {
    std::vector<double> u(lo.size());
    for (std::size_t k = 0; k < u.size(); ++k) u[k] = lo[k] + share * (hi[k] - lo[k]);
    const std::vector<double> x = radii.design(u, m0, start.nominal.eval);
    const GeometryFile g = family.make(family.synthesis_variation, family.params(spec, start.vars, x));
    const LoadReport own = analyse_loads(g.joint, spec, &start.nominal.eval);
    EXPECT_FALSE(radii.short_of_load(x, own)) << "share " << share;
    // Whether this one cycled: it is not u's placement from its own minima (it stands above it).
    const std::vector<double> back = radii.search(x, radii.minima(own));
    for (std::size_t k = 0; k < x.size(); ++k)
      if (std::fabs(back[k] - u[k]) > 1e-3) { ++cycled; break; }
  }
  EXPECT_GT(cycled, 0) << "the test needs designs whose passes do not settle";
}
