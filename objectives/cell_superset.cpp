#include "objectives/cell_superset.hpp"

#include "objectives/work_meter.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "geometry/angles.hpp"
#include "geometry/vertical_slice.hpp"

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
void always_inside(const Wall& w, double u0, double u1, double tol, double t, std::vector<Interval>& out) {
  thread_local std::vector<double> crossings;
  thread_local std::vector<Interval> cuts;
  crossings.clear();
  cuts.clear();
  for (std::size_t e = 0; e < w.edge_count(); ++e) {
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

// The sheared heights e = Y - t X blocked for a circle of radius rho at EVERY vertical line X in
// [u0, u1], merged and sorted (a subset of it, which is all a superset of the free y needs). Each
// segment's capsule is convex, and so is its shear, so what it blocks on every line of [u0, u1] is
// the intersection of what it blocks on the two extreme lines (a convex set's vertical sections
// have a convex lower end and a concave upper end: both extreme at an end of the run; drop the
// shear of either end and a sloped channel is wrongly blocked); a closed wall also blocks what is
// inside it all along the run.
void always_blocked(const std::vector<Wall>& walls, double rho, double u0, double u1, double tol, double t,
                    std::vector<Interval>& out) {
  out.clear();
  for (const Wall& w : walls) {
    for (std::size_t e = 0; e < w.edge_count(); ++e) {
      const Vec2 a = w.edge_start(e), b = w.edge_end(e);
      if (u0 <= std::min(a.x, b.x) - rho || u1 >= std::max(a.x, b.x) + rho) continue;  // misses a line
      const Interval c0 = capsule_on_vertical_line(a, b, rho, u0), c1 = capsule_on_vertical_line(a, b, rho, u1);
      if (c0.empty() || c1.empty()) continue;
      const Interval both = intersect(Interval{c0.lo - t * u0, c0.hi - t * u0}, Interval{c1.lo - t * u1, c1.hi - t * u1});
      if (!both.empty()) out.push_back(both);
    }
    if (w.closed) always_inside(w, u0, u1, tol, t, out);
  }
  sort_and_merge(out);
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
    // A shape that is not a circle stands in by the disks inside it (each clear wherever the shape
    // is: a superset still). Between two disks h apart the shape's outline is missed by up to
    // h^2 / (8 r), so they are spaced with the cell: h = sqrt(8 r s), s the distance any of the
    // shape's points moves over the cell, at most half the rounding apart. As cells shrink the
    // disks' miss shrinks with them, and the bound closes on the shape's own (not only on its disks').
    if (const std::optional<InnerDisk> one = as_circle(contact.shape)) {
      disks.assign(1, *one);  // a disk: itself, with no vector made per cell
    } else {
      const double r = piece_radius(contact.shape);
      const double move = (x1 - x0) + (norm(contact.center) + bounding_radius(contact.shape)) * (p1 - p0);
      disks = inner_disks(contact.shape, std::clamp(std::sqrt(8.0 * r * move), 1e-3 * r, 0.5 * r));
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
      always_blocked(j.walls, inscribed_radius(c.shape) - tol, u0, u1, tol, t, blocked);  // a subset of what blocks it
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
