#include "synth/search/assessment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "geometry/angles.hpp"
#include "objectives/evaluate.hpp"
#include "synth/io/input_error.hpp"
#include "synth/io/number_text.hpp"
#include "synth/search/load_relative_radii.hpp"
#include "synth/search/spec_analyses.hpp"
#include "synth/search/synthesize.hpp"

namespace vj::synthesis {

namespace {

// The contacts' extent: the largest distance between two contacts plus two radii.
double extent(const Joint& j) {
  double e = 0.0;
  for (const Contact& a : j.contacts)
    for (const Contact& b : j.contacts) e = std::max(e, norm(a.center - b.center) + bounding_radius(a.shape) + bounding_radius(b.shape));
  return e;
}

// How much a design breaks its constraints: 1 per broken one, plus its relative shortfall.
double violation(const std::vector<ConstraintCheck>& checks) {
  double v = 0.0;
  for (const ConstraintCheck& c : checks)
    if (!c.satisfied) v += 1.0 + (c.yes_no ? c.degree : std::fabs(c.value - c.bound) / std::max(1.0, std::fabs(c.bound)));
  return v;
}

}  // namespace

std::vector<ConstraintCheck> path_checks(const Evaluation& ev, const ReachResult& reach) {
  std::vector<ConstraintCheck> out;
  out.push_back(said(holds("desired path not blocked", !ev.blocked), "blocked", "the desired path is blocked"));
  out.push_back(said(holds("link does not escape (reachable rotation below the limit)", !(reach.escapes || ev.rotation_unbounded)),
                     "escapes", "escapes"));
  // Undecided is not valid: a bracket whose upper bound is the limit when the work limit stopped
  // the search has not shown that the link stays (its objective would read 45 deg on a valid design).
  if (!reach.escapes && !ev.rotation_unbounded)
    out.push_back(said(holds("link proved to stay (the reachable rotation's bound below the limit)", !reach.may_escape), "may_escape",
                       "may escape (the reachable rotation's certified bound reaches the limit within the work limit)"));
  return out;
}

Assessment assess_geometry(const Spec& spec, const JointFamily& family, const JointParams& p, const GeometryFile& g,
                           Depth depth, double beat) {
  Assessment a;
  const Joint& j = g.joint;
  // The search and the final re-check compute the same quantities with the same options (docs/evaluator.md):
  // the depth only decides whether a design that cannot win is still assessed in full. The one
  // exception is the translation's refinement (its peak in x, and between psi steps), which the
  // search does not rate: the final check, which summary.json reports, has it.
  EvalOptions eo;
  eo.refine_translation = depth == Depth::full;
  eo.translation = depth == Depth::full;
  a.eval = evaluate_exact(j, eo);
  const Evaluation& ev = a.eval;
  a.slice = ev.max_rotation;
  // The objective is the larger of slice and reachable, so a design whose slice measure alone is
  // no better than `beat` cannot be a candidate: the costlier reachable search is skipped.
  // Rated as made (the spec's tolerance objective), the nominal slice measure says nothing of the
  // objective: no shortcut then.
  // Requirements as made (no jamming, no slip-out, parts never blocked) leave the objective as it
  // is: the shortcuts stand, and a design that cannot win is not rated as made either.
  const bool as_made = spec_rates_designs(spec), as_made_objective = as_made && spec_replaces_objective(spec);
  if (depth == Depth::search && !as_made_objective && !ev.blocked && ev.max_rotation >= beat) {
    a.trial = {ev.max_rotation, 0.0};
    return a;
  }
  // Where a design needs more than the work limit, its certified bracket is reported as it stands
  // (summary.json: reachable_bracket_tight) and the objective is its upper bound, which can only
  // rate the design worse than it is. While searching, a design whose proved rotation passes
  // `beat` cannot win: its search stops there and the proved value stands in.
  ReachOptions ro = depth == Depth::search ? search_reach_options() : synthesis_reach_options();
  if (depth == Depth::search && !as_made_objective) ro.stop_above = beat;
  a.loads = analyse_loads(j, spec, &ev);  // as made: with its play, each load where it takes the link
  // While searching, a design that already breaks the path or the loads is not searched further:
  // it is infeasible either way.
  const bool cheap_fail = depth != Depth::full && (ev.blocked || !a.loads.carried);
  if (!cheap_fail) a.reach = reachable_rotation(j, ev, ro);
  // Each check with the finding it means when it fails (issue 27, item 4: statuses name the
  // finding, never a check's name in place of one).
  for (ConstraintCheck& c : path_checks(ev, a.reach)) a.checks.push_back(std::move(c));
  for (ConstraintCheck& c : family.constraints(spec, p)) a.checks.push_back(std::move(c));
  for (std::size_t i = 0; i < j.contacts.size(); ++i) {
    const double r = piece_radius(j.contacts[i].shape), need = a.loads.contacts[i].min_radius;
    a.checks.push_back(said(contact_check("radius", j.contacts[i].name, ">= its load-derived minimum (Hertz, pin shear) [mm]", r, ">=", need), "load_radius",
                            j.contacts[i].name + " too small for its load (radius " + format_number(r) + " mm, the load needs " +
                                format_number(need) + " mm)"));
    // A flat face spreads its load over its length: its pressure has no radius to grow, only a
    // longer face or a smaller load (synth/mechanics/sizing.hpp).
    const double face = a.loads.contacts[i].peak_face_pressure, allowed = std::min(spec.pin.allowable_pressure, spec.link.allowable_pressure);
    if (face > 0.0)
      a.checks.push_back(said(contact_check("face pressure", j.contacts[i].name, "<= the allowable pressure [MPa]", face, "<=", allowed), "face_pressure",
                              j.contacts[i].name + "'s flat face overloaded (" + format_number(face) + " MPa on " +
                                  format_number(a.loads.contacts[i].face_length) + " mm, " + format_number(allowed) + " MPa allowed)"));
  }
  a.checks.push_back(said(holds("every load case carried", a.loads.carried), "loads_carried",
                          "cannot carry load case \"" + a.loads.failed_case + "\""));
  if (!a.loads.carried) a.checks.back().degree = std::clamp(a.loads.shortfall, 1e-6, 1.0);
  a.checks.push_back(said(check("contacts' extent <= max_size [mm]", extent(j), "<=", spec.max_size), "extent",
                          "too large (the contacts span " + format_number(extent(j)) + " mm, max_size " + format_number(spec.max_size) + ")"));
  for (const Contact& c : j.contacts) {
    const double r = piece_radius(c.shape);
    a.checks.push_back(said(contact_check("radius", c.name, "<= the spec's maximum [mm]", r, "<=", spec.radius.hi), "radius_max",
                            c.name + "'s radius above the spec's maximum"));
    a.checks.push_back(said(contact_check("radius", c.name, ">= the spec's minimum [mm]", r, ">=", spec.radius.lo), "radius_min",
                            c.name + "'s radius below the spec's minimum"));
  }
  // The objective: the certified upper bound on the reachable rotation, bracketed to ro.tol, so it
  // moves with the design to within that tolerance (a grid's bound moved in steps of its rows).
  const RotationMeasures m = combine_measures(j, ev, a.reach);
  a.trial = {std::max(ev.max_rotation, m.reachable_upper), violation(a.checks)};
  // As made: rated over the spec's tolerance band (docs/tolerance.md), once the design meets
  // every other constraint (a design that breaks one is infeasible either way).
  // A design that cannot win (its objective, unchanged by requirements, no better than `beat`) is
  // not rated as made while searching.
  const bool cannot_win = depth == Depth::search && !as_made_objective && a.trial.value >= beat;
  if (as_made && a.trial.feasible() && !cannot_win) {
    // With play, the analyses that need touching contacts take the same design made with none.
    std::optional<GeometryFile> twin;
    if (p.has_play()) {
      JointParams tight = p;
      tight.clearance = 0.0;
      tight.clearance2.reset();
      twin = family.make(family.synthesis_variation, tight);
    }
    if (const std::optional<AsMadeRating> r = rate_spec_as_made(spec, g, twin ? &*twin : nullptr)) {
      for (const AsMadeRating::Requirement& q : r->requirements) {
        a.checks.push_back(said(holds(q.name, q.holds), "as_made", "as made: breaks \"" + q.name + "\""));
        if (!q.holds && q.shortfall > 0.0) a.checks.back().degree = std::clamp(q.shortfall, 1e-6, 1.0);
      }
      if (r->replaces_objective) {
        a.trial.value = r->value;
        a.objective_name = r->objective_name;
      }
      a.trial.value += r->objective_addend;
      a.objective_addend = r->objective_addend;
      a.addend_name = r->addend_name;
      a.trial.violation = violation(a.checks);
    }
  }
  return a;
}

// A design that cannot be built breaks one constraint, "can be built", by a wide margin.
constexpr double kUnbuilt = 10.0;

Assessment assess(const Spec& spec, const JointFamily& family, const JointParams& p, Depth depth, double beat) {
  GeometryFile g;
  try {
    g = family.make(family.synthesis_variation, p);
  } catch (const InputError& e) {
    Assessment a;
    a.checks.push_back(holds(std::string("can be built: ") + e.what(), false));
    a.trial = {kInf, kUnbuilt};
    return a;
  }
  return assess_geometry(spec, family, p, g, depth, beat);
}

// The loads on a design (for sizing its radii): the slice evaluation and the equilibrium, without
// the reachable search, which sizing does not need.
LoadReport loads_of(const Spec& spec, const JointFamily& family, const JointParams& p) {
  try {
    return loads_as_made(spec, family, p);  // as the assessment takes them
  } catch (const InputError&) {
    return LoadReport{};
  }
}

// A progress line's value: the objective in degrees, or that no design meeting every constraint
// was found yet.
std::string objective_words(const Trial& t) {
  if (!t.feasible()) return "no design meeting every constraint";
  char b[96];
  std::snprintf(b, sizeof b, "reachable rotation <= %.4f deg", t.value * kRadToDeg);
  return b;
}

}  // namespace vj::synthesis
