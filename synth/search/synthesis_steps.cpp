#include "synth/search/synthesis_steps.hpp"

#include <algorithm>
#include <cmath>

#include "objectives/evaluate.hpp"
#include "synth/io/input_error.hpp"
#include "synth/search/advice.hpp"
#include "synth/search/load_relative_radii.hpp"

namespace vj::synthesis {

// Step 1. See synthesis_steps.hpp.
std::optional<NoDesign> proved_impossible(const Spec& spec, const JointFamily& family) {
  if (!family.no_design) return std::nullopt;
  return family.no_design(spec);
}

// Step 2. See synthesis_steps.hpp.
Start nominal_start(const Spec& spec, const JointFamily& family) {
  Start start;
  start.vars = family.design(spec);
  const LoadRelativeRadii radii(spec, family, start.vars);
  auto params = [&](const std::vector<double>& x) { return family.params(spec, start.vars, x); };
  for (const DesignVariable& v : start.vars) start.x.push_back(v.nominal);
  for (int pass = 0; pass < 6; ++pass) {
    const LoadReport lr = loads_of(spec, family, params(start.x));
    double need = 0.0;
    for (const ContactLoad& c : lr.contacts) need = std::max(need, c.min_radius);
    for (std::size_t k = 0; k < start.vars.size(); ++k)
      if (radii.is_radius(k)) start.x[k] = std::clamp(LoadRelativeRadii::kMargin * need, start.vars[k].lo, start.vars[k].hi);
  }
  // The search has a radius per contact (a family's common radius is split, each at the common
  // value: the same design). In load-relative coordinates the per-contact search from the start
  // beat the common radius searched first and split in a last polish (P1P1 on specs/default.json:
  // a valid design at 120 evaluations, where the common radius never carried the twist).
  split_common_radius(start.vars, start.x, family.synthesis_contacts);
  // The nominal design is assessed once: its rating seeds every chain's best (so the result is
  // never worse), its checks say what it breaks, and its profile and loads start the placement of
  // every searched design's radii.
  start.nominal = assess(spec, family, params(start.x), Depth::nominal, kInf);
  return start;
}

// Step 4. See synthesis_steps.hpp.
bool recheck(const Spec& spec, const JointFamily& family, const JointParams& p, SynthResult& res, Assessment& a,
             std::optional<GeometryFile>& zero_play) {
  GeometryFile g;
  try {
    g = family.make(family.synthesis_variation, p);
  } catch (const InputError& e) {
    res.status = "error: cannot be built for this spec";
    res.outcome = Outcome::cannot_be_built;
    res.buildable = false;
    res.message = e.what();
    res.constraints = {holds(std::string("can be built: ") + e.what(), false)};
    return false;
  }
  g.length_unit = "mm";  // the spec's unit
  g = parse_geometry(geometry_to_json(g).dump(), res.type + "/geometry.json");
  res.geometry = g;
  a = assess_geometry(spec, family, p, g, Depth::full, kInf);
  res.eval = std::move(a.eval);
  res.reach = std::move(a.reach);
  res.loads = std::move(a.loads);
  res.measures = combine_measures(g.joint, res.eval, res.reach);
  res.clearance = spec.clearance;
  res.clearance2 = spec.clearance2.value_or(spec.clearance);
  res.zero_clearance_slice = res.eval.max_rotation;
  if (p.has_play()) {
    // What the play costs: the same design made with none, its slice measure.
    JointParams tight = p;
    tight.clearance = 0.0;
    tight.clearance2.reset();
    zero_play = family.make(family.synthesis_variation, tight);
    res.zero_clearance_slice = evaluate_exact(zero_play->joint).max_rotation;
  }
  res.objective = a.trial.value;
  res.objective_name = a.objective_name;
  res.objective_addend = a.objective_addend;
  res.addend_name = a.addend_name;
  res.constraints = a.checks;
  res.ok = a.trial.feasible();
  res.least_violation = a.trial.violation;
  return true;
}

// Step 5. See synthesis_steps.hpp.
void explain_none_found(const Spec& spec, const JointFamily& family, const Start& start, const std::vector<double>& x,
                        const Assessment& a, SynthResult& res) {
  res.outcome = Outcome::none_found;
  for (const ConstraintCheck& c : a.checks)
    if (!c.satisfied) res.findings.push_back(finding_words(c));
  for (const std::string& f : res.findings) res.finding += (res.finding.empty() ? "" : "; ") + f;
  auto valid = [&](const Spec& changed, const std::vector<DesignVariable>& vars, const std::vector<double>& design) {
    try {
      const JointParams q = family.params(changed, vars, design);
      const GeometryFile g2 = family.make(family.synthesis_variation, q);
      return assess_geometry(changed, family, q, g2, Depth::full, kInf).trial.feasible();
    } catch (const InputError&) {
      return false;
    }
  };
  // The design with each radius placed as the search places it under the changed range: those
  // short of their loads at their load minima, the others where they are (load_relative_radii.hpp).
  auto regrown = [&](const Spec& changed) {
    const std::vector<DesignVariable> vars = family.design(changed);
    if (vars.size() != start.vars.size()) return false;
    const LoadRelativeRadii radii(changed, family, vars);
    const std::vector<double> m = radii.minima(a.loads);
    return valid(changed, vars, radii.design(radii.search(x, m), m, a.eval));
  };
  res.advice = advise(spec, a.checks, [&](const Spec& changed) { return valid(changed, start.vars, x); }, regrown);
}

// The broken checks for the message. See synthesis_steps.hpp.
std::string violated_words(const std::vector<ConstraintCheck>& checks) {
  std::string m;
  for (const ConstraintCheck& c : checks)
    if (!c.satisfied) m += std::string(m.empty() ? "" : "; ") + "violated: " + c.name + check_numbers(c);
  return m;
}

}  // namespace vj::synthesis
