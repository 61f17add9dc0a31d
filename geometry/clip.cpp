#include "geometry/clip.hpp"

#include <algorithm>

namespace vj {

namespace {

// One Sutherland-Hodgman pass: keep the side of the line `coord(p) * sign <= limit * sign`.
std::vector<Vec2> clip_side(const std::vector<Vec2>& in, bool along_x, double limit, bool keep_below) {
  std::vector<Vec2> out;
  auto c = [&](Vec2 p) { return along_x ? p.x : p.y; };
  auto inside = [&](Vec2 p) { return keep_below ? c(p) <= limit : c(p) >= limit; };
  auto cross_at = [&](Vec2 a, Vec2 b) {
    const double t = (limit - c(a)) / (c(b) - c(a));
    Vec2 p = a + t * (b - a);
    (along_x ? p.x : p.y) = limit;  // exactly on the line
    return p;
  };
  for (std::size_t k = 0; k < in.size(); ++k) {
    const Vec2 a = in[k], b = in[(k + 1) % in.size()];
    const bool ia = inside(a), ib = inside(b);
    if (ia) out.push_back(a);
    if (ia != ib) out.push_back(cross_at(a, b));
  }
  return out;
}

// Consecutive repeated points removed (and the last when it repeats the first).
void drop_repeats(std::vector<Vec2>& p, bool closed) {
  std::vector<Vec2> q;
  for (const Vec2& v : p)
    if (q.empty() || v.x != q.back().x || v.y != q.back().y) q.push_back(v);
  if (closed && q.size() > 1 && q.front().x == q.back().x && q.front().y == q.back().y) q.pop_back();
  p.swap(q);
}

}  // namespace

std::vector<Vec2> clip_polygon(const std::vector<Vec2>& polygon, const Box& box) {
  std::vector<Vec2> p = polygon;
  p = clip_side(p, true, box.x.lo, false);
  p = clip_side(p, true, box.x.hi, true);
  p = clip_side(p, false, box.y.lo, false);
  p = clip_side(p, false, box.y.hi, true);
  drop_repeats(p, true);
  if (p.size() < 3) p.clear();
  return p;
}

std::vector<std::vector<Vec2>> clip_polyline(const std::vector<Vec2>& line, const Box& box) {
  std::vector<std::vector<Vec2>> pieces;
  std::vector<Vec2> cur;
  auto flush = [&] {
    drop_repeats(cur, false);
    if (cur.size() >= 2) pieces.push_back(cur);
    cur.clear();
  };
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    // Liang-Barsky: the part t in [t0, t1] of a + t (b - a) inside the box.
    const Vec2 a = line[k], d = line[k + 1] - line[k];
    double t0 = 0.0, t1 = 1.0;
    bool empty = false;
    auto edge = [&](double p, double q) {  // p t <= q
      if (p == 0.0) { if (q < 0.0) empty = true; return; }
      const double r = q / p;
      if (p < 0.0) t0 = std::max(t0, r);
      else t1 = std::min(t1, r);
    };
    edge(-d.x, a.x - box.x.lo);
    edge(d.x, box.x.hi - a.x);
    edge(-d.y, a.y - box.y.lo);
    edge(d.y, box.y.hi - a.y);
    if (empty || t0 > t1) { flush(); continue; }
    const Vec2 p0 = a + t0 * d, p1 = a + t1 * d;
    if (!cur.empty() && (cur.back().x != p0.x || cur.back().y != p0.y)) flush();
    if (cur.empty()) cur.push_back(p0);
    cur.push_back(p1);
    if (t1 < 1.0) flush();  // leaves the box here
  }
  flush();
  return pieces;
}

}  // namespace vj
