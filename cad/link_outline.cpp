#include "cad/link_outline.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/angles.hpp"

namespace vj {


std::vector<BulgeVertex> rounded_hull(const std::vector<Vec2>& centers, double grow) {
  std::vector<Vec2> h = convex_hull(centers);
  std::vector<BulgeVertex> out;
  if (h.empty()) return out;
  if (h.size() == 1) {  // a circle: two half arcs
    out.push_back({h[0] + Vec2{grow, 0.0}, 1.0});
    out.push_back({h[0] - Vec2{grow, 0.0}, 1.0});
    return out;
  }
  // Edge k runs from h[k] to h[k + 1], pushed out along its right-hand normal (the hull is
  // counter-clockwise, so outward is clockwise of the edge direction). Two centers: edges there
  // and back, a slot.
  const std::size_t n = h.size();
  auto outward = [&](std::size_t k) {
    const Vec2 d = h[(k + 1) % n] - h[k];
    return (1.0 / norm(d)) * Vec2{d.y, -d.x};
  };
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 nin = outward((k + n - 1) % n), nout = outward(k);
    // The arc about h[k] from the incoming edge's offset end to the outgoing edge's offset start,
    // counter-clockwise by the hull's exterior angle there (in (0, pi]).
    const double sweep = std::atan2(cross(nin, nout), dot(nin, nout));
    const double s = sweep > 0.0 ? sweep : (sweep == 0.0 ? 0.0 : sweep + 2.0 * M_PI);
    out.push_back({h[k] + grow * nin, std::tan(s / 4.0)});
    out.push_back({h[k] + grow * nout, 0.0});
  }
  return out;
}

std::vector<BulgeVertex> rounded_polygon_outline(std::vector<Vec2> poly, double r) {
  std::vector<BulgeVertex> out;
  const std::size_t n = poly.size();
  if (n >= 3) {
    double a = 0.0;
    for (std::size_t k = 0; k < n; ++k) a += cross(poly[k], poly[(k + 1) % n]);
    if (a < 0.0) std::reverse(poly.begin(), poly.end());
  }
  if (r <= 0.0) {
    if (n >= 3)
      for (const Vec2& v : poly) out.push_back({v, 0.0});
    return out;
  }
  if (n == 1) return rounded_hull(poly, r);
  auto normal = [](Vec2 d) { const double l = norm(d); return Vec2{d.y / l, -d.x / l}; };
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 v = poly[k], before = poly[(k + n - 1) % n], after = poly[(k + 1) % n];
    const Vec2 n0 = normal(v - before), n1 = normal(after - v);
    const double turn = cross(v - before, after - v);
    if (n == 2 || turn > 0.0) {
      const double sweep = n == 2 ? kPi : std::atan2(cross(n0, n1), dot(n0, n1));
      out.push_back({v + r * n0, std::tan(0.25 * sweep)});
      out.push_back({v + r * n1, 0.0});
    } else if (turn < 0.0) {
      out.push_back({v + (r / (1.0 + dot(n0, n1))) * (n0 + n1), 0.0});
    } else {
      out.push_back({v + r * n0, 0.0});
    }
  }
  return out;
}

}  // namespace vj
