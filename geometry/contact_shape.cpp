#include "geometry/contact_shape.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "geometry/angles.hpp"
#include "geometry/distance.hpp"
#include "geometry/convex_pieces.hpp"
#include "geometry/polygon_slice.hpp"
#include "geometry/vertical_slice.hpp"
#include "geometry/visit_cases.hpp"

namespace vj {

namespace {
double max_norm(const std::vector<Vec2>& pts) {
  double m = 0.0;
  for (const Vec2& v : pts) m = std::max(m, norm(v));
  return m;
}

std::vector<Vec2> rotated(const std::vector<Vec2>& pts, double psi) {
  std::vector<Vec2> out;
  out.reserve(pts.size());
  for (const Vec2& v : pts) out.push_back(rotate(v, psi));
  return out;
}

// Twice the signed area of a closed polygon (counter-clockwise positive).
double twice_area(const std::vector<Vec2>& pts) {
  double a = 0.0;
  for (std::size_t k = 0; k < pts.size(); ++k) a += cross(pts[k], pts[(k + 1) % pts.size()]);
  return a;
}

// The distance from the center (the origin) to the polygon as a region (its edges, its inside
// with 3 or more vertices), negative inside: minus the distance to its outline.
double signed_center_distance(const std::vector<Vec2>& poly) {
  if (poly.size() == 1) return norm(poly[0]);
  double d = kInf;
  const std::size_t edges = poly.size() == 2 ? 1 : poly.size();
  for (std::size_t k = 0; k < edges; ++k) d = std::min(d, point_segment_distance({0.0, 0.0}, poly[k], poly[(k + 1) % poly.size()]).distance);
  if (poly.size() >= 3 && point_in_polygon({0.0, 0.0}, Wall{poly, true})) return -d;
  return d;
}


// The outline of polygon (+) disk of radius r, counter-clockwise: at each convex vertex an arc
// from one edge's outward normal to the next one's, in steps of at most `step` [rad]; at a reflex
// vertex the meeting point of the two edges moved out by r (right while r is small beside the
// polygon's features). Inscribed: the arcs' points lie on them (chords inside the arcs);
// circumscribed: the arcs' tangent polygons (outside them). A one-vertex polygon is a circle.
std::vector<Vec2> rounded_outline(std::vector<Vec2> poly, double r, double step, DiskFit fit, bool* reflex) {
  std::vector<Vec2> out;
  if (reflex) *reflex = false;
  const std::size_t n = poly.size();
  if (n >= 3 && twice_area(poly) < 0.0) std::reverse(poly.begin(), poly.end());
  if (r <= 0.0) return n >= 3 ? poly : std::vector<Vec2>{};
  auto arc = [&](Vec2 c, double a0, double a1) {
    const int m = std::max(1, static_cast<int>(std::ceil((a1 - a0) / step - 1e-12)));
    const double d = (a1 - a0) / m;
    if (fit == DiskFit::Inscribed) {
      for (int k = 0; k <= m; ++k) out.push_back(c + r * Vec2{std::cos(a0 + k * d), std::sin(a0 + k * d)});
      return;
    }
    const double far = r / std::cos(0.5 * d) * (1.0 + 1e-12);
    out.push_back(c + r * (1.0 + 1e-12) * Vec2{std::cos(a0), std::sin(a0)});
    for (int k = 0; k < m; ++k) out.push_back(c + far * Vec2{std::cos(a0 + (k + 0.5) * d), std::sin(a0 + (k + 0.5) * d)});
    out.push_back(c + r * (1.0 + 1e-12) * Vec2{std::cos(a1), std::sin(a1)});
  };
  if (n == 1) {
    arc(poly[0], 0.0, 2.0 * kPi);
    out.pop_back();  // the full circle's last point is its first
    return out;
  }
  auto normal = [](Vec2 d) { const double l = norm(d); return Vec2{d.y / l, -d.x / l}; };
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 v = poly[k], before = poly[(k + n - 1) % n], after = poly[(k + 1) % n];
    const Vec2 n0 = normal(v - before), n1 = normal(after - v);
    const double turn = cross(v - before, after - v);
    if (n == 2 || turn > 0.0) {  // convex (a capsule's two ends turn by pi)
      const double a0 = std::atan2(n0.y, n0.x);
      double a1 = std::atan2(n1.y, n1.x);
      while (a1 <= a0) a1 += 2.0 * kPi;
      if (n == 2) a1 = a0 + kPi;
      arc(v, a0, a1);
    } else if (turn < 0.0) {
      if (reflex) *reflex = true;
      out.push_back(v + (r / (1.0 + dot(n0, n1))) * (n0 + n1));
    } else {
      out.push_back(v + r * n0);
    }
  }
  return out;
}

}  // namespace

