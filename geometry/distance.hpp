// Closed-form distance queries between points, segments and circular arcs (Box2D style:
// plain inputs, plain outputs, degenerate cases handled explicitly).
#pragma once
#include "geometry/shapes.hpp"
#include "geometry/vec2.hpp"

namespace vj {

struct PointSegmentResult {
  double distance = 0.0;  // Euclidean distance [length]
  double t = 0.0;         // closest point = a + t (b - a), t in [0, 1]; 0 for a zero-length segment
};
PointSegmentResult point_segment_distance(Vec2 p, Vec2 a, Vec2 b);

struct SegmentSegmentResult {
  double distance = 0.0;  // [length]; 0 when the segments touch or cross
  double s = 0.0;         // closest point on the first segment  = p0 + s (p1 - p0)
  double t = 0.0;         // closest point on the second segment = q0 + t (q1 - q0)
};
SegmentSegmentResult segment_segment_distance(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1);

// A circular arc: center o, radius r >= 0, from polar angle start [rad] counter-clockwise by
// sweep in [0, 2 pi]. r == 0 or sweep == 0 degenerate to a point, handled as such.
struct Arc {
  Vec2 center;
  double radius = 0.0;
  double start = 0.0;
  double sweep = 0.0;
  // Optional: the unit directions from the center to the start and the end, when the arc was made
  // from its end points (geometry/wall_piece.hpp: piece_arc) and sweeps at most pi; the queries
  // then test directions against them without trigonometry, and take its ends as they were given.
  Vec2 d0 = {}, d1 = {};
  bool has_dirs = false;
  Vec2 point_at(double angle) const;
  Vec2 start_point() const { return has_dirs ? center + radius * d0 : point_at(start); }
  Vec2 end_point() const { return has_dirs ? center + radius * d1 : point_at(start + sweep); }
  bool spans(double angle) const;  // whether polar angle `angle` lies on the arc
  bool spans_direction(Vec2 v) const;  // whether direction v (from the center) points onto the arc
};
// Exact minimum distance between the arc and segment ab: the minimum over the arc's end points,
// the segment's end points, the arc's points normal to the segment, and zero on an intersection.
double arc_segment_distance(const Arc& arc, Vec2 a, Vec2 b);

// Whether p is strictly inside the closed polygon `poly` (even-odd rule).
bool point_in_polygon(Vec2 p, const Wall& poly);

// Distance from p to the wall's polyline, and whether p is inside it (closed walls only).
struct PointWallResult {
  double distance = 0.0;  // to the outline [length]
  bool inside = false;    // strictly inside a closed wall's outline
  std::size_t edge = 0;   // index of the nearest edge
};
PointWallResult point_wall_distance(Vec2 p, const Wall& wall);

}  // namespace vj
