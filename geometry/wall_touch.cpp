#include "geometry/wall_touch.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/angles.hpp"
#include "geometry/convex_pieces.hpp"
#include "geometry/distance.hpp"
#include "geometry/visit_cases.hpp"

namespace vj {

namespace {

// Adds a touch unless one within tol with the same normal is there; a vertex's touch keeps both
// its edges when an edge's touch falls on it.
void add(std::vector<WallTouch>& out, const WallTouch& t, double tol) {
  for (WallTouch& o : out)
    if (norm(o.center - t.center) <= tol && dot(o.normal, t.normal) > 1.0 - 1e-9) {
      if (o.edge_b < 0 && t.edge_b >= 0) o = t;
      return;
    }
  out.push_back(t);
}

// The unit normal from the wall point `foot` toward `p`; where p lies on the wall (a sharp
// polygon's vertex, rounding 0), the wall's own normal on the side of `side`. False when neither
// gives a direction.
bool normal_from(Vec2 foot, Vec2 p, Vec2 a, Vec2 b, Vec2 side, double scale, Vec2& n) {
  const Vec2 d = p - foot;
  const double l = norm(d);
  if (l > 1e-12 * scale) {
    n = (1.0 / l) * d;
    return true;
  }
  Vec2 w = perp(b - a);
  const double lw = norm(w);
  if (!(lw > 0.0)) return false;
  w = (1.0 / lw) * w;
  const double s = dot(side - foot, w);
  if (std::fabs(s) <= 1e-12 * scale) return false;
  n = s > 0.0 ? w : -1.0 * w;
  return true;
}

struct AreaTerms {
  double area = 0.0, perimeter = 0.0;
  bool convex = true;
};
AreaTerms area_terms(const RoundedPolygon& p) {
  AreaTerms t;
  const std::size_t n = p.polygon.size();
  if (n == 2) t.perimeter = 2.0 * norm(p.polygon[1] - p.polygon[0]);
  if (n >= 3) {
    double twice = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      twice += cross(p.polygon[k], p.polygon[(k + 1) % n]);
      t.perimeter += norm(p.polygon[(k + 1) % n] - p.polygon[k]);
    }
    t.area = 0.5 * std::fabs(twice);
    t.convex = convex_orientation(p.polygon) != 0.0;
  }
  return t;
}

}  // namespace

void touch_wall_edge(const ContactShape& s, Vec2 center, double psi, Vec2 a, Vec2 b, double tol, std::vector<WallTouch>& out) {
  std::visit(Cases{[&](const Circle& c) {
                     const PointSegmentResult r = point_segment_distance(center, a, b);
                     const Vec2 foot = a + r.t * (b - a);
                     Vec2 n;
                     if (r.distance <= c.radius + tol && normal_from(foot, center, a, b, center, 1.0 + norm(b - a), n))
                       add(out, {center, n, c.radius, -1, -1}, tol);
                   },
                   [&](const RoundedPolygon& p) {
                     // Beyond the shape's reach from its center: no touch (one distance, not 3 per vertex).
                     if (point_segment_distance(center, a, b).distance > bounding_radius(s) + tol) return;
                     const std::size_t m = p.polygon.size(), edges = m == 1 ? 0 : m == 2 ? 1 : m;
                     std::vector<Vec2> v(m);
                     for (std::size_t k = 0; k < m; ++k) v[k] = center + rotate(p.polygon[k], psi);
                     const double scale = 1.0 + norm(b - a) + bounding_radius(s);
                     // Each vertex within the rounding of the wall edge.
                     for (std::size_t k = 0; k < m; ++k) {
                       const PointSegmentResult r = point_segment_distance(v[k], a, b);
                       Vec2 n;
                       if (r.distance > p.radius + tol || !normal_from(a + r.t * (b - a), v[k], a, b, center, scale, n)) continue;
                       const int before = m == 1 ? -1 : m == 2 ? 0 : static_cast<int>((k + m - 1) % m);
                       const int after = m == 1 ? -1 : m == 2 ? 0 : static_cast<int>(k);
                       add(out, {v[k], n, p.radius, before, m == 2 ? -1 : after}, tol);
                     }
                     // Each end of the wall edge within the rounding of a polygon edge's inside.
                     for (const Vec2 w : {a, b})
                       for (std::size_t e = 0; e < edges; ++e) {
                         const Vec2 e0 = v[e], e1 = v[(e + 1) % m];
                         const PointSegmentResult r = point_segment_distance(w, e0, e1);
                         if (r.distance > p.radius + tol || r.t <= 0.0 || r.t >= 1.0) continue;
                         const Vec2 on = e0 + r.t * (e1 - e0);
                         Vec2 n;
                         if (normal_from(w, on, e0, e1, center, scale, n)) add(out, {on, n, p.radius, static_cast<int>(e), -1}, tol);
                       }
                   }},
             s);
}

