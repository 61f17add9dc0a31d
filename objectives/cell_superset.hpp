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
//
// With a shear `t` != 0 the superset is of eta = y - t x instead: every feasible pose of the cell
// has y - t x in `out`. Along a straight channel of slope t (channel 2, t = tan theta) eta does not
// change, so a cell long in x keeps a tight superset, where y's grows with t (x1 - x0). The same
// proof holds in the sheared plane (X, Y - t X): shearing is linear, so a capsule stays convex
// (its section on a vertical line is still decided at the run's two ends) and a polygon stays a
// polygon (its inside along the sheared run is the horizontal run's in sheared coordinates).
void cell_superset(const Joint& j, double x0, double x1, double p0, double p1, double tol, std::vector<Interval>& out,
                   double t = 0.0);

}  // namespace vj