std::string rounded_polygon_problem(const RoundedPolygon& p) {
  std::ostringstream os;
  const std::size_t n = p.polygon.size();
  if (n == 0) return "no vertex (expected 1 to " + std::to_string(kMaxPolygonVertices) + ")";
  if (n > static_cast<std::size_t>(kMaxPolygonVertices))
    return std::to_string(n) + " vertices (expected at most " + std::to_string(kMaxPolygonVertices) + ")";
  if (!std::isfinite(p.radius) || p.radius < 0.0) return "a rounding radius >= 0 is needed";
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(p.polygon[k].x) || !std::isfinite(p.polygon[k].y)) return "vertex " + std::to_string(k) + " is not finite";
  if (n == 1) return "";
  for (std::size_t k = 0; k < n; ++k)
    if (p.polygon[k].x == p.polygon[(k + 1) % n].x && p.polygon[k].y == p.polygon[(k + 1) % n].y && (n > 2 || k == 0))
      return "vertices " + std::to_string(k) + " and " + std::to_string((k + 1) % n) + " are the same point";
  if (n == 2) return "";
  // Simple: two edges meet only where they share a vertex, and there only at it.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = i + 1; k < n; ++k) {
      const Vec2 a = p.polygon[i], b = p.polygon[(i + 1) % n], c = p.polygon[k], d = p.polygon[(k + 1) % n];
      const bool next = k == i + 1, wrap = i == 0 && k == n - 1;
      const double dist = segment_segment_distance(a, b, c, d).distance;
      if (!next && !wrap) {
        if (dist == 0.0) return "edges " + std::to_string(i) + " and " + std::to_string(k) + " cross or touch (not a simple polygon)";
        continue;
      }
      // Neighbours share one vertex: they must not fold back over each other.
      const Vec2 shared = next ? b : a, u = next ? a : b, w = next ? d : c;
      if (cross(u - shared, w - shared) == 0.0 && dot(u - shared, w - shared) > 0.0)
        return "edges " + std::to_string(i) + " and " + std::to_string(k) + " overlap (not a simple polygon)";
    }
  double size = 0.0;
  for (const Vec2& v : p.polygon) size = std::max(size, norm(v - p.polygon[0]));
  if (std::fabs(twice_area(p.polygon)) <= 1e-12 * size * size) return "its vertices lie on one line (no area)";
  return "";
}

std::string shape_kind(const ContactShape& s) {
  return std::visit(Cases{[](const Circle&) { return std::string("circle"); },
                          [](const RoundedPolygon&) { return std::string("rounded_polygon"); }},
                    s);
}

ContactShape scaled_shape(const ContactShape& s, double k) {
  return std::visit(Cases{[k](const Circle& c) { return ContactShape{Circle{k * c.radius}}; },
                          [k](const RoundedPolygon& p) {
                            RoundedPolygon q{{}, k * p.radius};
                            for (const Vec2& v : p.polygon) q.polygon.push_back(k * v);
                            return ContactShape{q};
                          }},
                    s);
}

std::optional<ContactShape> offset_shape(const ContactShape& s, double d) {
  return std::visit(Cases{[d](const Circle& c) -> std::optional<ContactShape> {
                            if (c.radius + d < 0.0) return std::nullopt;
                            return ContactShape{Circle{c.radius + d}};
                          },
                          // Grown: the rounding grows. Shrunk: only the rounding shrinks, while it
                          // lasts (the polygon itself shrunk is another polygon, not built).
                          [d](const RoundedPolygon& p) -> std::optional<ContactShape> {
                            if (p.radius + d < 0.0) return std::nullopt;
                            return ContactShape{RoundedPolygon{p.polygon, p.radius + d}};
                          }},
                    s);
}

