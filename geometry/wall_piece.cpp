#include "geometry/wall_piece.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/angles.hpp"
#include "geometry/convex_hull.hpp"

namespace vj {

namespace {

// The arc's ends in its counter-clockwise order, as the piece's own vertices (not recomputed
// from angles, so that neighbours meet them exactly).
void ends_ccw(const WallPiece& w, Vec2& e0, Vec2& e1) {
  e0 = w.bulge > 0.0 ? w.a : w.b;
  e1 = w.bulge > 0.0 ? w.b : w.a;
}

// Calls f(p, q, side) for each part of the arc monotone along the axis (0: x, 1: y), in order:
// an arc of at most a half circle turns back at most once, where its direction from the center is
// (1, 0) or (-1, 0) for x ((0, 1) or (0, -1) for y); side is the sign of the part's other
// coordinate about the center (its half of the circle).
template <class F>
void monotone_parts(const WallPiece& w, const Arc& arc, int axis, F&& f) {
  Vec2 e0, e1;
  ends_ccw(w, e0, e1);
  auto side_of = [&](Vec2 p, Vec2 q) {
    Vec2 m = (p - arc.center) + (q - arc.center);  // toward the part's middle (sweep below pi)
    if (norm(m) < 1e-9 * arc.radius) m = perp(p - arc.center);  // a half circle: a quarter turn on
    return axis == 0 ? m.y : m.x;
  };
  for (double sg : {1.0, -1.0}) {
    const Vec2 dir = axis == 0 ? Vec2{sg, 0.0} : Vec2{0.0, sg};
    if (cross(arc.d0, dir) > 0.0 && cross(dir, arc.d1) > 0.0) {  // strictly inside: it turns back there
      const Vec2 t = axis == 0 ? Vec2{arc.center.x + sg * arc.radius, arc.center.y} : Vec2{arc.center.x, arc.center.y + sg * arc.radius};
      f(e0, t, side_of(e0, t));
      f(t, e1, side_of(t, e1));
      return;
    }
  }
  f(e0, e1, side_of(e0, e1));
}
// Where the circles of two arcs cross (0 or 2 points; concentric: none), into x.
int circle_crossings(const Arc& a, const Arc& b, Vec2 (&x)[2]) {
  const Vec2 d = b.center - a.center;
  const double dist = norm(d), ra = a.radius, rb = b.radius;
  if (dist == 0.0 || dist > ra + rb || dist < std::fabs(ra - rb)) return 0;
  const Vec2 u = (1.0 / dist) * d;
  const double along = (dist * dist + ra * ra - rb * rb) / (2.0 * dist);
  const double h = std::sqrt(std::max(ra * ra - along * along, 0.0));
  x[0] = a.center + along * u - h * perp(u);
  x[1] = a.center + along * u + h * perp(u);
  return 2;
}
}  // namespace

Arc piece_arc_wedge(const WallPiece& w) {
  const Vec2 c = w.b - w.a;
  const double len = norm(c), bb = w.bulge;
  if (len == 0.0 || bb == 0.0) return Arc{w.a, 0.0, 0.0, 0.0};
  const Vec2 n = (1.0 / len) * perp(c), m = 0.5 * (w.a + w.b);
  Arc arc;
  arc.center = m + (len * (1.0 - bb * bb) / (4.0 * bb)) * n;
  arc.radius = len * (1.0 + bb * bb) / (4.0 * std::fabs(bb));
  arc.start = arc.sweep = std::numeric_limits<double>::quiet_NaN();
  arc.d0 = (1.0 / arc.radius) * ((bb > 0.0 ? w.a : w.b) - arc.center);
  arc.d1 = (1.0 / arc.radius) * ((bb > 0.0 ? w.b : w.a) - arc.center);
  arc.has_dirs = true;
  return arc;
}

Arc piece_arc(const WallPiece& w) {
  Arc arc = piece_arc_wedge(w);
  if (!arc.has_dirs) return arc;  // a point
  arc.sweep = 4.0 * std::atan(std::fabs(w.bulge));
  const Vec2 s = (w.bulge > 0.0 ? w.a : w.b) - arc.center;
  arc.start = std::atan2(s.y, s.x);
  return arc;
}

PieceBox arc_piece_box(const WallPiece& w) {
  PieceBox b{std::min(w.a.x, w.b.x), std::max(w.a.x, w.b.x), std::min(w.a.y, w.b.y), std::max(w.a.y, w.b.y)};
  const Arc arc = piece_arc(w);
  const Vec2 dirs[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  for (const Vec2& d : dirs)
    if (arc.spans_direction(d)) {
      const Vec2 p = arc.center + arc.radius * d;
      b.x0 = std::min(b.x0, p.x), b.x1 = std::max(b.x1, p.x), b.y0 = std::min(b.y0, p.y), b.y1 = std::max(b.y1, p.y);
    }
  return b;
}

PiecePoint closest_on_piece(Vec2 p, const WallPiece& w) {
  if (w.straight()) {
    const PointSegmentResult r = point_segment_distance(p, w.a, w.b);
    return {w.a + r.t * (w.b - w.a), r.distance};
  }
  PiecePoint best{w.a, norm(p - w.a)};
  if (norm(p - w.b) < best.distance) best = {w.b, norm(p - w.b)};
  const Arc arc = piece_arc(w);
  const Vec2 rel = p - arc.center;
  const double d = norm(rel);
  if (d > 0.0 && arc.spans_direction(rel)) {
    const double radial = std::fabs(d - arc.radius);
    if (radial < best.distance) best = {arc.center + (arc.radius / d) * rel, radial};
  }
  return best;
}


namespace {
double point_arc_distance(Vec2 p, const Arc& arc) {
  const Vec2 e0 = arc.start_point(), e1 = arc.end_point();
  double best = std::min(norm(p - e0), norm(p - e1));
  const Vec2 rel = p - arc.center;
  if (arc.radius > 0.0 && arc.sweep > 0.0 && arc.spans_direction(rel)) best = std::min(best, std::fabs(norm(rel) - arc.radius));
  return best;
}
}  // namespace

double arc_arc_distance(const Arc& a, const Arc& b) {
  // The minimum is at an end of one (against the other), at a crossing (0), or at two interior
  // points whose joining line is normal to both: on the line through both centers.
  double best = std::min({point_arc_distance(a.start_point(), b), point_arc_distance(a.end_point(), b),
                          point_arc_distance(b.start_point(), a), point_arc_distance(b.end_point(), a)});
  if (a.radius == 0.0 || a.sweep == 0.0 || b.radius == 0.0 || b.sweep == 0.0) return best;
  const Vec2 d = b.center - a.center;
  const double dist = norm(d);
  if (dist == 0.0) {  // concentric: |Ra - Rb| along any direction both span
    const Vec2 sa = a.has_dirs ? a.d0 : Vec2{std::cos(a.start), std::sin(a.start)}, sb = b.has_dirs ? b.d0 : Vec2{std::cos(b.start), std::sin(b.start)};
    if (b.spans_direction(sa) || a.spans_direction(sb)) best = std::min(best, std::fabs(a.radius - b.radius));
    return best;
  }
  const Vec2 u = (1.0 / dist) * d;
  for (double sa : {-1.0, 1.0})
    for (double sb : {-1.0, 1.0})
      if (a.spans_direction(sa * u) && b.spans_direction(sb * u))
        best = std::min(best, norm((a.center + (sa * a.radius) * u) - (b.center + (sb * b.radius) * u)));
  // Crossings of the two circles.
  Vec2 x[2];
  const int n = circle_crossings(a, b, x);
  for (int k = 0; k < n; ++k)
    if (a.spans_direction(x[k] - a.center) && b.spans_direction(x[k] - b.center)) return 0.0;
  return best;
}


void piece_on_vertical_line(const WallPiece& w, double rho, double u, std::vector<Interval>& out) {
  piece_on_vertical_line(w, piece_arc_wedge(w), rho, u, out);
}

void piece_on_vertical_line(const WallPiece& w, const Arc& arc, double rho, double u, std::vector<Interval>& out) {
  auto disk = [&](Vec2 p) {
    const double dx = u - p.x;
    if (std::fabs(dx) < rho) {
      const double h = std::sqrt(rho * rho - dx * dx);
      out.push_back({p.y - h, p.y + h});
    }
  };
  disk(w.a);
  disk(w.b);
  if (arc.radius == 0.0) return;
  const double dx = u - arc.center.x, R = arc.radius;
  if (std::fabs(dx) >= R + rho) return;
  // The wedge of directions the arc spans (convex: sweep <= pi), met by the line, in t = Y - cy.
  double t_lo = -kInf, t_hi = kInf;
  const Vec2 s = arc.d0, e = arc.d1;
  // cross(s, v) >= 0 with v = (dx, t): s.x t >= s.y dx.
  if (s.x > 0.0) t_lo = std::max(t_lo, s.y * dx / s.x);
  else if (s.x < 0.0) t_hi = std::min(t_hi, s.y * dx / s.x);
  else if (s.y * dx > 0.0) return;
  // cross(v, e) >= 0: e.x t <= e.y dx.
  if (e.x > 0.0) t_hi = std::min(t_hi, e.y * dx / e.x);
  else if (e.x < 0.0) t_lo = std::max(t_lo, e.y * dx / e.x);
  else if (e.y * dx < 0.0) return;
  if (t_lo > t_hi) return;
  // The open annulus R - rho < |v| < R + rho on the line.
  const double ho = std::sqrt((R + rho) * (R + rho) - dx * dx);
  const double hi = R > rho && std::fabs(dx) < R - rho ? std::sqrt((R - rho) * (R - rho) - dx * dx) : -1.0;
  auto part = [&](double lo, double hi_) {
    const Interval k = intersect({lo, hi_}, {t_lo, t_hi});
    if (!k.empty()) out.push_back({arc.center.y + k.lo, arc.center.y + k.hi});
  };
  if (hi < 0.0) {
    part(-ho, ho);
  } else {
    part(-ho, -hi);
    part(hi, ho);
  }
}

void piece_crossings_vertical(const WallPiece& w, double u, std::vector<double>& ys) {
  if (w.straight()) {
    const Vec2 a = w.a, b = w.b;
    if ((a.x <= u) != (b.x <= u)) ys.push_back(a.y + (u - a.x) * (b.y - a.y) / (b.x - a.x));
    return;
  }
  piece_crossings_vertical(w, piece_arc_wedge(w), u, ys);
}

void piece_crossings_vertical(const WallPiece& w, const Arc& arc, double u, std::vector<double>& ys) {
  monotone_parts(w, arc, 0, [&](Vec2 p, Vec2 q, double side) {
    if ((p.x <= u) == (q.x <= u)) return;
    const double dx = u - arc.center.x, h = std::sqrt(std::max(arc.radius * arc.radius - dx * dx, 0.0));
    ys.push_back(side > 0.0 ? arc.center.y + h : arc.center.y - h);
  });
}

void piece_crossings_horizontal(const WallPiece& w, double y, std::vector<double>& xs) {
  if (w.straight()) {
    const Vec2 a = w.a, b = w.b;
    if ((a.y > y) != (b.y > y)) xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
    return;
  }
  const Arc arc = piece_arc_wedge(w);
  monotone_parts(w, arc, 1, [&](Vec2 p, Vec2 q, double side) {
    if ((p.y > y) == (q.y > y)) return;
    const double dy = y - arc.center.y, h = std::sqrt(std::max(arc.radius * arc.radius - dy * dy, 0.0));
    xs.push_back(side > 0.0 ? arc.center.x + h : arc.center.x - h);
  });
}

void piece_points_on_vertical_line(const WallPiece& w, double u, std::vector<double>& ys) {
  const Arc arc = piece_arc(w);
  const double dx = u - arc.center.x;
  if (!(std::fabs(dx) <= arc.radius)) return;
  const double h = std::sqrt(arc.radius * arc.radius - dx * dx);
  for (double t : {-h, h})
    if (arc.spans_direction(Vec2{dx, t})) ys.push_back(arc.center.y + t);
  for (Vec2 p : {w.a, w.b})
    if (p.x == u) ys.push_back(p.y);
}

void arc_meets_piece(const Arc& a, const WallPiece& w, std::vector<double>& offsets) {
  auto add = [&](Vec2 p) {
    const Vec2 rel = p - a.center;
    const double off = wrap_0_2pi(std::atan2(rel.y, rel.x) - a.start);
    if (off <= a.sweep) offsets.push_back(off);
  };
  if (w.straight()) {
    const Vec2 d = w.b - w.a;
    const double len2 = dot(d, d);
    if (len2 == 0.0) return;
    const Vec2 m = w.a - a.center;
    const double half_b = dot(m, d) / len2, c = (dot(m, m) - a.radius * a.radius) / len2;
    const double disc = half_b * half_b - c;
    if (disc < 0.0) return;
    for (double t : {-half_b - std::sqrt(disc), -half_b + std::sqrt(disc)})
      if (t >= 0.0 && t <= 1.0) add(w.a + t * d);
    return;
  }
  const Arc b = piece_arc(w);
  Vec2 x[2];
  const int n = circle_crossings(a, b, x);
  for (int k = 0; k < n; ++k)
    if (b.spans_direction(x[k] - b.center)) add(x[k]);
}

Wall flattened(const Wall& w, double tol) {
  if (!w.has_arcs()) return w;
  Wall out;
  out.closed = w.closed;
  for (std::size_t e = 0; e < w.edge_count(); ++e) {
    const WallPiece p = w.piece(e);
    out.points.push_back(p.a);
    if (p.straight()) continue;
    const Arc arc = piece_arc(p);
    // Inscribed chords of sweep phi each, sagitta R (1 - cos(phi / 2)) <= tol.
    const double phi_max = tol >= arc.radius ? kPi : 2.0 * std::acos(1.0 - tol / arc.radius);
    const int n = std::clamp(static_cast<int>(std::ceil(arc.sweep / std::max(phi_max, 1e-9))), 1, 4096);
    for (int k = 1; k < n; ++k) {
      const double f = static_cast<double>(k) / n;
      out.points.push_back(p.bulge > 0.0 ? arc.point_at(arc.start + f * arc.sweep) : arc.point_at(arc.start + (1.0 - f) * arc.sweep));
    }
  }
  if (!w.closed && !w.points.empty()) out.points.push_back(w.points.back());
  return out;
}

}  // namespace vj

namespace vj {
double hull_piece_distance(const std::vector<Vec2>& h, const WallPiece& w) {
  if (w.straight()) return hull_segment_distance(h, w.a, w.b);
  if (h.size() == 1) return point_piece_distance(h[0], w);
  const Arc arc = piece_arc(w);
  double d = kInf;
  const std::size_t edges = h.size() == 2 ? 1 : h.size();
  for (std::size_t e = 0; e < edges; ++e) d = std::min(d, arc_segment_distance(arc, h[e], h[(e + 1) % h.size()]));
  if (d == 0.0 || h.size() < 3) return d;
  for (std::size_t e = 0; e < h.size(); ++e)
    if (cross(h[(e + 1) % h.size()] - h[e], w.a - h[e]) < 0.0) return d;
  return 0.0;
}
}  // namespace vj

namespace vj {
namespace {
// Where |p0 + s d - q| < rad, as an open interval of s (empty: lo > hi).
Interval within_disk(Vec2 p0, Vec2 d, Vec2 q, double rad) {
  const double A = dot(d, d), B = dot(d, p0 - q), C = dot(p0 - q, p0 - q) - rad * rad;
  if (A == 0.0) return C < 0.0 ? Interval{-kInf, kInf} : Interval{kInf, -kInf};
  const double disc = B * B - A * C;
  if (disc <= 0.0) return {kInf, -kInf};
  const double sq = std::sqrt(disc);
  return {(-B - sq) / A, (-B + sq) / A};
}
}  // namespace

void segment_meets_arc(Vec2 p0, Vec2 p1, const WallPiece& w, std::vector<SegmentMeet>& out) {
  const Arc arc = piece_arc(w);
  const Vec2 d = p1 - p0;
  const double A = dot(d, d);
  if (A == 0.0) return;
  const Vec2 m = p0 - arc.center;
  const double B = dot(m, d), C = dot(m, m) - arc.radius * arc.radius, disc = B * B - A * C;
  if (disc < 0.0) return;
  const double sq = std::sqrt(disc);
  for (double s : {(-B - sq) / A, (-B + sq) / A})
    if (s >= 0.0 && s <= 1.0 && arc.spans_direction((p0 + s * d) - arc.center)) out.push_back({s, disc == 0.0});
}

double first_within_arc(Vec2 p0, Vec2 p1, const WallPiece& w, double need) {
  const Vec2 d = p1 - p0;
  double best = kInf;
  auto take = [&](Interval k) {
    k = intersect(k, {0.0, 1.0});
    if (!k.empty()) best = std::min(best, k.lo);
  };
  take(within_disk(p0, d, w.a, need));
  take(within_disk(p0, d, w.b, need));
  const Arc arc = piece_arc(w);
  // The wedge the arc spans, met by the line: cross(s_dir, p(s) - c) >= 0, cross(p(s) - c, e_dir) >= 0.
  const Vec2 sd = arc.d0, ed = arc.d1;
  const Vec2 m = p0 - arc.center;
  Interval wedge{-kInf, kInf};
  auto half = [&](double c0, double c1) {  // c0 + c1 s >= 0
    if (c1 > 0.0) wedge.lo = std::max(wedge.lo, -c0 / c1);
    else if (c1 < 0.0) wedge.hi = std::min(wedge.hi, -c0 / c1);
    else if (c0 < 0.0) wedge = {kInf, -kInf};
  };
  half(cross(sd, m), cross(sd, d));
  half(cross(m, ed), cross(d, ed));
  if (wedge.empty()) return best == kInf ? -1.0 : best;
  const Interval outer = within_disk(p0, d, arc.center, arc.radius + need);
  const Interval inner = arc.radius > need ? within_disk(p0, d, arc.center, arc.radius - need) : Interval{kInf, -kInf};
  if (inner.empty()) {
    take(intersect(outer, wedge));
  } else {
    take(intersect({outer.lo, inner.lo}, wedge));
    take(intersect({inner.hi, outer.hi}, wedge));
  }
  return best == kInf ? -1.0 : best;
}
}  // namespace vj
