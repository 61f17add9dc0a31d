// One design rated against a spec (docs/synthesis.md): its objective, and every constraint checked
// with the finding it means when it fails (synth/spec/constraint_check.hpp). The search rates
// designs with it, and the result is checked with it again.
#pragma once
#include <string>
#include <vector>

#include "objectives/evaluation.hpp"
#include "objectives/reachable.hpp"
#include "synth/io/geometry_file.hpp"
#include "synth/joints/family.hpp"
#include "synth/joints/joint_params.hpp"
#include "synth/mechanics/sizing.hpp"
#include "synth/optimize/optimizer.hpp"
#include "synth/spec/constraint_check.hpp"
#include "synth/spec/spec.hpp"

namespace vj::synthesis {

// How far to assess a design: in full (the result), as the search needs it (a design that cannot
// win, or that already breaks the path or the loads, is not searched further; the search's work
// limit), or as the nominal design, whose figure is reported (the search's treatment with the
// final work limit).
enum class Depth { search, nominal, full };

struct Assessment {
  Trial trial;                // objective [rad] and constraint violation
  std::string objective_name; // "" the nominal objective (max of slice and reachable upper bound), else the as-made one's
  double objective_addend = 0.0;  // [rad] the spec's weighted cost added to it (AsMadeRating::objective_addend)
  std::string addend_name;
  double slice = 0.0;         // the slice measure [rad]
  std::vector<ConstraintCheck> checks;
  Evaluation eval;
  ReachResult reach;
  LoadReport loads;
};

// The path's checks: not blocked; does not escape (neither proved to reach the limit by the
// reachable search nor turning to it in a slice); and, where neither, proved to stay: a reachable
// bracket still open to the limit when the work limit stopped it ("may escape") is not valid.
std::vector<ConstraintCheck> path_checks(const Evaluation& ev, const ReachResult& reach);

// The design `g` (built from `p`) against the spec. `beat`: the best objective so far.
Assessment assess_geometry(const Spec& spec, const JointFamily& family, const JointParams& p, const GeometryFile& g,
                           Depth depth, double beat);
// The same from the parameters: a design that cannot be built breaks "can be built" by a wide margin.
Assessment assess(const Spec& spec, const JointFamily& family, const JointParams& p, Depth depth, double beat);
// The loads on a design (for sizing its radii): the slice evaluation and the equilibrium, without
// the reachable search, which sizing does not need; empty when it cannot be built.
LoadReport loads_of(const Spec& spec, const JointFamily& family, const JointParams& p);
// A progress line's value: the objective in degrees, or that no design meeting every constraint
// was found yet.
std::string objective_words(const Trial& t);

}  // namespace vj::synthesis