double bounding_radius(const ContactShape& s) {
  return std::visit(Cases{[](const Circle& c) { return c.radius; },
                          [](const RoundedPolygon& p) { return max_norm(p.polygon) + p.radius; }},
                    s);
}

double inscribed_radius(const ContactShape& s) {
  // A rounded polygon: the rounding less the center's distance from the polygon (more, inside it).
  return std::visit(Cases{[](const Circle& c) { return c.radius; },
                          [](const RoundedPolygon& p) { return std::max(0.0, p.radius - signed_center_distance(p.polygon)); }},
                    s);
}

double support_distance(const ContactShape& s, double psi, Vec2 dir) {
  return std::visit(Cases{[](const Circle& c) { return c.radius; },
                          [&](const RoundedPolygon& p) {
                            double h = -kInf;
                            for (const Vec2& v : p.polygon) h = std::max(h, dot(rotate(v, psi), dir));
                            return h + p.radius;
                          }},
                    s);
}

void rooms_on_vertical_line(const std::vector<Wall>& walls, const ContactShape& s, double psi, double u,
                            const SliceOptions& opt, std::vector<Interval>& out) {
  // A circle is the same at every rotation: its rooms are those of the walls grown by its radius.
  std::visit(Cases{[&](const Circle& c) { rooms_on_vertical_line(walls, c.radius, u, opt, out); },
                   [&](const RoundedPolygon& p) {
                     thread_local std::vector<Vec2> turned;
                     turned.clear();
                     for (const Vec2& v : p.polygon) turned.push_back(rotate(v, psi));
                     // A polygon that is not convex is taken by its convex pieces (found once per polygon).
                     const std::vector<std::vector<int>>* pieces =
                         p.polygon.size() >= 4 && p.radius > opt.tol ? &cached_convex_pieces(p.polygon) : nullptr;
                     rounded_polygon_rooms(walls, turned, p.radius, u, opt, out, pieces);
                   }},
             s);
}

std::vector<Vec2> shape_polygon(const ContactShape& s, double psi, int n, DiskFit fit) {
  return std::visit(Cases{[&](const Circle& c) {
                      std::vector<Vec2> pts;
                      if (!(c.radius > 0.0)) return pts;
                      // The vertex coordinates are rounded doubles, so the radius is nudged by
                      // 1e-12 (relative) to keep the polygon strictly inside (inscribed) or
                      // outside (circumscribed) the circle despite that rounding.
                      const double rho = fit == DiskFit::Inscribed ? c.radius * (1.0 - 1e-12)
                                                                   : c.radius / std::cos(kPi / n) * (1.0 + 1e-12);
                      pts.reserve(static_cast<std::size_t>(n));
                      for (int k = 0; k < n; ++k) {
                        const double a = 2.0 * kPi * k / n;
                        pts.push_back({rho * std::cos(a), rho * std::sin(a)});
                      }
                      return pts;
                    },
                    // Convex polygons only: a reflex vertex's corner is no polygon's vertex inside
                    // or around the shape that this construction can promise.
                    [&](const RoundedPolygon& p) {
                      bool reflex = false;
                      std::vector<Vec2> pts = rounded_outline(rotated(p.polygon, psi), p.radius, 2.0 * kPi / n, fit, &reflex);
                      if (reflex) throw std::invalid_argument("the CGAL slice takes convex rounded polygons only");
                      return pts;
                    }},
                    s);
}

ShapeOutline shape_outline(const ContactShape& s) {
  return std::visit(Cases{[](const Circle& c) { return ShapeOutline{c.radius, {}}; },
                          [](const RoundedPolygon& p) {
                            // Chords within 1e-3 of the shape's size of the arcs: cos(step / 2) >= 1 - e / r.
                            const double size = std::max(bounding_radius(ContactShape{p}), 1e-300);
                            const double e = 1e-3 * size;
                            const double step = p.radius > e ? 2.0 * std::acos(1.0 - e / p.radius) : kPi / 2;
                            return ShapeOutline{p.radius, rounded_outline(p.polygon, p.radius, step, DiskFit::Inscribed, nullptr)};
                          }},
                    s);
}

// A rounded polygon meets a flat wall at a rounded corner (its rounding radius) or along a flat
// face (no curvature: a flat face's pressure is its load over its length, not Hertz's): the
// corner is the one that decides a pin's size, so the rounding radius is given.
double hertz_radius(const ContactShape& s) {
  return std::visit(Cases{[](const Circle& c) { return c.radius; }, [](const RoundedPolygon& p) { return p.radius; }}, s);
}