std::vector<FaceTouch> flat_faces(const std::vector<WallTouch>& touches, double tol) {
  std::vector<FaceTouch> faces;
  std::vector<int> edges;
  for (const WallTouch& t : touches)
    for (int e : {t.edge_a, t.edge_b})
      if (e >= 0 && std::find(edges.begin(), edges.end(), e) == edges.end()) edges.push_back(e);
  for (int e : edges) {
    // The touches on edge e, grouped by normal: a face is pressed on one wall line.
    std::vector<int> on;
    for (std::size_t k = 0; k < touches.size(); ++k)
      if (touches[k].edge_a == e || touches[k].edge_b == e) on.push_back(static_cast<int>(k));
    std::vector<bool> used(on.size(), false);
    for (std::size_t i = 0; i < on.size(); ++i) {
      if (used[i]) continue;
      FaceTouch f{e, {on[i]}, 0.0};
      for (std::size_t k = i + 1; k < on.size(); ++k)
        if (!used[k] && dot(touches[on[i]].normal, touches[on[k]].normal) > 1.0 - 1e-9) {
          used[k] = true;
          f.touches.push_back(on[k]);
        }
      for (int x : f.touches)
        for (int y : f.touches) f.length = std::max(f.length, norm(touches[x].center - touches[y].center));
      // A face lies flat when its points span more than tol along it, each with the face's normal.
      if (f.touches.size() >= 2 && f.length > tol) {
        const Vec2 along = touches[f.touches[1]].center - touches[f.touches[0]].center;
        bool flat = true;
        for (int x : f.touches) flat = flat && std::fabs(dot(touches[x].normal, along)) <= 1e-6 * norm(along);
        if (flat) faces.push_back(std::move(f));
      }
    }
  }
  return faces;
}

double section_area(const ContactShape& s) {
  return std::visit(Cases{[](const Circle& c) { return kPi * c.radius * c.radius; },
                          [](const RoundedPolygon& p) {
                            const AreaTerms t = area_terms(p);
                            const double r = p.radius;
                            if (t.convex) return t.area + t.perimeter * r + kPi * r * r;
                            const double root = std::sqrt(t.area) + std::sqrt(kPi) * r;
                            return root * root;
                          }},
                    s);
}

double rounding_for_area(const ContactShape& s, double area) {
  if (!(area > 0.0)) return 0.0;
  return std::visit(Cases{[area](const Circle&) { return std::sqrt(area / kPi); },
                          [area](const RoundedPolygon& p) {
                            const AreaTerms t = area_terms(p);
                            if (t.area + 0.0 >= area && t.convex) return 0.0;
                            if (t.convex) {  // pi r^2 + P r + (A - area) = 0, its root >= 0
                              const double c = t.area - area;
                              return (-t.perimeter + std::sqrt(t.perimeter * t.perimeter - 4.0 * kPi * c)) / (2.0 * kPi);
                            }
                            return std::max(0.0, (std::sqrt(area) - std::sqrt(t.area)) / std::sqrt(kPi));
                          }},
                    s);
}

}  // namespace vj
