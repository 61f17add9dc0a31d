// Synthesis of one joint type for a spec (MODEL.md section 7): an NLopt search over the type's
// design vector, with the evaluator as the objective.
//
// Design vector (only what the spec leaves free): ch1, ch2 (P2P2, P1P2) within their ranges; a
// radius per contact (the walls placed for the largest, each center where it touches its walls
// with its own radius, so zero play is kept): for P2P2 from the start, for P1P1 and P1P2 after a
// global and local search over one common radius, in a last local polish started from its best
// (see synthesize.cpp for the measurement behind that order); for P1P1 and P1P2 the wall offsets,
// as extras beyond the smallest that keep the path clear (so Eq. 6.1, offset >= r cos(theta), and
// the clearance r tan(theta/2) hold by construction).
// Objective: the larger of the slice measure and the reachable rotation's certified upper bound
// (so no design improves one by worsening the other). Constraints, kept apart from the
// objective (synth/optimize/optimizer.hpp's Trial): the path
// not blocked, Eq. 5.1 and the channel-2 condition (P2P2), the radius at least the load-derived
// minimum, every load carried, the contacts' extent within max_size. Global stage then local
// polish, seeded; the nominal design (the thesis's, radius at the load minimum) is evaluated
// first and the result is never worse than it.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "objectives/evaluation.hpp"
#include "objectives/reachable.hpp"
#include "synth/io/geometry_file.hpp"
#include "synth/spec/constraint_check.hpp"
#include "synth/joints/joint_params.hpp"
#include "synth/mechanics/sizing.hpp"
#include "synth/spec/spec.hpp"

namespace vj {

struct SynthResult {
  std::string type;
  int variation = 1;
  std::string status;     // "success" (nothing to search), the last stage's termination_name(), or
                          // "error: ..." when the result breaks a constraint
  std::string message;
  int evaluations = 0;
  double seconds = 0.0;
  double nominal_objective = 0.0, objective = 0.0;  // [rad]; meaningful where feasible / ok
  double nominal_slice = 0.0;                       // slice measure of the nominal design [rad]
  std::vector<std::string> nominal_violations;      // constraints the nominal design breaks (its
                                                    // objective is then no candidate's)
  Evaluation eval;                                  // of the result, re-read from its geometry file
  ReachResult reach;
  RotationMeasures measures;
  LoadReport loads;
  std::vector<ConstraintCheck> constraints;
  std::vector<std::string> design_names;
  std::vector<double> design;                       // the result's design vector
  GeometryFile geometry;
  bool ok = false;                                  // every constraint holds on the re-read result
  bool buildable = true;                            // false: no design the search rated could be built
};

using Progress = std::function<void(const std::string&)>;

// The reachable search's options in synthesis, search and re-check alike: eval's defaults (the
// 1e-3 deg tolerance, the 200,000 work limit).
inline ReachOptions synthesis_reach_options() { return ReachOptions{}; }

SynthResult synthesize(const Spec& spec, const std::string& type, const Progress& progress = {});

// Every type the spec asks for, one thread per type (the machine has two cores), in the spec's
// order. Progress lines from the threads are passed on one at a time.
std::vector<SynthResult> synthesize_all(const Spec& spec, const Progress& progress = {});

}  // namespace vj