double circle_radius(const ContactShape& s) {
  const Circle* c = std::get_if<Circle>(&s);
  return c ? c->radius : -1.0;
}

std::vector<InnerDisk> inner_disks(const ContactShape& s, double spacing) {
  return std::visit(Cases{[](const Circle& c) { return std::vector<InnerDisk>{{{0.0, 0.0}, c.radius}}; },
                          [spacing](const RoundedPolygon& p) {
                            std::vector<InnerDisk> out;
                            if (!(p.radius > 0.0)) return out;
                            const std::size_t n = p.polygon.size(), edges = n == 1 ? 0 : n == 2 ? 1 : n;
                            if (n == 1) out.push_back({p.polygon[0], p.radius});
                            for (std::size_t k = 0; k < edges; ++k) {
                              const Vec2 a = p.polygon[k], b = p.polygon[(k + 1) % n];
                              const int m = std::max(1, static_cast<int>(std::ceil(norm(b - a) / std::max(spacing, 1e-300))));
                              for (int i = 0; i < m; ++i) out.push_back({a + (static_cast<double>(i) / m) * (b - a), p.radius});
                              if (n == 2) out.push_back({b, p.radius});
                            }
                            return out;
                          }},
                    s);
}

std::vector<OutlinePiece> outline_pieces(const ContactShape& s) {
  return std::visit(Cases{[](const Circle&) { return std::vector<OutlinePiece>{{{0.0, 0.0}, {0.0, 0.0}}}; },
                          [](const RoundedPolygon& p) {
                            std::vector<OutlinePiece> out;
                            const std::size_t n = p.polygon.size(), edges = n == 1 ? 1 : n == 2 ? 1 : n;
                            for (std::size_t k = 0; k < edges; ++k) out.push_back({p.polygon[k], p.polygon[(k + 1) % n]});
                            return out;
                          }},
                    s);
}

double piece_radius(const ContactShape& s) {
  return std::visit(Cases{[](const Circle& c) { return c.radius; }, [](const RoundedPolygon& p) { return p.radius; }}, s);
}

std::optional<InnerDisk> as_circle(const ContactShape& s) {
  if (const Circle* c = std::get_if<Circle>(&s)) return InnerDisk{{0.0, 0.0}, c->radius};
  const RoundedPolygon& p = std::get<RoundedPolygon>(s);
  if (p.polygon.size() == 1) return InnerDisk{p.polygon[0], p.radius};
  return std::nullopt;
}

long long shape_work_factor(const ContactShape& s) {
  if (as_circle(s)) return 1;
  const std::size_t n = std::get<RoundedPolygon>(s).polygon.size();
  return 3 * static_cast<long long>(n == 2 ? 1 : n);
}

std::vector<Vec2> shape_family_polygon(const std::string& kind, double size, double angle_deg) {
  std::vector<Vec2> pts;
  if (kind == "capsule") pts = {{-0.5 * size, 0.0}, {0.5 * size, 0.0}};
  else if (kind == "square") pts = {{-0.5 * size, -0.5 * size}, {0.5 * size, -0.5 * size}, {0.5 * size, 0.5 * size}, {-0.5 * size, 0.5 * size}};
  else if (kind == "triangle") {
    const double R = size / std::sqrt(3.0);  // the circumradius
    pts = {{0.0, R}, {-0.5 * size, -0.5 * R}, {0.5 * size, -0.5 * R}};
  }
  else if (kind == "crescent") {
    // The outer half circle of radius size / 2 (5 vertices, counter-clockwise from +x), then back
    // along an inner arc of half its height: a crescent opening toward -y, not convex.
    const double R = 0.5 * size;
    for (int k = 0; k <= 4; ++k) pts.push_back({R * std::cos(k * kPi / 4), R * std::sin(k * kPi / 4)});
    for (int k = 3; k >= 1; --k) pts.push_back({R * std::cos(k * kPi / 4), 0.5 * R * std::sin(k * kPi / 4)});
  }
  for (Vec2& v : pts) v = rotate(v, angle_deg * kDegToRad);
  return pts;
}

}  // namespace vj
