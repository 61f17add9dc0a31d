#include "cad/drawn_loops.hpp"

#include <algorithm>

#include "geometry/clip.hpp"
#include "geometry/distance.hpp"
#include "geometry/wall_piece.hpp"

namespace vj {

std::optional<Wall> wall_of_chain(const Piece& p) {
  std::vector<Vec2> pts;
  std::vector<double> bz;  // the bulge of the segment from each kept point on
  for (std::size_t k = 0; k < p.points.size(); ++k) {
    const Vec2& v = p.points[k];
    const double b = k < p.bulges.size() ? p.bulges[k] : 0.0;
    if (pts.empty() || v.x != pts.back().x || v.y != pts.back().y) {
      pts.push_back(v);
      bz.push_back(b);
    } else {
      bz.back() = b;  // a repeated point: the segment from the kept one goes on as this one's
    }
  }
  if (p.closed && pts.size() > 1 && pts.front().x == pts.back().x && pts.front().y == pts.back().y) {
    pts.pop_back();
    bz.pop_back();
  }
  if (!p.closed && !bz.empty()) bz.pop_back();  // an open wall: one segment fewer than points
  const bool arcs = std::any_of(bz.begin(), bz.end(), [](double b) { return b != 0.0; });
  if (pts.size() < (p.closed ? (arcs ? 2u : 3u) : 2u)) return std::nullopt;
  Wall w{pts, p.closed};
  if (arcs) w.bulges = bz;
  return w;
}

std::vector<std::pair<std::size_t, std::size_t>> loops_inside_loops(const std::vector<Wall>& walls) {
  // Bounding boxes first: most pairs are far apart.
  std::vector<Box> boxes;
  for (const Wall& w : walls) {
    Box b{{kInf, -kInf}, {kInf, -kInf}};
    for (const Vec2& v : w.points) b.x.lo = std::min(b.x.lo, v.x), b.x.hi = std::max(b.x.hi, v.x), b.y.lo = std::min(b.y.lo, v.y), b.y.hi = std::max(b.y.hi, v.y);
    for (std::size_t e = 0; w.has_arcs() && e < w.edge_count(); ++e) {  // an arc reaches past its ends
      const PieceBox a = piece_box(w.piece(e));
      b.x.lo = std::min(b.x.lo, a.x0), b.x.hi = std::max(b.x.hi, a.x1), b.y.lo = std::min(b.y.lo, a.y0), b.y.hi = std::max(b.y.hi, a.y1);
    }
    boxes.push_back(b);
  }
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    if (!walls[i].closed) continue;
    for (std::size_t j = 0; j < walls.size(); ++j) {
      if (i == j || !walls[j].closed) continue;
      const Box &bi = boxes[i], &bj = boxes[j];
      if (bi.x.lo < bj.x.lo || bi.x.hi > bj.x.hi || bi.y.lo < bj.y.lo || bi.y.hi > bj.y.hi) continue;
      if (!point_in_polygon(walls[i].points[0], walls[j])) continue;
      out.push_back({i, j});
      break;
    }
  }
  return out;
}

}  // namespace vj
