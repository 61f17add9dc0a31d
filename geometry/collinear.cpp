#include "geometry/collinear.hpp"

#include <cmath>

namespace vj {

namespace {
bool straight_through(Vec2 a, Vec2 b, Vec2 c) {
  const Vec2 d1 = b - a, d2 = c - b;
  const double cr = d1.x * d2.y - d1.y * d2.x, dt = dot(d1, d2);
  return dt > 0.0 && std::fabs(cr) <= 1e-12 * norm(d1) * norm(d2);
}
}  // namespace

Wall merge_collinear(const Wall& w) {
  Wall out{{}, w.closed};
  const std::size_t n = w.points.size();
  if (n < 3 || w.has_arcs()) return w;  // an arc's ends are its own: a wall with arcs is kept as drawn
  for (std::size_t k = 0; k < n; ++k) {
    const bool end = !w.closed && (k == 0 || k + 1 == n);
    if (!end) {
      // The previous kept vertex (not the raw one), so that a run of pieces folds into one edge.
      const Vec2 prev = out.points.empty() ? w.points[(k + n - 1) % n] : out.points.back();
      if (straight_through(prev, w.points[k], w.points[(k + 1) % n])) continue;
    }
    out.points.push_back(w.points[k]);
  }
  // A closed wall: the first vertex may be straight through between the last kept and the second.
  if (w.closed && out.points.size() > 3 && straight_through(out.points.back(), out.points[0], out.points[1]))
    out.points.erase(out.points.begin());
  if (w.closed && out.points.size() < 3) return w;  // degenerate (all on one line): leave as given
  return out;
}

}  // namespace vj
