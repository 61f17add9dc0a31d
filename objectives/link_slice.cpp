#include "objectives/link_slice.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <variant>

#include "geometry/convex_hull.hpp"
#include "geometry/distance.hpp"
#include "geometry/wall_piece.hpp"
#include "objectives/wall_queries.hpp"
#include "objectives/work_meter.hpp"

namespace vj {

void feasible_link_y(const Joint& j, double x, double psi, const SliceOptions& opt,
                     std::vector<Interval>& out) {
  thread_local std::vector<Interval> rooms, next;
  out.assign(1, Interval{-kInf, kInf});
  const long long edges = wall_edges(j.walls);
  SliceOptions o = opt;
  if (j.wall_index && j.wall_index->built_from(j.walls)) o.index = j.wall_index.get();
  for (const Contact& c : j.contacts) {
    charge_work(edges * shape_work_factor(c.shape));  // what a full scan would test: the limit stays a bound, index or not
    const Vec2 a = rotate(c.center, psi);
    rooms_on_vertical_line(j.walls, c.shape, psi, x + a.x, o, rooms);
    next.clear();
    for (const Interval& s : out)
      for (const Interval& room : rooms) {
        const Interval k = intersect(s, Interval{room.lo - a.y, room.hi - a.y});
        if (!k.empty()) next.push_back(k);
      }
    out.swap(next);
    if (out.empty()) return;
  }
  std::sort(out.begin(), out.end(), [](const Interval& p, const Interval& q) { return p.lo < q.lo; });
}

namespace {

// The contact as a circle when its shape is one disk (geometry/contact_shape.hpp: as_circle):
// a contact with its center on the disk's, so the circle's exact tests answer for it. Nameless:
// the certificates never name a contact, and these run on the evaluator's hot path.
std::optional<Contact> circle_view(const Contact& c) {
  const std::optional<InnerDisk> d = as_circle(c.shape);
  if (!d) return std::nullopt;
  return Contact{std::string(), c.center + d->offset, Circle{d->radius}};
}

// Whether a region (the points pts[0..n) span its box) is clear of every wall: no edge near its
// box, grown by `need`, for which blocks(piece) holds, and, for closed walls, pts[0] outside (a
// region clear of every outline lies wholly inside or outside each closed wall).
template <class F>
bool region_clear(const Joint& j, const Vec2* pts, std::size_t n, double need, F&& blocks) {
  double bx0 = kInf, bx1 = -kInf, by0 = kInf, by1 = -kInf;
  for (std::size_t k = 0; k < n; ++k) {
    bx0 = std::min(bx0, pts[k].x - need); bx1 = std::max(bx1, pts[k].x + need);
    by0 = std::min(by0, pts[k].y - need); by1 = std::max(by1, pts[k].y + need);
  }
  if (any_edge_near_x(j, bx0, bx1, [&](const Wall&, const WallPiece& e) {
        if (boxes_apart(piece_box(e), bx0, bx1, by0, by1)) return false;
        return blocks(e);
      }))
    return false;
  thread_local std::vector<std::uint32_t> holding;
  closed_walls_holding(j, pts[0], holding);
  return holding.empty();
}

// Every point of the convex hull of pts is at least `need` from every wall (more than 0 when need
// is 0: a sharp piece may not touch a thin wall it could be crossing) and, for closed walls,
// outside.
bool hull_clear(const Joint& j, const std::vector<Vec2>& pts, double need) {
  thread_local std::vector<Vec2> h;
  convex_hull_into(pts, h);
  return region_clear(j, h.data(), h.size(), need, [&](const WallPiece& e) {
    const double d = hull_piece_distance(h, e);
    return need > 0.0 ? d < need : d == 0.0;
  });
}

// A contact that is not a circle, moved from pose qa to pose qb (x, y and psi linear in time):
// each outline piece's points stay within the convex hull of its end positions at both poses,
// grown by the farthest point's |X| dpsi^2 / 8 (the path's distance from its chord: its second
// derivative has length |X| dpsi^2), so a hull clear by the rounding less the tolerance plus that
// margin proves the piece clear; all pieces clear from a feasible pose keep the whole shape clear
// (a wall cannot enter the polygon's inside without crossing its outline).
bool shape_move_clear(const Joint& j, const Contact& c, const Pose& qa, const Pose& qb, double tol) {
  const double dpsi = qb.psi - qa.psi, r = piece_radius(c.shape);
  const double ca = std::cos(qa.psi), sa = std::sin(qa.psi), cb = std::cos(qb.psi), sb = std::sin(qb.psi);  // once per move, not per piece
  const auto at_a = [&](Vec2 v) { return Vec2{qa.x + (ca * v.x - sa * v.y), qa.y + (sa * v.x + ca * v.y)}; };
  const auto at_b = [&](Vec2 v) { return Vec2{qb.x + (cb * v.x - sb * v.y), qb.y + (sb * v.x + cb * v.y)}; };
  thread_local std::vector<Vec2> corners;
  for (const OutlinePiece& piece : outline_pieces(c.shape)) {
    const Vec2 P = c.center + piece.p, Q = c.center + piece.q;
    const double arm = std::max(norm(P), norm(Q));
    const double need = std::max(r - tol, 0.0) + arm * dpsi * dpsi / 8.0;
    corners.assign({at_a(P), at_a(Q), at_b(P), at_b(Q)});
    if (!hull_clear(j, corners, need)) return false;
  }
  return true;
}

// Whether segments st and ab cross at a point inside both (not merely touching).
bool orient_strictly_crosses(Vec2 s, Vec2 t, Vec2 a, Vec2 b) {
  const double o1 = cross(t - s, a - s), o2 = cross(t - s, b - s), o3 = cross(b - a, s - a), o4 = cross(b - a, t - a);
  return ((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0)) && ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0));
}

