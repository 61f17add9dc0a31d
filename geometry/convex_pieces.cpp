#include "geometry/convex_pieces.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace vj {

namespace {

double twice_area(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) a += cross(p[k], p[(k + 1) % p.size()]);
  return a;
}

// p inside or on the triangle (a, b, c), counter-clockwise.
bool in_triangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  return cross(b - a, p - a) >= 0.0 && cross(c - b, p - b) >= 0.0 && cross(a - c, p - c) >= 0.0;
}

// A counter-clockwise piece is convex when no turn is to the right.
bool convex_ccw(const std::vector<Vec2>& poly, const std::vector<int>& piece) {
  const std::size_t n = piece.size();
  for (std::size_t k = 0; k < n; ++k)
    if (cross(poly[piece[(k + 1) % n]] - poly[piece[k]], poly[piece[(k + 2) % n]] - poly[piece[(k + 1) % n]]) < 0.0) return false;
  return true;
}

}  // namespace

std::vector<std::vector<int>> convex_pieces(const std::vector<Vec2>& poly) {
  const int n = static_cast<int>(poly.size());
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) order[static_cast<std::size_t>(k)] = k;
  if (twice_area(poly) < 0.0) std::reverse(order.begin(), order.end());
  if (convex_ccw(poly, order)) return {order};
  // Ear clipping: a convex corner whose triangle holds no other vertex.
  std::vector<std::vector<int>> pieces;
  std::vector<int> left = order;
  while (left.size() > 3) {
    const std::size_t m = left.size();
    bool clipped = false;
    for (std::size_t k = 0; k < m && !clipped; ++k) {
      const int a = left[(k + m - 1) % m], b = left[k], c = left[(k + 1) % m];
      if (cross(poly[b] - poly[a], poly[c] - poly[b]) <= 0.0) continue;  // reflex or flat: no ear
      bool empty = true;
      for (int v : left)
        if (v != a && v != b && v != c && in_triangle(poly[v], poly[a], poly[b], poly[c])) empty = false;
      if (!empty) continue;
      pieces.push_back({a, b, c});
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) {  // only flat corners left (collinear vertices): the rest as one piece
      break;
    }
  }
  pieces.push_back(left);
  for (const std::vector<int>& piece : pieces)
    if (!convex_ccw(poly, piece)) return {};  // degenerate (flat corners only): no cut found
  // Hertel-Mehlhorn: join two pieces across a shared diagonal while the union stays convex.
  for (bool joined = true; joined;) {
    joined = false;
    for (std::size_t i = 0; i < pieces.size() && !joined; ++i)
      for (std::size_t j = i + 1; j < pieces.size() && !joined; ++j) {
        const std::vector<int>& p = pieces[i];
        const std::vector<int>& q = pieces[j];
        // A shared edge: p has u -> v, q has v -> u.
        for (std::size_t a = 0; a < p.size() && !joined; ++a) {
          const int u = p[a], v = p[(a + 1) % p.size()];
          for (std::size_t b = 0; b < q.size() && !joined; ++b) {
            if (q[b] != v || q[(b + 1) % q.size()] != u) continue;
            std::vector<int> merged;
            for (std::size_t k = 0; k < p.size(); ++k) merged.push_back(p[(a + 1 + k) % p.size()]);  // v ... u
            for (std::size_t k = 2; k < q.size(); ++k) merged.push_back(q[(b + k) % q.size()]);      // after u, before v
            if (convex_ccw(poly, merged)) {
              pieces[i] = merged;
              pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(j));
              joined = true;
            }
          }
        }
      }
  }
  return pieces;
}

// +1 for a convex polygon counter-clockwise, -1 clockwise, 0 when it is not convex (three or more
// vertices; turns of zero, collinear vertices, count as either).
double convex_orientation(const std::vector<Vec2>& poly) {
  const std::size_t n = poly.size();
  int sign = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = cross(poly[(k + 1) % n] - poly[k], poly[(k + 2) % n] - poly[(k + 1) % n]);
    const int s = t > 0.0 ? 1 : t < 0.0 ? -1 : 0;
    if (s != 0 && sign != 0 && s != sign) return 0.0;
    if (s != 0) sign = s;
  }
  return sign;
}

const std::vector<std::vector<int>>& cached_convex_pieces(const std::vector<Vec2>& poly) {
  struct Entry {
    std::vector<Vec2> poly;
    std::vector<std::vector<int>> pieces;
  };
  thread_local std::array<Entry, 8> cache;
  thread_local std::size_t next = 0;
  const auto same = [&poly](const Entry& e) {
    return e.poly.size() == poly.size() && std::equal(poly.begin(), poly.end(), e.poly.begin(), [](Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; });
  };
  for (const Entry& e : cache)
    if (same(e)) return e.pieces;
  Entry& e = cache[next];
  next = (next + 1) % cache.size();
  e.poly = poly;
  e.pieces = convex_pieces(poly);
  return e.pieces;
}

}  // namespace vj
