#include "geometry/distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry/angles.hpp"
#include "geometry/wall_piece.hpp"

namespace vj {

namespace {
constexpr double kTwoPi = 2.0 * kPi;

}  // namespace

PointSegmentResult point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len2 = dot(d, d);
  if (len2 == 0.0) return {norm(p - a), 0.0};  // degenerate segment: a point
  const double t = std::clamp(dot(p - a, d) / len2, 0.0, 1.0);
  return {norm(p - (a + t * d)), t};
}

SegmentSegmentResult segment_segment_distance(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1) {
  // Proper or touching intersection: orientation tests; then the minimum is at an end point.
  const Vec2 r = p1 - p0, s = q1 - q0;
  const double denom = cross(r, s);
  if (denom != 0.0) {
    const double t_p = cross(q0 - p0, s) / denom;
    const double t_q = cross(q0 - p0, r) / denom;
    if (t_p >= 0.0 && t_p <= 1.0 && t_q >= 0.0 && t_q <= 1.0) return {0.0, t_p, t_q};
  }
  SegmentSegmentResult best;
  best.distance = std::numeric_limits<double>::infinity();
  auto consider = [&best](double dist, double s_, double t_) {
    if (dist < best.distance) best = {dist, s_, t_};
  };
  auto a = point_segment_distance(p0, q0, q1);
  consider(a.distance, 0.0, a.t);
  a = point_segment_distance(p1, q0, q1);
  consider(a.distance, 1.0, a.t);
  a = point_segment_distance(q0, p0, p1);
  consider(a.distance, a.t, 0.0);
  a = point_segment_distance(q1, p0, p1);
  consider(a.distance, a.t, 1.0);
  return best;
}

Vec2 Arc::point_at(double angle) const {
  return center + radius * Vec2{std::cos(angle), std::sin(angle)};
}

bool Arc::spans(double angle) const {
  if (sweep >= kTwoPi) return true;
  return wrap_0_2pi(angle - start) <= sweep;
}

bool Arc::spans_direction(Vec2 v) const {
  if (has_dirs) return cross(d0, v) >= 0.0 && cross(v, d1) >= 0.0;  // a convex wedge (sweep <= pi)
  if (sweep >= kTwoPi) return true;
  if (sweep > 3.0) return spans(std::atan2(v.y, v.x));  // wide arcs: the angle itself
  // Narrow arcs (sweep <= 3 < pi): v lies between the start and end directions, no atan2.
  const Vec2 s{std::cos(start), std::sin(start)}, e{std::cos(start + sweep), std::sin(start + sweep)};
  return cross(s, v) >= 0.0 && cross(v, e) >= 0.0;
}

double arc_segment_distance(const Arc& arc, Vec2 a, Vec2 b) {
  const Vec2 e0 = arc.start_point(), e1 = arc.end_point();
  double best = std::min(point_segment_distance(e0, a, b).distance,
                         point_segment_distance(e1, a, b).distance);
  if (arc.radius == 0.0 || arc.sweep == 0.0) return best;  // the arc is a point

  // Segment end points against the arc's interior: radial distance where the angle is spanned.
  for (Vec2 p : {a, b}) {
    const Vec2 rel = p - arc.center;
    if (arc.spans_direction(rel)) best = std::min(best, std::fabs(norm(rel) - arc.radius));
  }
  const Vec2 d = b - a;
  const double len = norm(d);
  if (len == 0.0) return best;
  const Vec2 u = (1.0 / len) * d, n = perp(u);

  // Intersections of the circle with the segment (distance zero when on the arc).
  const Vec2 w = a - arc.center;
  const double half_b = dot(w, u), c = dot(w, w) - arc.radius * arc.radius;
  const double disc = half_b * half_b - c;
  if (disc >= 0.0) {
    const double sq = std::sqrt(disc);
    for (double t : {-half_b - sq, -half_b + sq}) {
      if (t < 0.0 || t > len) continue;
      const Vec2 rel = (a + t * u) - arc.center;
      if (arc.spans_direction(rel)) return 0.0;
    }
  }
  // Interior-interior critical points: arc points whose radius is normal to the segment.
  for (double sgn : {-1.0, 1.0}) {
    const Vec2 p = arc.center + (sgn * arc.radius) * n;
    if (!arc.spans_direction(sgn * n)) continue;
    const double t = dot(p - a, u);
    if (t <= 0.0 || t >= len) continue;
    best = std::min(best, std::fabs(dot(p - a, n)));
  }
  return best;
}

bool point_in_polygon(Vec2 p, const Wall& poly) {
  if (poly.has_arcs()) {  // arc edges: their crossings of the ray exactly (geometry/wall_piece.hpp)
    thread_local std::vector<double> xs;
    xs.clear();
    for (std::size_t e = 0; e < poly.edge_count(); ++e) piece_crossings_horizontal(poly.piece(e), p.y, xs);
    bool inside = false;
    for (double x : xs)
      if (p.x < x) inside = !inside;
    return inside;
  }
  bool inside = false;
  const std::size_t n = poly.points.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = poly.points[i], b = poly.points[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x_cross = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x_cross) inside = !inside;
    }
  }
  return inside;
}

PointWallResult point_wall_distance(Vec2 p, const Wall& wall) {
  PointWallResult out;
  out.distance = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < wall.edge_count(); ++e) {
    const double d = point_piece_distance(p, wall.piece(e));
    if (d < out.distance) {
      out.distance = d;
      out.edge = e;
    }
  }
  out.inside = wall.closed && out.distance > 0.0 && point_in_polygon(p, wall);
  return out;
}

}  // namespace vj