// Whether the pose is feasible for a contact that is not a circle: every outline piece at least
// r - tol from every wall (not crossing a thin one, for a sharp polygon), no vertex inside a closed
// wall by more than tol, no wall vertex inside the polygon.
bool shape_pose_feasible(const Joint& j, const Contact& c, const Pose& q, double tol) {
  const RoundedPolygon& rp = std::get<RoundedPolygon>(c.shape);
  thread_local std::vector<Vec2> world;
  world.clear();
  for (const Vec2& v : rp.polygon) world.push_back(contact_world(c, q) + rotate(v, q.psi));
  const double need = rp.radius - tol, reach = bounding_radius(c.shape);
  const Vec2 p = contact_world(c, q);
  const std::size_t n = world.size(), edges = n == 1 ? 1 : n == 2 ? 1 : n;
  if (any_edge_near_x(j, p.x - reach, p.x + reach, [&](const Wall&, const WallPiece& e) {
        require_straight(e);
        const Vec2 a = e.a, b = e.b;
        for (std::size_t k = 0; k < edges; ++k) {
          const Vec2 s = world[k], t = world[(k + 1) % n];
          const double d = segment_segment_distance(s, t, a, b).distance;
          if (need > 0.0 ? d < need : d == 0.0 && orient_strictly_crosses(s, t, a, b)) return true;
        }
        return n >= 3 && point_in_polygon(a, Wall{world, true});
      }))
    return false;
  thread_local std::vector<std::uint32_t> holding;
  closed_walls_holding(j, world[0], holding);
  for (std::uint32_t w : holding)
    if (!wall_within(j, w, world[0], tol)) return false;
  return true;
}

}  // namespace

bool pose_feasible(const Joint& j, const Pose& q, double tol) {
  // A pose test of one contact against one edge (a distance and an inside test) takes about twice
  // a slice's (bench/limits.sh: the grid method ran at half the slices' rate when counted once).
  const long long edges = 2 * wall_edges(j.walls);
  thread_local std::vector<std::uint32_t> holding;
  for (const Contact& contact : j.contacts) {
    charge_work(edges * shape_work_factor(contact.shape));
    const std::optional<Contact> circle = circle_view(contact);
    if (!circle) {
      if (!shape_pose_feasible(j, contact, q, tol)) return false;
      continue;
    }
    const Contact& c = *circle;
    const Vec2 p = contact_world(c, q);
    // Feasible: clear of every point of it by its bounding radius (less the tolerance) ...
    const double need = bounding_radius(c.shape) - tol;
    // (Each bound widened by 1e-12 of the sizes involved: the edge's own distance may round lower.)
    const double slack = 1e-12 * (need + std::fabs(p.x) + std::fabs(p.y));
    auto apart = [&](double x0, double x1, double y0, double y1) { return point_box_distance(p, x0, x1, y0, y1) >= need + slack; };
    if (need > 0.0 && any_edge_near_box(j, p.x - need, p.x + need, apart, [&](const Wall&, const WallPiece& e) {
          return point_piece_distance(p, e) < need;
        }))
      return false;
    // ... and not inside a closed wall by more than the tolerance.
    closed_walls_holding(j, p, holding);
    for (std::uint32_t w : holding)
      if (!wall_within(j, w, p, tol)) return false;
  }
  return true;
}

namespace {

// Whether a point contact's arc enters the interior of closed wall w (by more than tol):
// the arc is cut at every crossing with the outline and the middle of each piece tested.
bool arc_enters_polygon(const Arc& arc, const Wall& w, double tol) {
  thread_local std::vector<double> cuts;
  cuts.assign({0.0, arc.sweep});
  for (std::size_t e = 0; e < w.edge_count(); ++e) arc_meets_piece(arc, w.piece(e), cuts);
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const Vec2 p = arc.point_at(arc.start + 0.5 * (cuts[k] + cuts[k + 1]));
    const PointWallResult d = point_wall_distance(p, w);
    if (d.inside && d.distance > tol) return true;
  }
  return false;
}

}  // namespace

