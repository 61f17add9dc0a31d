// A simple polygon cut into convex pieces (Hertel and Mehlhorn: triangulated by ear clipping, then
// every diagonal removed whose two sides together stay convex; at most four times the fewest
// pieces). A rounded polygon is the union of its pieces each grown by the rounding, so what a
// wall blocks of it is the union of what it blocks of each convex piece (geometry/polygon_slice).
#pragma once
#include <vector>

#include "geometry/vec2.hpp"

namespace vj {

// The pieces as indices into `poly` (3 or more vertices, simple), each counter-clockwise; one
// piece, the whole polygon, when it is convex; none when no ear is found (a polygon whose only
// corners left are flat), for the caller to take the polygon another way.
std::vector<std::vector<int>> convex_pieces(const std::vector<Vec2>& poly);

// +1 for a convex polygon (three or more vertices) counter-clockwise, -1 clockwise, 0 when it is
// not convex (turns of zero, collinear vertices, count as either).
double convex_orientation(const std::vector<Vec2>& poly);

// convex_pieces, remembered for the last few polygons asked on this thread (a slice asks for the same
// few pins' polygons over and over).
const std::vector<std::vector<int>>& cached_convex_pieces(const std::vector<Vec2>& poly);

}  // namespace vj
