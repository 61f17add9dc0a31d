// A superset of the feasible y of the moving link's reference point over a whole cell
// [x0, x1] x [p0, p1] of (x, psi): the upper bound of the reachable search (objectives/reachable)
// is built from these (docs/evaluator.md, "Reachable rotation").
#pragma once
#include <vector>

#include "geometry/interval.hpp"
#include "objectives/joint.hpp"

namespace vj {

// For each contact, the y blocked at EVERY (x, psi) of the cell (a segment's capsule is convex, so
// what it blocks on every vertical line of a range is decided at the range's two ends; a closed
// wall also blocks what is inside it all along the run), then every y with y + v outside that set
// for some offset v the contact takes in the cell; the contacts taken independently, intersected.
// Sorted, disjoint. Every feasible pose of the cell has its y in `out`. Needs radii above `tol`.
void cell_superset(const Joint& j, double x0, double x1, double p0, double p1, double tol, std::vector<Interval>& out);

}  // namespace vj
