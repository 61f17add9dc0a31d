#include "synth/search/synthesize.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <map>
#include <mutex>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <nlopt.hpp>

#include "objectives/evaluate.hpp"
#include "synth/io/input_error.hpp"
#include "synth/joints/library.hpp"

namespace vj {

namespace {

// The penalized objective of a design that breaks a constraint starts here [rad]: above any
// rotation (the limit is pi/4), so the search prefers every valid design to every invalid one.
constexpr double kPenaltyBase = 10.0;

struct Var {
  std::string name;
  double lo, hi, nominal;
};

struct Problem {
  const Spec& spec;
  std::string type;
  int variation = 1;
  int contacts = 4;  // of the type's generator: P1P1 3, P1P2 5, P2P2 4
  std::vector<Var> vars;
  int evaluations = 0;
  double best = kInf;
  std::vector<double> best_x;
  std::map<std::vector<double>, double> memo;  // design vector -> objective (see objective())

  JointParams params(const std::vector<double>& x) const {
    JointParams p;
    p.theta = spec.theta;
    p.ch1 = spec.ch1.lo;
    p.ch2 = spec.ch2.lo;
    p.radius = spec.radius.lo;
    double off_extra = 0.0, start_extra = 0.0;
    for (std::size_t k = 0; k < vars.size(); ++k) {
      if (vars[k].name == "ch1") p.ch1 = x[k];
      else if (vars[k].name == "ch2") p.ch2 = x[k];
      else if (vars[k].name == "radius") p.radius = x[k];
      else if (vars[k].name.rfind("radius_c", 0) == 0) {
        if (p.radii.empty()) p.radii.assign(contacts, p.radius);
        p.radii[std::stoi(vars[k].name.substr(8)) - 1] = x[k];
      }
      else if (vars[k].name == "offset_extra") off_extra = x[k];
      else if (vars[k].name == "start_offset_extra") start_extra = x[k];
    }
    if (!p.radii.empty()) p.radius = *std::max_element(p.radii.begin(), p.radii.end());  // walls by the largest
    if (type != "P2P2") {
      p.offset = std::max(p.radius * std::cos(p.theta), clearance_offset(p.radius, p.theta)) + off_extra;
      p.start_offset = clearance_offset(p.radius, p.theta) + start_extra;
    }
    return p;
  }
};

struct Assessment {
  double objective = kInf;  // penalized [rad]
  double slice = 0.0;
  std::vector<ConstraintCheck> checks;
  bool built = false;
};

ConstraintCheck check(const std::string& name, double value, const std::string& sense, double bound) {
  const bool ok = sense == "<=" ? value <= bound + 1e-12 * std::max(1.0, std::fabs(bound))
                                : value >= bound - 1e-12 * std::max(1.0, std::fabs(bound));
  return {name, value, bound, sense, ok};
}

// The contacts' extent: the largest distance between two contacts plus two radii.
double extent(const Joint& j) {
  double e = 0.0;
  for (const Contact& a : j.contacts)
    for (const Contact& b : j.contacts) e = std::max(e, norm(a.center - b.center) + a.radius + b.radius);
  return e;
}

// `beat`: the best objective so far. When the slice measure alone is no better (the objective is
// the larger of slice and reachable, so it cannot be), the costlier reachable search is skipped
// and the slice value returned: the design is not a candidate either way.
Assessment assess(const Spec& spec, const std::string& type, const JointParams& p, const GeometryFile* given,
                  bool fine, Evaluation* ev_out = nullptr, ReachResult* reach_out = nullptr, LoadReport* loads_out = nullptr,
                  double beat = kInf) {
  Assessment a;
  GeometryFile g;
  try {
    g = given ? *given : make_joint(type, synthesis_variation(type), p);
  } catch (const InputError& e) {
    a.checks.push_back({std::string("can be built: ") + e.what(), 0.0, 1.0, ">=", false});
    a.objective = 2.0 * kPenaltyBase;
    return a;
  }
  a.built = true;
  const Joint& j = g.joint;
  // The search and the final re-check compute the same quantities with the same options (issue 10):
  // `fine` only decides whether a design that cannot win is still assessed in full.
  const EvalOptions eo;
  const Evaluation ev = evaluate_exact(j, eo);
  if (!fine && !ev.blocked && ev.max_rotation >= beat) {
    a.slice = ev.max_rotation;
    a.objective = ev.max_rotation;
    return a;
  }
  // The reachable search's options, the same for the search and the final re-check. Where a design
  // needs more than its work limit, its certified bracket is reported as it stands (summary.json:
  // reachable_bracket_tight) and the objective is its upper bound, which can only rate the design
  // worse than it is.
  ReachOptions ro = synthesis_reach_options();
  // While searching, a design whose proved rotation passes the best objective so far cannot win:
  // its search stops there and the proved value stands in (it is >= the best, never a candidate).
  if (!fine) ro.stop_above = beat;
  const LoadReport loads = analyse_loads(j, spec, &ev);
  // While searching, a design that already breaks the path or the loads is penalized without the
  // costlier reachable search (its objective is the penalty either way).
  const bool cheap_fail = !fine && (ev.blocked || !loads.carried);
  ReachResult rr;
  if (!cheap_fail) rr = reachable_rotation(j, ev, ro);
  a.slice = ev.max_rotation;
  a.checks.push_back(check("desired path not blocked", ev.blocked ? 1.0 : 0.0, "<=", 0.0));
  a.checks.push_back(check("link does not escape (reachable rotation below the limit)", rr.escapes || ev.rotation_unbounded ? 1.0 : 0.0, "<=", 0.0));
  if (type == "P2P2") {
    a.checks.push_back(check("Eq. 5.1: theta > atan(ch1/ch2) [deg]", spec.theta * kRadToDeg, ">=", std::atan(p.ch1 / p.ch2) * kRadToDeg + 1e-6));
    a.checks.push_back(check("channel 2: ch1/ch2 > sin(2 theta)/2", p.ch1 / p.ch2, ">=", 0.5 * std::sin(2.0 * spec.theta) + 1e-9));
  } else {
    a.checks.push_back(check("Eq. 6.1: offset >= r cos(theta) [mm]", p.offset, ">=", p.radius * std::cos(spec.theta)));
  }
  for (std::size_t i = 0; i < j.contacts.size(); ++i)
    a.checks.push_back(check("radius of " + j.contacts[i].name + " >= its load-derived minimum (Hertz, pin shear) [mm]",
                             j.contacts[i].radius, ">=", loads.contacts[i].min_radius));
  a.checks.push_back(check("every load case carried", loads.carried ? 1.0 : 0.0, ">=", 1.0));
  a.checks.push_back(check("contacts' extent <= max_size [mm]", extent(j), "<=", spec.max_size));
  for (const Contact& c : j.contacts) {
    a.checks.push_back(check("radius of " + c.name + " <= the spec's maximum [mm]", c.radius, "<=", spec.radius.hi));
    a.checks.push_back(check("radius of " + c.name + " >= the spec's minimum [mm]", c.radius, ">=", spec.radius.lo));
  }
  // The objective: the certified upper bound on the reachable rotation, bracketed to ro.tol, so it
  // moves with the design to within that tolerance (a grid's bound moved in steps of its rows).
  const RotationMeasures m = combine_measures(j, ev, rr);
  a.objective = std::max(ev.max_rotation, m.reachable_upper);
  double violation = 0.0;
  for (const ConstraintCheck& c : a.checks)
    if (!c.satisfied) violation += 1.0 + std::fabs(c.value - c.bound) / std::max(1.0, std::fabs(c.bound));
  if (violation > 0.0) a.objective = kPenaltyBase + violation;
  if (ev_out) *ev_out = ev;
  if (reach_out) *reach_out = rr;
  if (loads_out) *loads_out = loads;
  return a;
}

// The loads on a design (for sizing its radii): the slice evaluation and the equilibrium, without
// the reachable search, which sizing does not need.
LoadReport loads_of(const Spec& spec, const std::string& type, const JointParams& p) {
  try {
    const GeometryFile g = make_joint(type, synthesis_variation(type), p);
    const Evaluation ev = evaluate_exact(g.joint, EvalOptions{});
    return analyse_loads(g.joint, spec, &ev);
  } catch (const InputError&) {
    return LoadReport{};
  }
}

double objective(const std::vector<double>& x, std::vector<double>&, void* data) {
  Problem& pb = *static_cast<Problem*>(data);
  ++pb.evaluations;
  // NLopt's simplex methods revisit points: the objective is a function of the design, so a
  // revisit costs nothing (the evaluation is still counted: it is NLopt's budget).
  if (const auto it = pb.memo.find(x); it != pb.memo.end()) return it->second;
  const Assessment a = assess(pb.spec, pb.type, pb.params(x), nullptr, false, nullptr, nullptr, nullptr, pb.best);
  pb.memo[x] = a.objective;
  if (a.objective < pb.best) {
    pb.best = a.objective;
    pb.best_x = x;
  }
  return a.objective;
}

// A progress line's value: the objective in degrees, or, for a penalized design, that it breaks a
// constraint (the penalty is the optimizer's business, not a rotation).
std::string objective_words(double objective) {
  if (objective >= kPenaltyBase) return "no design meeting every constraint";
  char b[96];
  std::snprintf(b, sizeof b, "reachable rotation <= %.4f deg", objective * kRadToDeg);
  return b;
}

std::string result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval reached";
    case nlopt::FTOL_REACHED: return "ftol reached";
    case nlopt::XTOL_REACHED: return "xtol reached";
    case nlopt::MAXEVAL_REACHED: return "maxeval reached";
    case nlopt::MAXTIME_REACHED: return "maxtime reached";
    default: return "failure";
  }
}

