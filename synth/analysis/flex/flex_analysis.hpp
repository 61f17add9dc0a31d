// Flex as load-dependent play (issue 23; docs/drive.md, "Flex"): each contact's support gives way
// under its force as a linear spring of stiffness k_i (the links' flex at that pin; Hertz contact
// compliance is not added). Under a load case the contacts' largest forces along the desired path
// (objectives/equilibrium.hpp, at `poses` points) deflect them by f_i / k_i, which opens that much
// play at each: the joint is evaluated with each contact's radius less its deflection (the wall
// receding by it, locally), giving the undesired rotation under load. The slip-out load is the
// smallest multiple s of the load case at which the link escapes (the slice measure turns to the
// limit or its y is unbounded), by bisection on s in (0, max_factor] to 1e-4 relative; the
// deflections grow with s, and so does the play.
//   stiffness   one number (every contact) or one per contact [load unit per length; N/mm in mm]
//   loads       as the drive request's; from a spec, its load cases
//   poses       2 to 1,000 (default 41)
//   max_factor  the largest multiple searched (default 1000)
#pragma once
#include <memory>

#include "synth/analysis/analysis.hpp"

namespace vj {

std::unique_ptr<Analysis> make_flex_analysis();

}  // namespace vj
