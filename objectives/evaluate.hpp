// The exact evaluator (docs/model.md section 4): the profile psi_plus(x), psi_minus(x) over the
// window, the maximum undesired rotation with its x refined by golden-section search, the
// maximum undesired translation, and the blocked check.
#pragma once
#include <optional>

#include "geometry/angles.hpp"
#include "objectives/evaluation.hpp"
#include "objectives/joint.hpp"
#include "objectives/touching.hpp"

namespace vj {

struct EvalOptions {
  double tol_rel = kTouchingTolRel;  // touching tolerance, relative to joint_scale()
  double psi_limit = kDefaultPsiLimit;  // rotation at which the link counts as free [rad]
  double psi_tol = 1e-10;       // accuracy of psi_plus / psi_minus at the refined peak [rad]
  double profile_psi_tol = 1e-7;  // accuracy of the other profile columns [rad]
  int samples = 60;             // coarse x samples over the window (the profile)
  double x_tol_rel = 1e-10;     // golden-section bracket in x at which refinement stops, relative
  std::optional<Interval> window;  // overrides the file's window
  bool refine_peak = true;      // false: the profile only (accurate to profile_psi_tol), for screening
  // The largest translation refined between psi steps (step 5 of evaluate_exact): synthesis's
  // search, which does not use the translation, turns it off; its final check keeps it.
  bool refine_translation = true;
  // The translation at all (step 4's peak in x, step 5's refinement): the play probe, whose rule
  // reads the rotation alone, turns it off, and the translation it reports is the profile's.
  bool translation = true;
  // Slices see only the edges near the link (geometry/wall_index.hpp) when the walls have enough
  // edges: the same answers, faster on detailed profiles. false: every edge, every slice (the
  // reference the benchmark and the tests compare it with).
  bool wall_index = true;
  // Profiles with many sample x (every wall vertex brings corner events) skip the gaps a bound
  // proves below the best column found (objectives/x_pruning.hpp): the same peak from fewer
  // columns. false: a column at every sample (the reference the tests compare it with).
  bool prune_samples = true;
  // Columns at an x this evaluation computed start from its ends instead of psi = 0 (the same
  // answer's certified path, shorter): valid only for a joint whose every slice holds the one
  // evaluated there, as the same joint with more play does (objectives/play_probe.hpp). Where the
  // best sample of a side is at the x of its best sample, the peak is refined at the x its own
  // refinement visited (Evaluation::peak_ends), each column going on from there, instead of
  // searched again. The columns' translation then covers the part after the start only: for
  // evaluations that do not read it. Null: none.
  const Evaluation* warm_start = nullptr;

  // Empty when valid, else a sentence naming the field (Ceres' Options::IsValid).
  std::string invalid_reason() const;
};

Evaluation evaluate_exact(const Joint& j, const EvalOptions& opt = {});

// A feasible pose just short of the slice measure's peak: (argmax_x, the middle of the slice
// interval nearest y_d there, argmax_psi (1 - 1e-6)).
Pose slice_peak_pose(const Joint& j, const Evaluation& ev);
// A feasible pose at (x, psi): y the middle of the free interval nearest the desired y (the desired
// y itself when no interval is free there).
Pose pose_turned_at(const Joint& j, double x, double psi);

// Whether there is such a pose to show: the path is clear and the link turns, but not freely.
inline bool has_slice_peak(const Evaluation& ev) { return !ev.blocked && !ev.rotation_unbounded && ev.max_rotation > 0.0; }

// The window evaluate_exact will use, and where it came from ("option", "file" or "default").
Interval resolve_window(const Joint& j, const std::optional<Interval>& override_window,
                        std::string* source);

}  // namespace vj
