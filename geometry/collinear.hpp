// Removing the vertices of a wall where it does not turn: the same set of points, fewer edges.
// Every per-edge computation (rooms on a vertical line, certificates, cell supersets) scans the
// edges, and the cell supersets bound each edge's capsule on its own, so a straight wall cut into
// many pieces costs more and bounds worse than the same wall in one piece (the measurement is in
// docs/evaluator.md).
#pragma once
#include "geometry/shapes.hpp"

namespace vj {

// `w` without its straight-through vertices: a vertex whose two edges have the same direction (cross
// product within 1e-12 of the edges' lengths' product, positive dot product) is dropped. Reversals
// (a spike) and every turn are kept, so the wall is the same set; a closed wall keeps at least 3
// vertices and an open one its two ends.
Wall merge_collinear(const Wall& w);

}  // namespace vj
