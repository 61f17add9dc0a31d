// Convex hulls, and a segment's distance from one: what the certificates of a shaped contact's
// motion test (objectives/link_slice.cpp, objectives/blocked.cpp) and the link's body outline in CAD
// (cad/link_outline) are made of.
#pragma once
#include <vector>

#include "geometry/vec2.hpp"

namespace vj {

// The convex hull of `points`, counter-clockwise, without repeated or collinear vertices
// (Andrew's monotone chain); 1 or 2 points when they are all one point or on one line.
std::vector<Vec2> convex_hull(std::vector<Vec2> points);
// The same into `hull`, whose storage is reused (the certificates' hot path).
void convex_hull_into(std::vector<Vec2> points, std::vector<Vec2>& hull);

// Distance from the convex polygon (or point, or segment) h, as convex_hull gives it, to segment
// ab: zero when they meet, ab inside h included.
double hull_segment_distance(const std::vector<Vec2>& h, Vec2 a, Vec2 b);

}  // namespace vj
