#include "objectives/culled_evaluation.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/contact_shape.hpp"
#include "geometry/distance.hpp"
#include "geometry/wall_piece.hpp"
#include "objectives/cell_superset.hpp"

namespace vj {

namespace {

// Distance from segment ab to the box [x0, x1] x [y0, y1]; 0 when they meet.
double box_segment_distance(Vec2 a, Vec2 b, double x0, double x1, double y0, double y1) {
  auto inside = [&](Vec2 p) { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; };
  if (inside(a) || inside(b)) return 0.0;
  const Vec2 c[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  double d = kInf;
  for (int k = 0; k < 4; ++k) d = std::min(d, segment_segment_distance(a, b, c[k], c[(k + 1) % 4]).distance);
  return d;
}

// The same for a wall piece: an arc meets the box where it meets an edge of it or has an end inside.
double box_piece_distance(const WallPiece& w, double x0, double x1, double y0, double y1) {
  if (w.straight()) return box_segment_distance(w.a, w.b, x0, x1, y0, y1);
  if (w.a.x >= x0 && w.a.x <= x1 && w.a.y >= y0 && w.a.y <= y1) return 0.0;
  const Vec2 c[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  double d = kInf;
  for (int k = 0; k < 4; ++k) d = std::min(d, segment_piece_distance(c[k], c[(k + 1) % 4], w));
  return d;
}

// The contact's largest distance from the walls along the desired path less its reach, sampled:
// only the guess of which contacts matter, never trusted.
double path_clearance(const Joint& j, const Contact& c, Interval win) {
  double d = kInf;
  for (int k = 0; k <= 200; ++k) {
    const double x = k == 200 ? 0.0 : win.lo + k * win.width() / 199.0;
    const Vec2 p = contact_world(c, Pose{x, desired_y(j, x), 0.0});
    for (const Wall& w : j.walls)
      for (std::size_t e = 0; e < w.edge_count(); ++e) d = std::min(d, point_piece_distance(p, w.piece(e)));
  }
  return d - bounding_radius(c.shape);
}

// Whether `c` clears every wall over the box, the box split (in x, then psi, in turn) where the
// check fails: each half's y is the subset joint's superset over the half (cell_superset: it
// holds every feasible pose of the half, so every pose of the component there), intersected with
// the box's. Proves nothing past `depth` halvings.
bool clear_over_refined(const Joint& full, const Joint& sub, const Contact& c, const PoseBox& box, double tol, int depth,
                        std::vector<Interval>& scratch) {
  if (contact_clear_over(full, c, box, tol)) return true;
  if (depth == 0) return false;
  const bool in_x = depth % 2 == 0;
  const double xm = 0.5 * (box.x.lo + box.x.hi), pm = 0.5 * (box.psi.lo + box.psi.hi);
  for (int half = 0; half < 2; ++half) {
    PoseBox h = box;
    if (in_x) (half == 0 ? h.x.hi : h.x.lo) = xm;
    else (half == 0 ? h.psi.hi : h.psi.lo) = pm;
    cell_superset(sub, h.x.lo, h.x.hi, h.psi.lo, h.psi.hi, tol, scratch);
    const std::vector<Interval> ys = scratch;
    for (const Interval& y : ys) {
      const Interval part = intersect(y, box.y);
      if (part.empty()) continue;
      PoseBox piece = h;
      piece.y = part;
      if (!clear_over_refined(full, sub, c, piece, tol, depth - 1, scratch)) return false;
    }
  }
  return true;
}

}  // namespace

bool contact_clear_over(const Joint& j, const Contact& c, const PoseBox& box, double tol) {
  if (!(std::isfinite(box.y.lo) && std::isfinite(box.y.hi))) return false;
  const double mid = 0.5 * (box.psi.lo + box.psi.hi);
  const double ca = std::cos(mid), sa = std::sin(mid);
  const Vec2 a{ca * c.center.x - sa * c.center.y, sa * c.center.x + ca * c.center.y};
  const double sweep = 0.5 * norm(c.center) * (box.psi.hi - box.psi.lo);
  const double reach = bounding_radius(c.shape) + sweep + tol;
  const double x0 = box.x.lo + a.x, x1 = box.x.hi + a.x, y0 = box.y.lo + a.y, y1 = box.y.hi + a.y;
  for (const Wall& w : j.walls) {
    for (std::size_t e = 0; e < w.edge_count(); ++e)
      if (box_piece_distance(w.piece(e), x0, x1, y0, y1) <= reach) return false;
    // No edge comes near, so the box is wholly inside or wholly outside a plate: one point says.
    if (w.closed && point_in_polygon({x0, y0}, w)) return false;
  }
  return true;
}

CulledRun evaluate_culled(const Joint& j, const EvalOptions& eo, const ReachOptions& ro) {
  auto full = [&] {
    CulledRun r;
    r.slice = evaluate_exact(j, eo);
    r.reach = reachable_rotation(j, r.slice, ro);
    for (std::size_t i = 0; i < j.contacts.size(); ++i) r.used.push_back(static_cast<int>(i));
    return r;
  };
  const double scale = joint_scale(j);
  std::string source;  // where the full joint's window comes from: the result says so, not "option"
  const Interval win = resolve_window(j, eo.window, &source);
  std::vector<int> near, far;
  for (std::size_t i = 0; i < j.contacts.size(); ++i)
    (path_clearance(j, j.contacts[i], win) <= 0.05 * scale ? near : far).push_back(static_cast<int>(i));
  if (far.empty() || near.size() < 2) return full();
  Joint sub = j;
  sub.contacts.clear();
  for (int i : near) sub.contacts.push_back(j.contacts[i]);
  EvalOptions se = eo;
  se.window = win;  // the full joint's window, not the subset's default
  CulledRun r;
  r.slice = evaluate_exact(sub, se);
  if (r.slice.blocked || r.slice.rotation_unbounded) return full();
  r.slice.window_source = source;
  r.reach = reachable_rotation(sub, r.slice, ro);
  if (!r.reach.tight || r.reach.escapes || r.reach.may_escape || r.reach.component.empty()) return full();
  const double tol = ro.tol_rel * scale;
  // One disk that holds every left-out contact's at any rotation (rotation keeps distances from
  // its center), proved clear box by box; it stands for them all.
  Vec2 lo{kInf, kInf}, hi{-kInf, -kInf};
  for (int i : far) {
    lo = {std::min(lo.x, j.contacts[i].center.x), std::min(lo.y, j.contacts[i].center.y)};
    hi = {std::max(hi.x, j.contacts[i].center.x), std::max(hi.y, j.contacts[i].center.y)};
  }
  Contact cover{"left out", 0.5 * (lo + hi), Circle{0.0}};
  double rad = 0.0;
  for (int i : far) rad = std::max(rad, norm(j.contacts[i].center - cover.center) + bounding_radius(j.contacts[i].shape));
  cover.shape = Circle{rad};
  std::vector<Interval> scratch;
  for (const PoseBox& b : r.reach.component)
    if (!clear_over_refined(j, sub, cover, b, tol, 12, scratch)) return full();
  r.used = near;
  r.culled = true;
  return r;
}

}  // namespace vj
