#include "objectives/cell_superset.hpp"

#include "objectives/work_meter.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "geometry/angles.hpp"
#include "geometry/vertical_slice.hpp"
#include "geometry/wall_piece.hpp"
#include "objectives/wall_queries.hpp"

namespace vj {

namespace {

// The range of cos over [a, b] (b - a < 2 pi).
Interval cos_range(double a, double b) {
  double lo = std::min(std::cos(a), std::cos(b)), hi = std::max(std::cos(a), std::cos(b));
  for (double k = std::ceil(a / kPi); k * kPi <= b; k += 1.0) {  // extrema at multiples of pi
    const double v = std::fmod(std::fabs(k), 2.0) == 0.0 ? 1.0 : -1.0;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {lo, hi};
}

// The heights e at which the run from (u0, e + t u0) to (u1, e + t u1) lies inside closed wall w:
// in the sheared plane (X, Y - t X) the run is horizontal and the wall a polygon, whose run is
// inside at u0 (even-odd crossings, shrunk by tol at each end) and crossed by no edge. Exact for
// any simple polygon, convex or not; appended to `out` unsorted.
// edges: the wall's edges to take, in any order (every one that meets [u0, u1] along x among them).
void always_inside(const Wall& w, const std::vector<std::uint32_t>& edges, double u0, double u1, double tol, double t,
                   std::vector<Interval>& out) {
  thread_local std::vector<double> crossings;
  thread_local std::vector<Interval> cuts;
  crossings.clear();
  cuts.clear();
  for (const std::size_t e : edges) {
    if (w.has_arcs() && w.edge_bulge(e) != 0.0) {
      const WallPiece piece = w.piece(e);
      thread_local std::vector<double> ys;
      // An arc: its crossings of X = u0 (a shear at fixed X is a shift), and as its cut the
      // sheared range of its box over the run (larger than its own: what is kept inside is less,
      // still inside).
      ys.clear();
      piece_crossings_vertical(piece, u0, ys);
      for (double y : ys) crossings.push_back(y - t * u0);
      const PieceBox box = piece_box(piece);
      const double xl = std::max(u0, box.x0), xr = std::min(u1, box.x1);
      if (xl > xr) continue;
      cuts.push_back({box.y0 - std::max(t * xl, t * xr) - tol, box.y1 - std::min(t * xl, t * xr) + tol});
      continue;
    }
    Vec2 a = w.edge_start(e), b = w.edge_end(e);
    a.y -= t * a.x;
    b.y -= t * b.x;
    if ((a.x <= u0) != (b.x <= u0)) crossings.push_back(a.y + (u0 - a.x) * (b.y - a.y) / (b.x - a.x));
    const double xl = std::max(u0, std::min(a.x, b.x)), xr = std::min(u1, std::max(a.x, b.x));
    if (xl > xr) continue;
    if (a.x == b.x) { cuts.push_back({std::min(a.y, b.y), std::max(a.y, b.y)}); continue; }
    const double ya = a.y + (xl - a.x) * (b.y - a.y) / (b.x - a.x), yb = a.y + (xr - a.x) * (b.y - a.y) / (b.x - a.x);
    cuts.push_back({std::min(ya, yb) - tol, std::max(ya, yb) + tol});
  }
  if (crossings.size() < 2) return;
  std::sort(crossings.begin(), crossings.end());
  sort_and_merge(cuts);
  for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
    double lo = crossings[k] + tol;
    const double hi = crossings[k + 1] - tol;
    for (const Interval& c : cuts) {
      if (c.hi < lo) continue;
      if (c.lo > hi) break;
      if (c.lo > lo) out.push_back({lo, c.lo});
      lo = std::max(lo, c.hi);
    }
    if (lo < hi) out.push_back({lo, hi});
  }
}

// The largest value over [u0, u1] of sqrt(max(r^2 - (u - cx)^2, 0)) + k u: concave where the root
// is real, linear where it is not, so the largest is at an end, where the root turns real, or where
// the derivative -(u - cx) / sqrt(...) + k vanishes, u = cx + k r / sqrt(1 + k^2).
double max_root_plus_linear(double r, double cx, double k, double u0, double u1) {
  auto f = [&](double u) { const double q = r * r - (u - cx) * (u - cx); return (q > 0.0 ? std::sqrt(q) : 0.0) + k * u; };
  double best = std::max(f(u0), f(u1));
  for (double u : {cx - r, cx + r, cx + k * r / std::sqrt(1.0 + k * k)})
    if (u > u0 && u < u1) best = std::max(best, f(u));
  return best;
}

// What an arc's open annular sector (R - rho < |p - c| < R + rho, its direction in the arc's wedge)
// blocks on EVERY vertical line of [u0, u1], in sheared heights e = Y - t X: on each line its upper
// half (Y above the center) and its lower half are each one interval, [cy + hi, cy + ho] and
// [cy - ho, cy - hi] (hi the inner circle's half-chord, 0 where the line misses it; ho the outer's)
// cut by the wedge's two half-planes, whose bounds are linear in X. The intersection over the lines
// of such intervals is [the largest lower end, the smallest upper end], each of a function concave
// or convex in X, or linear: at an end of the run or at its stationary point, in closed form.
// Exact, where the chords of the arc with their sagitta taken off (the first way this was done)
// left the superset loose by the sagitta.
void arc_always_blocked(const Arc& arc, double rho, double u0, double u1, double t, std::vector<Interval>& out) {
  const double cx = arc.center.x, cy = arc.center.y, R = arc.radius;
  if (!(std::max(std::fabs(u0 - cx), std::fabs(u1 - cx)) < R + rho)) return;  // some line misses the outer circle
  const double ri = R > rho ? R - rho : 0.0, ro = R + rho;
  // The wedge on the line X = u, in Y - cy: cross(d0, v) >= 0, cross(v, d1) >= 0 with v = (u - cx, Y - cy),
  // each a bound k (u - cx) above or below, or all or nothing; sheared, its tightest over the run.
  double w_lo = -kInf, w_hi = kInf;
  auto sheared = [&](double k, double u) { return cy + k * (u - cx) - t * u; };
  auto lower = [&](double k) { w_lo = std::max({w_lo, sheared(k, u0), sheared(k, u1)}); };
  auto upper = [&](double k) { w_hi = std::min({w_hi, sheared(k, u0), sheared(k, u1)}); };
  const Vec2 s = arc.d0, e = arc.d1;
  // cross(s, v) >= 0: s.x Y' >= s.y dx.
  if (s.x > 0.0) lower(s.y / s.x);
  else if (s.x < 0.0) upper(s.y / s.x);
  else if (!(-s.y * (u0 - cx) >= 0.0 && -s.y * (u1 - cx) >= 0.0)) return;  // some line outside the wedge
  // cross(v, e) >= 0: e.x Y' <= e.y dx.
  if (e.x > 0.0) upper(e.y / e.x);
  else if (e.x < 0.0) lower(e.y / e.x);
  else if (!(e.y * (u0 - cx) >= 0.0 && e.y * (u1 - cx) >= 0.0)) return;
  // The upper half: lower end cy + hi(u) - t u (its largest), upper end cy + ho(u) - t u (concave:
  // its smallest at an end).
  auto ho = [&](double u) { return std::sqrt(std::max(ro * ro - (u - cx) * (u - cx), 0.0)); };
  const double up_lo = cy + max_root_plus_linear(ri, cx, -t, u0, u1);
  const double up_hi = std::min(cy + ho(u0) - t * u0, cy + ho(u1) - t * u1);
  // The lower half: lower end cy - ho(u) - t u (convex: its largest at an end), upper end
  // cy - hi(u) - t u (its smallest: minus the largest of hi(u) + t u).
  const double dn_lo = std::max(cy - ho(u0) - t * u0, cy - ho(u1) - t * u1);
  const double dn_hi = cy - max_root_plus_linear(ri, cx, t, u0, u1);
  for (Interval k : {Interval{up_lo, up_hi}, Interval{dn_lo, dn_hi}}) {
    k = intersect(k, {w_lo, w_hi});
    if (k.lo < k.hi) out.push_back(k);
  }
}

// The sheared heights e = Y - t X blocked for a circle of radius rho at EVERY vertical line X in
// [u0, u1], merged and sorted (a subset of it, which is all a superset of the free y needs). Each
// segment's capsule is convex, and so is its shear, so what it blocks on every line of [u0, u1] is
// the intersection of what it blocks on the two extreme lines (a convex set's vertical sections
// have a convex lower end and a concave upper end: both extreme at an end of the run; drop the
// shear of either end and a sloped channel is wrongly blocked); a closed wall also blocks what is
// inside it all along the run.
// Through the walls' broad phase when the joint has one (only edges whose x-extent meets [u0 - rho,
// u1 + rho] can block a line of the run or cross it): the same edges contribute, wall by wall in
// edge order, so the answer is the full scan's.
void always_blocked(const Joint& j, double rho, double u0, double u1, double tol, double t, std::vector<Interval>& out) {
  out.clear();
  // One convex capsule's part: what it blocks on both extreme lines.
  auto capsule = [&](Vec2 a, Vec2 b, double r) {
    if (u0 <= std::min(a.x, b.x) - r || u1 >= std::max(a.x, b.x) + r) return;  // misses a line
    const Interval c0 = capsule_on_vertical_line(a, b, r, u0), c1 = capsule_on_vertical_line(a, b, r, u1);
    if (c0.empty() || c1.empty()) return;
    const Interval both = intersect(Interval{c0.lo - t * u0, c0.hi - t * u0}, Interval{c1.lo - t * u1, c1.hi - t * u1});
    if (both.empty()) return;
    // Consecutive edges' parts mostly overlap: joined here, the union is the same, the sort shorter.
    if (!out.empty() && both.lo <= out.back().hi && both.hi >= out.back().lo) {
      out.back() = {std::min(out.back().lo, both.lo), std::max(out.back().hi, both.hi)};
      return;
    }
    out.push_back(both);
  };
  auto edge = [&](const Wall& w, std::size_t e) {
    if (!w.has_arcs() || w.edge_bulge(e) == 0.0) {
      capsule(w.edge_start(e), w.edge_end(e), rho);
      return;
    }
    const WallPiece piece = w.piece(e);
    // An arc: its end disks as capsules (convex), and what its annular sector blocks on every
    // line (arc_always_blocked): exact, not convex.
    const PieceBox box = piece_box(piece);
    if (u0 <= box.x0 - rho || u1 >= box.x1 + rho) return;  // misses a line
    capsule(piece.a, piece.a, rho);
    capsule(piece.b, piece.b, rho);
    arc_always_blocked(piece_arc(piece), rho, u0, u1, t, out);
  };
  thread_local std::vector<std::uint32_t> edges;
  if (const WallIndex* ix = index_of(j)) {
    thread_local std::vector<EdgeRef> c;
    thread_local std::vector<std::vector<std::uint32_t>> by_wall;
    const double grow = std::max(rho, 0.0);
    ix->query_x(u0 - grow, u1 + grow, c);
    by_wall.resize(j.walls.size());
    for (const EdgeRef& r : c) {
      edge(j.walls[r.wall], r.edge);
      if (j.walls[r.wall].closed) by_wall[r.wall].push_back(r.edge);
    }
    for (std::size_t w = 0; w < j.walls.size(); ++w) {
      if (by_wall[w].empty()) continue;  // a closed wall with no edge here crosses nothing
      always_inside(j.walls[w], by_wall[w], u0, u1, tol, t, out);
      by_wall[w].clear();
    }
  } else {
    for (const Wall& w : j.walls) {
      edges.clear();
      for (std::uint32_t e = 0; e < w.edge_count(); ++e) {
        edge(w, e);
        edges.push_back(e);
      }
      if (w.closed) always_inside(w, edges, u0, u1, tol, t, out);
    }
  }
  sort_and_merge(out);
}

// A rounded polygon over the cell, by its own exact rooms at the cell's centre pose: every point of
// the body moves by at most m = (x1 - x0) / 2 sqrt(1 + t^2) + rho (p1 - p0) / 2 between a pose of
// the cell and the centre pose (xc, y + t (xc - x), pc), which keeps eta = y - t x (rho: how far the
// shape reaches from the reference point; a turn by d moves a point at rho by at most rho d). The
// shape with its rounding less m, there, lies inside the shape at the pose of the cell (the
// polygon's points moved by at most m, grown by r - m, within the polygon grown by r): clear when
// that is. So eta of a feasible pose of the cell lies in that smaller shape's rooms at the centre,
// shifted; one exact slice in place of disks spaced with the cell, and as tight (the miss is m).
// False, doing nothing, while m is not below the rounding (the disks answer then).
bool shrunk_shape_rooms(const Joint& j, const Contact& contact, double x0, double x1, double p0, double p1, double tol, double t,
                        long long edges, std::vector<Interval>& out) {
  const RoundedPolygon& shape = std::get<RoundedPolygon>(contact.shape);
  const double rho = norm(contact.center) + bounding_radius(contact.shape);
  const double m = 0.5 * (x1 - x0) * std::sqrt(1.0 + t * t) + 0.5 * rho * (p1 - p0);
  if (!(m + tol < shape.radius)) return false;
  charge_work(edges * shape_work_factor(contact.shape));
  const double xc = 0.5 * (x0 + x1), pc = 0.5 * (p0 + p1);
  const Vec2 a = rotate(contact.center, pc);
  thread_local std::vector<Interval> rooms, next;
  rooms_on_vertical_line(j.walls, RoundedPolygon{shape.polygon, shape.radius - m}, pc, xc + a.x, SliceOptions{tol}, rooms);
  next.clear();
  for (const Interval& room : rooms) {
    const Interval e{room.lo - a.y - t * xc, room.hi - a.y - t * xc};
    for (const Interval& s : out) {
      const Interval q = intersect(s, e);
      if (!q.empty()) next.push_back(q);
    }
  }
  sort_and_merge(next);
  out.swap(next);
  return true;
}

}  // namespace

// A superset of the feasible y of the reference point over the cell [x0, x1] x [p0, p1]: for each
// contact, y such that y + v lies outside what is always blocked for some v the contact's offset
// takes in the cell; the contacts taken independently, intersected.
void cell_superset(const Joint& j, double x0, double x1, double p0, double p1, double tol, std::vector<Interval>& out,
                   double t) {
  thread_local std::vector<Interval> blocked, next;
  out.assign(1, Interval{-kInf, kInf});
  const long long edges = wall_edges(j.walls);
  thread_local std::vector<InnerDisk> disks;
  for (const Contact& contact : j.contacts) {
    // A shape that is not a circle, over a cell that moves it by less than its rounding: its own
    // rooms, rounded less (shrunk_shape_rooms). Over a larger cell it stands in by the disks inside
    // it (each clear wherever the shape is: a superset still). Between two disks h apart the
    // shape's outline is missed by up to h^2 / (8 r), so they are spaced with the cell:
    // h = sqrt(8 r s), s the distance any of the shape's points moves over the cell, at most twice
    // the rounding apart (a miss of r / 2, below s there).
    if (const std::optional<InnerDisk> one = as_circle(contact.shape)) {
      disks.assign(1, *one);  // a disk: itself, with no vector made per cell
    } else if (shrunk_shape_rooms(j, contact, x0, x1, p0, p1, tol, t, edges, out)) {
      if (out.empty()) return;
      continue;
    } else {
      const double r = piece_radius(contact.shape);
      const double move = (x1 - x0) + (norm(contact.center) + bounding_radius(contact.shape)) * (p1 - p0);
      disks = inner_disks(contact.shape, std::clamp(std::sqrt(8.0 * r * move), 1e-3 * r, 2.0 * r));
    }
    for (const InnerDisk& disk : disks) {
      const Contact c{contact.name, contact.center + disk.offset, Circle{disk.radius}};
      charge_work(edges);
      const double rho = norm(c.center), phi = std::atan2(c.center.y, c.center.x);
      const Interval cx = cos_range(phi + p0, phi + p1);
      const double u0 = x0 + rho * cx.lo, u1 = x1 + rho * cx.hi;
      // The contact's sheared height is eta + v, v = (R a).y - t (R a).x = rho sqrt(1 + t^2)
      // sin(phi + psi - atan t), a cosine of phase phi + psi - atan t - pi / 2.
      const double g = std::atan(t), amp = rho * std::sqrt(1.0 + t * t);
      const Interval sy = cos_range(phi + p0 - g - 0.5 * kPi, phi + p1 - g - 0.5 * kPi);
      const double v_lo = amp * sy.lo, v_hi = amp * sy.hi;
      always_blocked(j, inscribed_radius(c.shape) - tol, u0, u1, tol, t, blocked);  // a subset of what blocks it
      next.clear();
      double lo = -kInf;
      for (std::size_t k = 0; k <= blocked.size(); ++k) {
        const double hi = k < blocked.size() ? blocked[k].lo : kInf;
        const Interval room{lo - v_hi, hi - v_lo};  // y with y + v in the room for some v
        for (const Interval& s : out) {
          const Interval q = intersect(s, room);
          if (!q.empty()) next.push_back(q);
        }
        if (k < blocked.size()) lo = blocked[k].hi;
      }
      sort_and_merge(next);  // shifted rooms may overlap
      out.swap(next);
      if (out.empty()) return;
    }
  }
}

}  // namespace vj