bool rotation_clear(const Joint& j, double x, double y, double psi_a, double psi_b, double tol) {
  const double lo = std::min(psi_a, psi_b), sweep = std::fabs(psi_b - psi_a);
  thread_local std::vector<std::uint32_t> holding;
  for (const Contact& contact : j.contacts) {
    const std::optional<Contact> circle = circle_view(contact);
    if (!circle) {  // not a circle: its outline's pieces (second order in the step)
      if (!shape_move_clear(j, contact, Pose{x, y, psi_a}, Pose{x, y, psi_b}, tol)) return false;
      continue;
    }
    const Contact& c = *circle;
    Arc arc{Vec2{x, y}, norm(c.center), std::atan2(c.center.y, c.center.x) + lo, sweep};
    const Vec2 mid = arc.point_at(arc.start + 0.5 * sweep);
    const double reach = 2.0 * arc.radius * std::sin(std::min(0.25 * sweep, 1.5707963267948966));
    const double r = bounding_radius(c.shape);  // clear of its bounding disk: clear of the shape
    if (r <= tol) {  // a point contact: only closed walls, whose inside its arc must not enter
      for (const Wall& w : j.walls)
        if (w.closed && arc_enters_polygon(arc, w, tol)) return false;
      continue;
    }
    const double box = reach + r;  // the arc grown by r lies in this square about `mid`
    // A box of edges apart from the square, or farther from mid than the cheap accept's distance.
    const double slack = 1e-12 * (r + reach + std::fabs(mid.x) + std::fabs(mid.y));
    auto apart = [&](double x0, double x1, double y0, double y1) {
      return boxes_apart(PieceBox{x0, x1, y0, y1}, mid.x - box, mid.x + box, mid.y - box, mid.y + box) ||
             point_box_distance(mid, x0, x1, y0, y1) >= r - tol + reach + slack;
    };
    if (any_edge_near_box(j, mid.x - box, mid.x + box, apart, [&](const Wall&, const WallPiece& e) {
          if (boxes_apart(piece_box(e), mid.x - box, mid.x + box, mid.y - box, mid.y + box)) return false;
          // Cheap accept: the arc lies within `reach` of its middle point.
          if (point_piece_distance(mid, e) >= r - tol + reach) return false;
          return arc_piece_distance(arc, e) < r - tol;
        }))
      return false;
    // Clear of every outline by r - tol > 0 all along: inside throughout or outside throughout.
    closed_walls_holding(j, arc.point_at(arc.start), holding);
    if (!holding.empty()) return false;
  }
  return true;
}

bool pose_move_clear(const Joint& j, const Pose& qa, const Pose& qb, double tol) {
  const double dpsi = qb.psi - qa.psi;
  thread_local std::vector<std::uint32_t> holding;
  for (const Contact& contact : j.contacts) {
    const std::optional<Contact> circle = circle_view(contact);
    if (!circle) {
      if (!shape_move_clear(j, contact, qa, qb, tol)) return false;
      continue;
    }
    const Contact& c = *circle;
    const Vec2 p0 = contact_world(c, qa), p1 = contact_world(c, qb);
    const double need = std::max(bounding_radius(c.shape) - tol, 0.0) + norm(c.center) * dpsi * dpsi / 8.0;
    const double bx0 = std::min(p0.x, p1.x) - need, bx1 = std::max(p0.x, p1.x) + need;
    const double by0 = std::min(p0.y, p1.y) - need, by1 = std::max(p0.y, p1.y) + need;
    // A box of edges apart from the move's box grown by need, or farther from the move's own box
    // than need (and than 0): no edge in it is nearer the move than need.
    auto apart = [&](double x0, double x1, double y0, double y1) {
      if (boxes_apart(PieceBox{x0, x1, y0, y1}, bx0, bx1, by0, by1)) return true;
      const double gx = std::max({0.0, x0 - std::max(p0.x, p1.x), std::min(p0.x, p1.x) - x1});
      const double gy = std::max({0.0, y0 - std::max(p0.y, p1.y), std::min(p0.y, p1.y) - y1});
      const double gap = std::hypot(gx, gy);
      return gap >= need + 1e-12 * (need + std::fabs(p0.x) + std::fabs(p0.y)) && gap > 0.0;
    };
    if (any_edge_near_box(j, bx0, bx1, apart, [&](const Wall& w, const WallPiece& e) {
          if (boxes_apart(piece_box(e), bx0, bx1, by0, by1)) return false;  // boxes apart: farther than `need`
          // A point contact's straight move against a thin wall: no margin to keep, so demand that
          // it does not touch at all (conservative: sliding along a thin wall is not certified).
          const bool strict = need == 0.0 && !w.closed;
          const double dist = segment_piece_distance(p0, p1, e);
          return dist < need || (strict && dist == 0.0);
        }))
      return false;
    closed_walls_holding(j, p0, holding);
    for (std::uint32_t w : holding)
      if (!wall_within(j, w, p0, tol)) return false;
  }
  return true;
}

