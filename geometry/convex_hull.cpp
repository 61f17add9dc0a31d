#include "geometry/convex_hull.hpp"

#include <algorithm>

#include "geometry/angles.hpp"
#include "geometry/distance.hpp"

namespace vj {

std::vector<Vec2> convex_hull(std::vector<Vec2> p) {
  std::vector<Vec2> h;
  convex_hull_into(std::move(p), h);
  return h;
}

void convex_hull_into(std::vector<Vec2> p, std::vector<Vec2>& h) {
  std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  p.erase(std::unique(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }), p.end());
  if (p.size() < 3) {
    h = p;
    return;
  }
  h.assign(2 * p.size(), Vec2{});
  std::size_t k = 0;
  auto turn = [&](Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); };
  for (std::size_t i = 0; i < p.size(); ++i) {  // lower chain
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {  // upper chain
    while (k >= t && turn(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);  // the last point repeats the first
}

double hull_segment_distance(const std::vector<Vec2>& h, Vec2 a, Vec2 b) {
  if (h.size() == 1) return point_segment_distance(h[0], a, b).distance;
  double d = kInf;
  const std::size_t edges = h.size() == 2 ? 1 : h.size();
  for (std::size_t e = 0; e < edges; ++e) d = std::min(d, segment_segment_distance(h[e], h[(e + 1) % h.size()], a, b).distance);
  if (d == 0.0 || h.size() < 3) return d;
  // ab inside the hull (then both ends are): a on the inner side of every edge of the
  // counter-clockwise hull (on an edge it met the hull above).
  for (std::size_t e = 0; e < h.size(); ++e)
    if (cross(h[(e + 1) % h.size()] - h[e], a - h[e]) < 0.0) return d;
  return 0.0;
}

}  // namespace vj