// Runs one NLopt stage; NLopt's exceptions become a status and message.
std::string run_stage(nlopt::algorithm alg, Problem& pb, std::vector<double>& x, int maxeval, double xtol, std::string& message) {
  try {
    nlopt::opt o(alg, static_cast<unsigned>(pb.vars.size()));
    std::vector<double> lo, hi;
    for (const Var& v : pb.vars) { lo.push_back(v.lo); hi.push_back(v.hi); }
    o.set_lower_bounds(lo);
    o.set_upper_bounds(hi);
    o.set_min_objective(objective, &pb);
    o.set_maxeval(maxeval);
    o.set_xtol_rel(xtol);
    double f = 0.0;
    return result_name(o.optimize(x, f));
  } catch (const nlopt::roundoff_limited& e) {
    message += std::string("roundoff-limited: ") + e.what() + "; ";
    return "roundoff limited";
  } catch (const nlopt::forced_stop& e) {
    message += std::string("forced stop: ") + e.what() + "; ";
    return "forced stop";
  } catch (const std::invalid_argument& e) {
    message += std::string("invalid arguments: ") + e.what() + "; ";
    return "invalid arguments";
  } catch (const std::bad_alloc&) {
    message += "out of memory; ";
    return "out of memory";
  } catch (const std::runtime_error& e) {
    message += std::string("NLopt failure: ") + e.what() + "; ";
    return "failure";
  }
}
}  // namespace

