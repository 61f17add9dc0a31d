// Clipping walls to an axis-aligned box, for drawings and CAD (a joint's plates run far past the
// joint so the evaluator never sees their ends; a drawing shows them around the joint only).
#pragma once
#include <vector>

#include "geometry/interval.hpp"
#include "geometry/vec2.hpp"

namespace vj {

struct Box {
  Interval x, y;
};

// A closed polygon clipped to the box (Sutherland-Hodgman: exact for a convex clip window; a
// concave polygon whose part inside the box is disconnected comes out as one outline joined along
// the box's edge). Empty when nothing is inside.
std::vector<Vec2> clip_polygon(const std::vector<Vec2>& polygon, const Box& box);

// An open polyline clipped to the box: the pieces inside, each a polyline of at least 2 points.
std::vector<std::vector<Vec2>> clip_polyline(const std::vector<Vec2>& polyline, const Box& box);

}  // namespace vj
