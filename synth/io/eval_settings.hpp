// What a caller asks of `eval` (the CLI's options, the Python module's keywords): the exact
// method's slice measure and, unless turned off, the reachable rotation's certified bracket.
// Angles in degrees here, at the edge; radians from eval_options() / reach_options() on. One
// checker for both edges, so a bad value gets the same message from either, only the field's
// spelling differs ("--psi-limit-deg" on the command line, "psi_limit_deg" in Python).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "objectives/evaluate.hpp"
#include "objectives/play_probe.hpp"
#include "objectives/reachable.hpp"
#include "synth/io/field_style.hpp"
#include "synth/io/geometry_file.hpp"

namespace vj {


// Beyond these a request runs for hours, not seconds: refused as bad input (README, "Limits").
constexpr int kMaxSamples = 100000;
constexpr long long kMaxReachWork = 10000000;  // 1e7: about a gigabyte of search cells at most

struct EvalSettings {
  double psi_limit_deg = 45.0;              // rotation at which the link counts as free [deg]
  int samples = 60;                         // coarse x samples of the profile
  std::optional<Interval> window;           // x-range [length]; none: the file's, else the default
  bool reachable = true;                    // also bracket the reachable rotation
  double reach_tol_deg = 1e-3;              // aimed width of that bracket [deg]
  long long reach_max_work = ReachOptions{}.max_work;  // its work limit
  // Play added to every contact for the degeneracy check (objectives/play_probe.hpp), relative to
  // the joint's size; 0: no check.
  double play_probe = kDefaultPlayProbeRel;

  // Every bad value, each naming its field in `style`, the value and what was expected.
  std::vector<std::string> problems(FieldStyle style) const;
  EvalOptions eval_options() const;
  ReachOptions reach_options() const;
};

// One evaluation as `vjsynth eval` runs it: the slice measure, then (when asked) the reachable
// bracket seeded by it, and the two measures side by side.
struct EvalRun {
  Evaluation slice;
  bool has_reach = false;
  ReachOptions reach_options;
  ReachResult reach;
  RotationMeasures measures;
  int contacts_left_out = 0;  // proved never to touch, so not evaluated (objectives/culled_evaluation.hpp)
  PlayProbe play_probe;       // the slice measure again with a little play, and the verdict
};

// Throws InputError (settings.problems) before any work.
EvalRun run_evaluation(const Joint& j, const EvalSettings& settings, FieldStyle style);

// The JSON object of `vjsynth eval --json` (docs/evaluator.md; its walls_dxf object: docs/cad.md): the evaluation, the file's length
// unit, and the reachable fields when the run has them.
nlohmann::json eval_run_json(const GeometryFile& g, const EvalRun& run);

}  // namespace vj