SynthResult synthesize(const Spec& spec, const std::string& type, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  auto say = [&](const std::string& s) { if (progress) progress(type + ": " + s); };
  SynthResult res;
  res.type = type;
  res.variation = synthesis_variation(type);
  Problem pb{spec, type, res.variation, type == "P1P1" ? 3 : (type == "P1P2" ? 5 : 4), {}, 0, kInf, {}, {}};
  // The design vector and its nominal (thesis) values.
  if (!spec.ch1.fixed()) pb.vars.push_back({"ch1", spec.ch1.lo, spec.ch1.hi, 0.5 * (spec.ch1.lo + spec.ch1.hi)});
  if (type != "P1P1" && !spec.ch2.fixed()) {
    // Nominal ch2: for P2P2 Eq. 5.1's bound with margin (ch2 = 1.25 ch1 cot(theta)); else mid-range.
    const double ch1 = spec.ch1.fixed() ? spec.ch1.lo : 0.5 * (spec.ch1.lo + spec.ch1.hi);
    const double nom = std::clamp(type == "P2P2" ? 1.25 * ch1 / std::tan(spec.theta) : 0.5 * (spec.ch2.lo + spec.ch2.hi),
                                  spec.ch2.lo, spec.ch2.hi);
    pb.vars.push_back({"ch2", spec.ch2.lo, spec.ch2.hi, nom});
  }
  // P2P2: a radius per contact (the walls placed for the largest, each center where it touches its
  // walls with its own radius). P1P1 and P1P2 search one common radius first and get a radius per
  // contact only in a last local polish, started from the best common-radius design: searching
  // 3 or 5 more dimensions from the start found worse designs at the default budget of 120
  // evaluations (P1P1: 7.3 deg against 5.25; P1P2: no feasible design at all), measured on
  // specs/default.json.
  if (!spec.radius.fixed()) {
    if (type == "P2P2")
      for (int c = 1; c <= pb.contacts; ++c)
        pb.vars.push_back({"radius_c" + std::to_string(c), spec.radius.lo, spec.radius.hi, spec.radius.lo});
    else
      pb.vars.push_back({"radius", spec.radius.lo, spec.radius.hi, spec.radius.lo});
  }
  if (type != "P2P2") {
    pb.vars.push_back({"offset_extra", 0.0, spec.radius.hi, 0.0});
    pb.vars.push_back({"start_offset_extra", 0.0, spec.radius.hi, 0.0});
  }
  // Nominal radii: the load-derived minimum at the nominal geometry (iterated: the forces depend
  // on where the contacts sit, which depends on the radii), with 0.1% to spare, within bounds.
  std::vector<double> x;
  for (const Var& v : pb.vars) x.push_back(v.nominal);
  // All radii start equal, at the largest contact's need: with statically indeterminate pairs the
  // load moves between contacts as their radii change, and a common radius is the stable start.
  for (int pass = 0; pass < 6; ++pass) {
    const LoadReport lr = loads_of(spec, type, pb.params(x));
    double need = 0.0;
    for (const ContactLoad& c : lr.contacts) need = std::max(need, c.min_radius);
    for (std::size_t k = 0; k < pb.vars.size(); ++k)
      if (pb.vars[k].name.rfind("radius", 0) == 0) x[k] = std::clamp(1.001 * need, pb.vars[k].lo, pb.vars[k].hi);
  }
  // The nominal design is assessed once: its value seeds the search's best (so the result is
  // never worse) and its checks say what it breaks.
  const Assessment nominal = assess(spec, type, pb.params(x), nullptr, false);
  ++pb.evaluations;
  pb.best = nominal.objective;
  pb.best_x = x;
  res.nominal_objective = nominal.objective;
  res.nominal_slice = nominal.slice;
  for (const ConstraintCheck& c : nominal.checks)
    if (!c.satisfied) res.nominal_violations.push_back(c.name);
  say("nominal design: " + objective_words(res.nominal_objective));

  std::string status = "success", message;
  if (!pb.vars.empty()) {
    const OptimizerSettings& os = spec.optimizer;
    nlopt::srand(os.seed);
    std::string alg = os.algorithm == "auto" ? "crs2+sbplx" : os.algorithm;
    nlopt::algorithm global = nlopt::GN_CRS2_LM, local = nlopt::LN_SBPLX;
    bool two_stage = true;
    if (alg == "isres+cobyla") { global = nlopt::GN_ISRES; local = nlopt::LN_COBYLA; }
    else if (alg == "direct+sbplx") { global = nlopt::GN_DIRECT_L; }
    else if (alg == "sbplx") two_stage = false;
    else if (alg == "cobyla") { two_stage = false; local = nlopt::LN_COBYLA; }
    const int budget = std::max(10, os.max_evaluations - 1);
    std::vector<double> xs = x;
    if (two_stage) {
      const int g_eval = std::max(5, static_cast<int>(0.6 * budget));
      status = run_stage(global, pb, xs, g_eval, os.tolerance, message);
      say("global stage (" + alg.substr(0, alg.find('+')) + "): best " + objective_words(pb.best) + " after " +
          std::to_string(pb.evaluations) + " evaluations");
      xs = pb.best_x;
    }
    // With a per-contact polish to come, the common-radius local stage leaves it a quarter.
    const auto common = std::find_if(pb.vars.begin(), pb.vars.end(), [](const Var& v) { return v.name == "radius"; });
    const bool polish = common != pb.vars.end();
    const int remaining = std::max(5, (polish ? budget - budget / 4 : budget) - pb.evaluations + 1);
    status = run_stage(local, pb, xs, remaining, os.tolerance, message);
    say("local stage: best " + objective_words(pb.best) + " after " + std::to_string(pb.evaluations) + " evaluations");
    x = pb.best_x;  // never worse than the nominal: it was the first evaluation
    if (polish) {
      // The common radius becomes one per contact, each starting at the best common value.
      // pb's best value stays: the new vector describes the same design.
      const auto k = common - pb.vars.begin();
      const double r = x[static_cast<std::size_t>(k)];
      x.erase(x.begin() + k);
      pb.vars.erase(common);
      for (int c = 1; c <= pb.contacts; ++c) {
        pb.vars.push_back({"radius_c" + std::to_string(c), spec.radius.lo, spec.radius.hi, r});
        x.push_back(r);
      }
      pb.best_x = x;
      pb.memo.clear();  // the design vector means something else now
      const int left = std::max(5, budget - pb.evaluations + 1);
      status = run_stage(local, pb, x, left, os.tolerance, message);
      say("per-contact radii: best " + objective_words(pb.best) + " after " + std::to_string(pb.evaluations) + " evaluations");
      x = pb.best_x;
    }
  }
  res.evaluations = pb.evaluations;
  res.design = x;
  for (const Var& v : pb.vars) res.design_names.push_back(v.name);

  // Re-read the result from its geometry file and check every constraint again on it.
  const JointParams p = pb.params(x);
  GeometryFile g = make_joint(type, res.variation, p);
  g = parse_geometry(geometry_to_json(g).dump(), type + "/geometry.json");
  res.geometry = g;
  const Assessment a = assess(spec, type, p, &g, true, &res.eval, &res.reach, &res.loads);
  res.measures = combine_measures(g.joint, res.eval, res.reach);
  res.objective = a.objective;
  res.constraints = a.checks;
  res.ok = std::all_of(a.checks.begin(), a.checks.end(), [](const ConstraintCheck& c) { return c.satisfied; });
  res.status = res.ok ? status : "error: the result violates a constraint";
  res.message = message;
  if (!res.ok)
    for (const ConstraintCheck& c : a.checks)
      if (!c.satisfied) res.message += "violated: " + c.name + " (" + std::to_string(c.value) + " " + c.sense + " " + std::to_string(c.bound) + "); ";
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  say("re-evaluated from geometry.json: " + objective_words(res.objective) + " (slice measure " +
      std::to_string(res.eval.max_rotation * kRadToDeg) + " deg); " + (res.ok ? "all constraints hold" : "CONSTRAINT VIOLATED"));
  return res;
}

std::vector<SynthResult> synthesize_all(const Spec& spec, const Progress& progress) {
  std::mutex print;
  Progress locked;
  if (progress) locked = [&print, &progress](const std::string& line) { std::lock_guard<std::mutex> g(print); progress(line); };
  std::vector<std::future<SynthResult>> jobs;
  for (const std::string& type : spec.types)
    jobs.push_back(std::async(std::launch::async, [&spec, type, &locked] { return synthesize(spec, type, locked); }));
  std::vector<SynthResult> results;
  for (auto& j : jobs) results.push_back(j.get());
  return results;
}

}  // namespace vj
