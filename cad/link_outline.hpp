// The moving link's body as CAD gets it: a plate that carries the pins. vjsynth knows only the
// pins (docs/model.md: the link is rigid, its body never meets the stationary link's walls, which lie
// in the pins' plane, not the body's), so the body drawn is the smallest convex outline that holds
// every pin with a margin: the convex hull of the pin centers grown by `grow` (the largest pin
// radius plus a margin), straight edges joined by arcs about the hull's vertices. It is a
// starting outline for the designer to edit, written on its own layer.
#pragma once
#include <vector>

#include "geometry/convex_hull.hpp"
#include "geometry/vec2.hpp"

namespace vj {

// A closed outline as CAD polylines carry it: vertex k, then the arc (bulge = tan(sweep / 4),
// counter-clockwise when > 0) or straight edge (bulge 0) from vertex k to vertex k + 1.
struct BulgeVertex {
  Vec2 p;
  double bulge = 0.0;
};

// The convex hull of `centers` grown by `grow` (> 0), counter-clockwise. One distinct center
// gives a circle (two half arcs); collinear centers a slot. Empty when `centers` is empty.
std::vector<BulgeVertex> rounded_hull(const std::vector<Vec2>& centers, double grow);

// The outline of a rounded polygon (geometry/contact_shape.hpp) placed in the world: `poly` its
// vertices in the world frame, grown by r >= 0, counter-clockwise. At a convex vertex an exact arc
// (a bulge) from one edge's outward normal to the next one's; at a reflex vertex the meeting point
// of the two edges moved out by r (exact while r is small beside the polygon's features). Two
// vertices give a capsule (two half arcs joined by straight edges); r = 0 the polygon itself.
std::vector<BulgeVertex> rounded_polygon_outline(std::vector<Vec2> poly, double r);


}  // namespace vj
