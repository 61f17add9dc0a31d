#include "geometry/face_moves.hpp"

#include <cmath>

namespace vj {

namespace {

double signed_area(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

struct Line {
  Vec2 p;  // a point on it
  Vec2 u;  // unit direction
};

Vec2 project(Vec2 v, const Line& l) { return l.p + l.u * dot(v - l.p, l.u); }

}  // namespace

Vec2 outward_normal(const Wall& w, std::size_t e) {
  const Vec2 d = w.edge_end(e) - w.edge_start(e);
  const double len = norm(d);
  if (len == 0.0) return {0.0, 0.0};
  const Vec2 left = perp(d) * (1.0 / len);
  if (!w.closed) return left;
  return signed_area(w.points) > 0.0 ? left * -1.0 : left;
}

Wall moved_faces(const Wall& w, const std::vector<FaceMove>& moves) {
  const std::size_t m = w.edge_count();
  std::vector<double> offset(m, 0.0), turn(m, 0.0);
  std::vector<Vec2> pivot(m);
  std::vector<bool> moved(m, false);
  for (const FaceMove& f : moves) {
    if (f.edge >= m || (f.offset == 0.0 && f.turn == 0.0)) continue;
    offset[f.edge] += f.offset;
    turn[f.edge] += f.turn;
    pivot[f.edge] = f.pivot;
    moved[f.edge] = true;
  }
  std::vector<Line> line(m);
  for (std::size_t e = 0; e < m; ++e) {
    const Vec2 a = w.edge_start(e), b = w.edge_end(e);
    const double len = norm(b - a);
    line[e] = {a, len > 0.0 ? (b - a) * (1.0 / len) : Vec2{1.0, 0.0}};
    if (!moved[e]) continue;
    // Offset along the drawn normal, then turn about the (offset) pivot.
    line[e] = {pivot[e] + outward_normal(w, e) * offset[e], rotate(line[e].u, turn[e])};
  }
  Wall out = w;
  out.points.clear();
  out.bulges.clear();
  // A wall with arcs keeps each edge's bulge with the point its edge starts from; a step between
  // parallel moved faces is straight. (Faces beside an arc are not moved: synth/analysis/tolerance.)
  auto push = [&](Vec2 p, double bulge) {
    out.points.push_back(p);
    if (w.has_arcs()) out.bulges.push_back(bulge);
  };
  const std::size_t n = w.points.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 v = w.points[k];
    // The edges that meet at vertex k: the one ending there and the one starting there.
    const bool has_in = w.closed || k > 0, has_out = w.closed || k + 1 < n;
    const std::size_t ein = (k + m - 1) % m, eout = k % m;
    const double b = w.edge_bulge(eout);  // the open wall's last point has none; trimmed below
    const bool in_moved = has_in && moved[ein], out_moved = has_out && moved[eout];
    if (!in_moved && !out_moved) {
      push(v, b);
      continue;
    }
    if (has_in && has_out) {
      const Line& l1 = line[ein];
      const Line& l2 = line[eout];
      const double s = cross(l1.u, l2.u);
      if (std::fabs(s) > 1e-6) {
        push(l1.p + l1.u * (cross(l2.p - l1.p, l2.u) / s), b);
        continue;
      }
      const Vec2 p1 = project(v, l1), p2 = project(v, l2);  // parallel neighbours: a step
      if (norm(p2 - p1) > 0.0) push(p1, 0.0);
      push(p2, b);
      continue;
    }
    push(project(v, line[has_in ? ein : eout]), b);
  }
  if (!w.closed && !out.bulges.empty()) out.bulges.pop_back();
  return out;
}

}  // namespace vj
