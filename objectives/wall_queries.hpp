// The edge loops of the certificates (objectives/link_slice.cpp), through the walls' broad phase
// when the joint has one (geometry/wall_index.hpp), over every edge when it does not: the same
// answers either way, only fewer edges tested on a detailed profile.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "geometry/distance.hpp"
#include "geometry/wall_piece.hpp"
#include "objectives/joint.hpp"

namespace vj {

// The joint's index when it belongs to these walls, else null.
inline const WallIndex* index_of(const Joint& j) {
  return j.wall_index && j.wall_index->built_from(j.walls) ? j.wall_index.get() : nullptr;
}

// Calls f(wall, piece) for every edge (a segment or an arc, geometry/wall_piece.hpp) whose
// x-extent may meet [lo, hi] (with no index: every edge) until f returns true; returns whether
// one did.
template <class F>
bool any_edge_near_x(const Joint& j, double lo, double hi, F&& f) {
  if (const WallIndex* ix = index_of(j)) {
    thread_local std::vector<EdgeRef> c;
    ix->query_x(lo, hi, c);
    for (const EdgeRef& r : c) {
      const Wall& w = j.walls[r.wall];
      if (f(w, w.piece(r.edge))) return true;
    }
    return false;
  }
  for (const Wall& w : j.walls)
    for (std::size_t e = 0; e < w.edge_count(); ++e)
      if (f(w, w.piece(e))) return true;
  return false;
}

// The same, for a test that can say of a box that no edge inside it makes f true (apart(x0, x1,
// y0, y1): a lower bound on the distance it needs, from the box): the long monotone runs of a
// detailed wall (geometry/edge_chains.hpp) are searched as trees of boxes, skipping what is
// apart; the other edges as above. The same answer as any_edge_near_x when apart is sound.
template <class Apart, class F>
bool any_edge_near_box(const Joint& j, double lo, double hi, Apart&& apart, F&& f) {
  const WallIndex* ix = index_of(j);
  if (!ix || ix->chains().runs() == 0) return any_edge_near_x(j, lo, hi, f);
  thread_local std::vector<EdgeRef> c;
  ix->query_x_outside_runs(lo, hi, c);
  for (const EdgeRef& r : c) {
    const Wall& w = j.walls[r.wall];
    if (f(w, w.piece(r.edge))) return true;
  }
  return ix->chains().any_in_runs(j.walls, lo, hi, apart, f);
}

// The distance from p to the box [x0, x1] x [y0, y1] (0 inside): at most p's from any point in it.
inline double point_box_distance(Vec2 p, double x0, double x1, double y0, double y1) {
  return std::hypot(std::max({0.0, x0 - p.x, p.x - x1}), std::max({0.0, y0 - p.y, p.y - y1}));
}

// The closed walls whose inside holds p (point_in_polygon's even-odd rule, its horizontal ray),
// by index, ascending.
void closed_walls_holding(const Joint& j, Vec2 p, std::vector<std::uint32_t>& out);

// Whether some edge of wall w lies within d of p (point_wall_distance(p, w).distance <= d).
bool wall_within(const Joint& j, std::uint32_t w, Vec2 p, double d);

}  // namespace vj
