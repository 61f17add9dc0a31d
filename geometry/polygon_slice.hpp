// Where on a vertical line X = u the center of a rounded polygon (a polygon P grown by a radius r,
// at a fixed rotation) may be, clear of the walls: the rounded polygon's rooms, exact
// (docs/evaluator.md, "Contacts that are not circles").
//
// The center C = (u, Y) is blocked when the shape meets a wall, that is when, for some polygon
// edge pq and wall edge ab, the distance between pq + C and ab is below r: C lies in the
// parallelogram ab (-) pq (its corners a - p, a - q, b - q, b - p) grown by r. That set is convex,
// so the line meets it in one interval, and it is the union of the parallelogram and the capsules
// of its four edges: a wall vertex against a polygon edge, a polygon vertex against a wall edge.
// So the barriers are: every polygon vertex's capsule of every wall edge, every wall vertex's
// capsule of every polygon edge, and every parallelogram's own crossing (two edges crossing with
// no vertex near the other: a long, thin crossing); then a closed wall's inside holding the shape
// (a polygon vertex inside it), and a wall inside the polygon (a wall vertex inside it). Capsules
// are shrunk by the touching tolerance, as the circle's are (geometry/vertical_slice.hpp).
//
// A convex polygon with a rounding takes a shorter way to the same rooms: against a wall edge ab
// the blocked set is the one convex set ab (+) -P grown by r, whose section is the span of the
// capsules of its boundary (-P's edges at a or at b as they face, and the two bridges between its
// extreme vertices), n + 2 capsules and one barrier per wall edge. A polygon that is not convex,
// given its convex pieces, is their union, each piece taken so.
#pragma once
#include <vector>

#include "geometry/interval.hpp"
#include "geometry/shapes.hpp"
#include "geometry/vertical_slice.hpp"

namespace vj {

// poly: the polygon's vertices about the center, already rotated (one vertex: a circle about it,
// answered by the circle's own rooms, shifted; two: a capsule). r: the rounding radius (>= 0).
// pieces: for a polygon that is not convex, its convex pieces (geometry/convex_pieces.hpp), each
// taken the convex way; none: every pair of edges.
void rounded_polygon_rooms(const std::vector<Wall>& walls, const std::vector<Vec2>& poly, double r, double u,
                           const SliceOptions& opt, std::vector<Interval>& out,
                           const std::vector<std::vector<int>>* pieces = nullptr);

// The parallelogram {w - v : w in ab, v in pq} met by the line X = u: its Y range, or an empty
// interval (lo > hi) when the line misses it.
Interval parallelogram_on_vertical_line(Vec2 a, Vec2 b, Vec2 p, Vec2 q, double u);

}  // namespace vj
