// Advice for a type with no valid design (issue 27, item 3): changes to the spec under which the
// design synthesis found meets every constraint, each re-checked on that design before it is
// given. The changes tried, from the checks the design breaks:
//   - too large: max_size to the contacts' extent;
//   - a contact too small for its load (its radius below the load-derived minimum): the plates'
//     thickness (Hertz line contact: the minimum falls as 1 / thickness), each material's allowable
//     pressure (as 1 / pressure^2), the pins' allowable shear (as 1 / sqrt(shear)); and where the
//     radius is already the spec's largest, radius.max to its need (1% above), checked on the
//     design with its short radii placed again at their load minima under the changed range;
// one at a time, then together when no single one suffices. A design that escapes, is blocked or
// cannot carry a load case at all has no such change: the advice is then empty, and the finding
// says why.
#pragma once
#include <functional>
#include <vector>

#include "synth/spec/advice.hpp"
#include "synth/spec/constraint_check.hpp"
#include "synth/spec/spec.hpp"

namespace vj {

// checks: the design's, as assessed under `spec`; valid_with(s2): whether the same design meets
// every constraint under spec s2 (a full re-assessment); valid_regrown(s2): whether it does with
// its radii short of their loads placed again under s2 (empty: radius.max is not advised).
std::vector<Advice> advise(const Spec& spec, const std::vector<ConstraintCheck>& checks,
                           const std::function<bool(const Spec&)>& valid_with,
                           const std::function<bool(const Spec&)>& valid_regrown = {});

}  // namespace vj
