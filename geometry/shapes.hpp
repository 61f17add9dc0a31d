// The two bodies of a variable joint (docs/model.md section 3).
#pragma once
#include <string>
#include <vector>

#include "geometry/contact_shape.hpp"
#include "geometry/vec2.hpp"

namespace vj {

// One edge of a wall: the straight segment ab, or with bulge != 0 the circular arc from a to b
// whose bulge is tan(sweep / 4) (DXF's convention: positive counter-clockwise from a to b; its
// sagitta is |bulge| |b - a| / 2). Walls keep |bulge| <= 1: at most a half circle per edge
// (geometry/wall_piece.hpp has its arc and the closed-form queries on it).
struct WallPiece {
  Vec2 a, b;          // world frame [length]
  double bulge = 0.0;
  bool straight() const { return bulge == 0.0; }
};

// One wall of the stationary link: a polyline of straight segments and circular arcs in the WORLD
// frame.
// closed == true: the polyline is the outline of a solid plate; its interior is material too,
// so a contact may touch the outline but never be inside it.
// closed == false: a thin wall, a barrier that a contact can touch on either side but not cross.
struct Wall {
  std::vector<Vec2> points;  // vertices, world frame [length]
  bool closed = false;
  // Edge e's bulge (WallPiece); empty: every edge straight. Else one per edge (readers leave it
  // empty when every bulge is 0: has_arcs() is on the hot path).
  std::vector<double> bulges = {};
  std::size_t edge_count() const {
    if (points.size() < 2) return 0;
    return closed ? points.size() : points.size() - 1;
  }
  Vec2 edge_start(std::size_t e) const { return points[e]; }
  Vec2 edge_end(std::size_t e) const { return points[(e + 1) % points.size()]; }
  double edge_bulge(std::size_t e) const { return e < bulges.size() ? bulges[e] : 0.0; }
  WallPiece piece(std::size_t e) const { return {edge_start(e), edge_end(e), edge_bulge(e)}; }
  bool has_arcs() const { return !bulges.empty(); }
};

inline bool any_arcs(const std::vector<Wall>& walls) {
  for (const Wall& w : walls)
    if (w.has_arcs()) return true;
  return false;
}

// One contact (pin) of the moving link.
struct Contact {
  std::string name;
  Vec2 center;          // MOVING frame, i.e. its world position at pose q = 0 [length]
  ContactShape shape;   // about the center (geometry/contact_shape.hpp); a radius is a circle,
                        // radius 0 the thesis's point contact (chapter 5)
};

// Pose of the moving link, q = (x, y, psi): reference point in the WORLD frame [length],
// psi the undesired rotation [rad], counter-clockwise.
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double psi = 0.0;
};

// World position of a contact's center at pose q: p = (x, y) + R(psi) a.
inline Vec2 contact_world(const Contact& c, const Pose& q) {
  return Vec2{q.x, q.y} + rotate(c.center, q.psi);
}

}  // namespace vj
