#include "objectives/wall_queries.hpp"

namespace vj {

void closed_walls_holding(const Joint& j, Vec2 p, std::vector<std::uint32_t>& out) {
  out.clear();
  const WallIndex* ix = index_of(j);
  if (!ix) {
    for (std::uint32_t w = 0; w < j.walls.size(); ++w)
      if (j.walls[w].closed && point_in_polygon(p, j.walls[w])) out.push_back(w);
    return;
  }
  // Only the edges that straddle y = p.y can cross the ray; their parity per wall is the answer
  // point_in_polygon gives (the same test on the same edges).
  thread_local std::vector<EdgeRef> c;
  thread_local std::vector<unsigned char> parity;
  thread_local std::vector<std::uint32_t> touched;
  ix->query_y(p.y, p.y, c);
  if (parity.size() < j.walls.size()) parity.assign(j.walls.size(), 0);
  touched.clear();
  for (const EdgeRef& r : c) {
    const Wall& w = j.walls[r.wall];
    if (!w.closed) continue;
    auto cross_at = [&](double x_cross) {
      if (p.x < x_cross) {
        if (parity[r.wall] == 0) touched.push_back(r.wall);
        parity[r.wall] ^= 2;  // bit 1: inside so far; bit 0: listed in `touched`
        parity[r.wall] |= 1;
      }
    };
    if (w.has_arcs()) {  // point_in_polygon's arc rule: every edge through wall_piece's crossings
      thread_local std::vector<double> xs;
      xs.clear();
      piece_crossings_horizontal(w.piece(r.edge), p.y, xs);
      for (double x : xs) cross_at(x);
      continue;
    }
    const Vec2 a = w.edge_end(r.edge), b = w.edge_start(r.edge);  // point_in_polygon's (i, i - 1)
    if ((a.y > p.y) != (b.y > p.y)) cross_at(a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y));
  }
  for (std::uint32_t w : touched) {
    if (parity[w] & 2) out.push_back(w);
    parity[w] = 0;
  }
  std::sort(out.begin(), out.end());
}

bool wall_within(const Joint& j, std::uint32_t w, Vec2 p, double d) {
  const Wall& wall = j.walls[w];
  if (!index_of(j)) return point_wall_distance(p, wall).distance <= d;
  return any_edge_near_x(j, p.x - d, p.x + d, [&](const Wall& x, const WallPiece& e) {
    return &x == &wall && point_piece_distance(p, e) <= d;
  });
}

}  // namespace vj
