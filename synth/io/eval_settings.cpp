#include "synth/io/eval_settings.hpp"

#include "synth/io/geometry_file.hpp"  // kMaxCoordinate

#include <cmath>
#include <cstdio>

#include "geometry/angles.hpp"
#include "objectives/culled_evaluation.hpp"
#include "synth/io/evaluation_json.hpp"
#include "synth/io/input_error.hpp"

namespace vj {

std::vector<std::string> EvalSettings::problems(FieldStyle style) const {
  std::vector<std::string> p;
  auto add = [&](const char* field, const char* fmt, double v) {
    char b[200];
    std::snprintf(b, sizeof b, fmt, v);
    p.push_back(field_name(field, style) + ": " + b);
  };
  if (!(psi_limit_deg > 0.0 && psi_limit_deg <= 180.0))
    add("psi_limit_deg", "expected a number in (0, 180], got %g", psi_limit_deg);
  if (samples < 2 || samples > kMaxSamples) add("samples", "expected a whole number from 2 to 100000, got %g", samples);
  if (window && !(std::fabs(window->lo) <= kMaxCoordinate && std::fabs(window->hi) <= kMaxCoordinate && window->lo < window->hi)) {
    char b[200];
    std::snprintf(b, sizeof b, ": expected LO < HI, both within +-1e9 (the geometry file's limit), got [%g, %g]", window->lo, window->hi);
    p.push_back(field_name("window", style) + b);
  }
  if (!(reach_tol_deg > 0.0 && reach_tol_deg < psi_limit_deg)) {
    char b[200];
    std::snprintf(b, sizeof b, ": expected a number in (0, %g), got %g", psi_limit_deg, reach_tol_deg);
    p.push_back(field_name("reach_tol_deg", style) + b);
  }
  if (reach_max_work < 1000 || reach_max_work > kMaxReachWork)
    add("reach_max_work", "expected a whole number from 1000 to 1e7, got %g", static_cast<double>(reach_max_work));
  // Below 1e-12 the probe's play would be within ten times the touching tolerance itself.
  if (!(play_probe == 0.0 || (play_probe >= 1e-12 && play_probe <= 1e-3)))
    add("play_probe", "expected 0 (no check) or a number in [1e-12, 1e-3], got %g", play_probe);
  return p;
}

EvalOptions EvalSettings::eval_options() const {
  EvalOptions o;
  o.psi_limit = psi_limit_deg * kDegToRad;
  o.samples = samples;
  o.window = window;
  return o;
}

ReachOptions EvalSettings::reach_options() const {
  ReachOptions o;
  o.psi_limit = psi_limit_deg * kDegToRad;
  o.tol = reach_tol_deg * kDegToRad;
  o.max_work = reach_max_work;
  return o;
}

EvalRun run_evaluation(const Joint& j, const EvalSettings& settings, FieldStyle style) {
  if (auto p = settings.problems(style); !p.empty()) throw InputError(p);
  EvalRun run;
  std::optional<Joint> probed;  // the contacts the evaluation used, where some were left out
  if (settings.reachable) {
    // Contacts that never touch are left out where that is proved (objectives/culled_evaluation.hpp).
    run.has_reach = true;
    run.reach_options = settings.reach_options();
    CulledRun c = evaluate_culled(j, settings.eval_options(), run.reach_options);
    run.slice = std::move(c.slice);
    run.reach = std::move(c.reach);
    run.measures = combine_measures(j, run.slice, run.reach);
    run.contacts_left_out = static_cast<int>(j.contacts.size() - c.used.size());
    if (c.culled) {
      probed.emplace(j);
      probed->contacts.clear();
      for (int i : c.used) probed->contacts.push_back(j.contacts[i]);
    }
  } else {
    run.slice = evaluate_exact(j, settings.eval_options());
  }
  if (settings.play_probe > 0.0) {
    // On the contacts the evaluation used, in the full joint's window. Those left out were proved
    // clear of every wall over the zero-play component (objectives/culled_evaluation.hpp), and
    // only contacts 0.05 of the joint's size or more from the walls along the path are ever left
    // out: the probe's play (1e-9 of the size by default) moves the component by about that much.
    // The probe is a flag with a stated rule, not a proof (play_probe.hpp).
    EvalOptions eo = settings.eval_options();
    eo.window = run.slice.window;
    run.play_probe = probe_play(probed ? *probed : j, eo, run.slice, settings.play_probe);
  }
  return run;
}

nlohmann::json eval_run_json(const GeometryFile& g, const EvalRun& run) {
  nlohmann::json out = evaluation_to_json(g.joint, run.slice);
  out["length_unit"] = g.length_unit.empty() ? nlohmann::json() : nlohmann::json(g.length_unit);  // of every length here
  if (run.has_reach) {
    out.update(reachable_to_json(run.reach_options, run.reach, run.measures));
    out["contacts_left_out"] = run.contacts_left_out;  // proved clear of every wall over the component
  }
  if (run.play_probe.checked) out["play_probe"] = play_probe_to_json(run.play_probe);
  return out;
}

}  // namespace vj