namespace {

// Distance from the convex quadrilateral (or degenerate segment) q[0..3] to a wall piece: zero
// when they meet.
double quad_piece_distance(const Vec2 (&q)[4], const WallPiece& w) {
  double d = kInf;
  for (int e = 0; e < 4; ++e) d = std::min(d, segment_piece_distance(q[e], q[(e + 1) % 4], w));
  if (d == 0.0) return 0.0;
  // Not touching the outline: the piece is inside (then both ends are) or apart.
  Wall quad{{q[0], q[1], q[2], q[3]}, true};
  return point_in_polygon(w.a, quad) ? 0.0 : d;
}

// Every point of the convex quadrilateral q is at least `need` from every wall and, for closed
// walls, outside (q's first vertex is a feasible position, so clear of the outline means outside).
bool quad_clear(const Joint& j, const Vec2 (&q)[4], double need) {
  return region_clear(j, q, 4, need, [&](const WallPiece& e) { return quad_piece_distance(q, e) < need; });
}

}  // namespace

bool slide_clear(const Joint& j, double x, double y_a, double psi_a, double y_b, double psi_b, double tol) {
  const Pose qa{x, y_a, psi_a}, qb{x, y_b, psi_b};
  const double dpsi = psi_b - psi_a;
  if (!(std::fabs(dpsi) < 1.0)) return false;  // well below pi: the monotonicity test below holds
  thread_local std::vector<std::optional<Contact>> circles;
  circles.clear();
  for (const Contact& c : j.contacts) circles.push_back(circle_view(c));
  for (std::size_t ik = 0; ik < j.contacts.size(); ++ik) {
    if (!circles[ik]) continue;  // a disk slides: its center is on the chord
    const Contact& k = *circles[ik];
    const double rk = circle_radius(k.shape);
    if (!(rk > tol)) continue;
    // u_k(psi) = x + (R(psi) a_k).x; its derivative -(R(psi) a_k).y is a sinusoid with zeros pi
    // apart, so the same strict sign at both ends of a step shorter than pi means monotone.
    const double da = -rotate(k.center, psi_a).y, db = -rotate(k.center, psi_b).y;
    if (!(da * db > 0.0)) continue;
    const Vec2 P = contact_world(k, qa), Q = contact_world(k, qb);
    const Vec2 seg[4] = {P, Q, Q, P};
    if (!quad_clear(j, seg, rk - tol)) continue;
    bool ok = true;
    for (std::size_t ic = 0; ic < j.contacts.size() && ok; ++ic) {
      if (ic == ik) continue;
      if (!circles[ic]) {
        // Not a circle: each point of an outline piece has an offset from k's center between the
        // piece's ends' offsets, so it stays within the hull of the ends' two quads, grown by the
        // farther end's margin.
        const Contact& c = j.contacts[ic];
        for (const OutlinePiece& piece : outline_pieces(c.shape)) {
          const Vec2 d1 = c.center + piece.p - k.center, d2 = c.center + piece.q - k.center;
          const Vec2 A1 = rotate(d1, psi_a), B1 = rotate(d1, psi_b), A2 = rotate(d2, psi_a), B2 = rotate(d2, psi_b);
          const double need = std::max(piece_radius(c.shape) - tol, tol) + std::max(norm(d1), norm(d2)) * dpsi * dpsi / 8.0;
          if (!hull_clear(j, {P + A1, Q + A1, Q + B1, P + B1, P + A2, Q + A2, Q + B2, P + B2}, need)) {
            ok = false;
            break;
          }
        }
        continue;
      }
      const Contact& c = *circles[ic];
      const Vec2 d = c.center - k.center;
      const Vec2 A = rotate(d, psi_a), B = rotate(d, psi_b);
      const Vec2 quad[4] = {P + A, Q + A, Q + B, P + B};
      // A point contact keeps tol away: touching a thin wall with no margin could mean crossing it.
      const double need = std::max(bounding_radius(c.shape) - tol, tol) + norm(d) * dpsi * dpsi / 8.0;
      if (!quad_clear(j, quad, need)) ok = false;
    }
    if (ok) return true;
  }
  return false;
}

bool move_clear(const Joint& j, double x, double y_a, double psi_a, double y_b, double psi_b, double tol) {
  return pose_move_clear(j, Pose{x, y_a, psi_a}, Pose{x, y_b, psi_b}, tol);
}

}  // namespace vj
