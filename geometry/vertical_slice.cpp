#include "geometry/vertical_slice.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "geometry/wall_index.hpp"
#include "geometry/wall_piece.hpp"

namespace vj {

Interval capsule_on_vertical_line(Vec2 a, Vec2 b, double rho, double u) {
  Interval out{kInf, -kInf};
  if (u < std::min(a.x, b.x) - rho || u > std::max(a.x, b.x) + rho) return out;  // beside the capsule: the line misses it
  auto add = [&out](double lo, double hi) {
    out.lo = std::min(out.lo, lo);
    out.hi = std::max(out.hi, hi);
  };
  // The two end disks.
  for (Vec2 p : {a, b}) {
    const double dx = u - p.x;
    if (std::fabs(dx) < rho) {
      const double h = std::sqrt(rho * rho - dx * dx);
      add(p.y - h, p.y + h);
    }
  }
  // The slab {a + t d + s n : t in [0,1], |s| < rho}, n the unit normal of d, met by X = u.
  // Two parametrizations, each stable where the other is not: flat segments by s (t follows),
  // steep ones by t (s follows). A near-vertical edge (d.x ~ 1e-15, as a mirror can leave) must
  // not go through the flat branch, which divides by d.x.
  const Vec2 d = b - a;
  const double len = norm(d);
  if (len == 0.0) return out;
  const Vec2 n = (1.0 / len) * perp(d);
  if (std::fabs(d.x) >= std::fabs(d.y)) {
    // On X = u: t(s) = (u - a.x - s n.x) / d.x and Y(s) = y_line(u) + s len / d.x.
    double s_lo = -rho, s_hi = rho;
    if (n.x == 0.0) {
      const double t = (u - a.x) / d.x;
      if (t < 0.0 || t > 1.0) return out;
    } else {
      double s0 = (u - a.x) / n.x, s1 = (u - a.x - d.x) / n.x;  // where t = 0 and t = 1
      if (s0 > s1) std::swap(s0, s1);
      s_lo = std::max(s_lo, s0);
      s_hi = std::min(s_hi, s1);
      if (s_lo > s_hi) return out;
    }
    const double y_line = a.y + (u - a.x) * d.y / d.x, k = len / d.x;
    add(std::min(y_line + s_lo * k, y_line + s_hi * k), std::max(y_line + s_lo * k, y_line + s_hi * k));
    return out;
  }
  // Steep: |n.x| >= 1/sqrt(2). On X = u: s(t) = s0 + ds t; keep |s| < rho and t in [0, 1].
  const double s0 = (u - a.x) / n.x, ds = -d.x / n.x;
  double t_lo = 0.0, t_hi = 1.0;
  if (ds == 0.0) {
    if (std::fabs(s0) >= rho) return out;
  } else {
    double t1 = (-rho - s0) / ds, t2 = (rho - s0) / ds;
    if (t1 > t2) std::swap(t1, t2);
    t_lo = std::max(t_lo, t1);
    t_hi = std::min(t_hi, t2);
    if (t_lo > t_hi) return out;
  }
  auto y_at = [&](double t) { return a.y + t * d.y + (s0 + ds * t) * n.y; };
  add(std::min(y_at(t_lo), y_at(t_hi)), std::max(y_at(t_lo), y_at(t_hi)));
  return out;
}

void barriers_on_vertical_line(const std::vector<Wall>& walls, double r, double u,
                               const SliceOptions& opt, std::vector<Barrier>& out) {
  out.clear();
  thread_local std::vector<double> crossings;
  thread_local std::vector<EdgeRef> candidates;
  const double rho = r - opt.tol;
  // One edge's part: its crossing of X = u when its wall is closed, and its capsule's barrier.
  // An arc edge, exactly (geometry/wall_piece.hpp): its crossings of X = u for a closed wall's
  // inside, and its neighbourhood of radius rho (or, for a point contact and a thin wall, the
  // points where the line meets it).
  thread_local std::vector<Interval> parts;
  thread_local std::vector<double> ys;
  auto arc_edge = [&](const Wall& w, const WallPiece& piece) {
    const Arc arc = piece_arc_wedge(piece);  // both queries below read only its wedge
    // The arc lies within its circle's box: beside it (grown by rho), the line meets nothing and
    // crosses nothing (strict on the left: a vertex at the circle's leftmost point still counts
    // by the half-open rule, as its neighbour counts it).
    const double grow = std::max(rho, 0.0);
    if (u < arc.center.x - arc.radius - grow || u >= arc.center.x + arc.radius + grow) return;
    if (w.closed) piece_crossings_vertical(piece, arc, u, crossings);
    if (rho > 0.0) {
      parts.clear();
      piece_on_vertical_line(piece, arc, rho, u, parts);
      for (const Interval& k : parts) out.push_back({k.lo, k.hi, false});
    } else if (!w.closed) {
      ys.clear();
      piece_points_on_vertical_line(piece, u, ys);
      for (double y : ys) out.push_back({y, y, true});
    }
  };
  auto edge = [&](const Wall& w, std::size_t e) {
    if (w.has_arcs() && w.edge_bulge(e) != 0.0) {
      arc_edge(w, w.piece(e));
      return;
    }
    const Vec2 a = w.edge_start(e), b = w.edge_end(e);
    const double x_lo = std::min(a.x, b.x), x_hi = std::max(a.x, b.x);
    // The inside of a closed wall on X = u, by its edges' crossings (even-odd rule; half-open
    // so that each vertex counts once).
    if (w.closed && (a.x <= u) != (b.x <= u)) crossings.push_back(a.y + (u - a.x) * (b.y - a.y) / (b.x - a.x));
    if (rho > 0.0) {
      if (u <= x_lo - rho || u >= x_hi + rho) return;
      const Interval c = capsule_on_vertical_line(a, b, rho, u);
      if (!c.empty()) out.push_back({c.lo, c.hi, false});
    } else if (!w.closed) {
      // A point contact against a thin wall: the crossing itself is the barrier.
      if (u < x_lo || u > x_hi) return;
      if (a.x == b.x) {
        out.push_back({std::min(a.y, b.y), std::max(a.y, b.y), true});
      } else {
        const double y = a.y + (u - a.x) * (b.y - a.y) / (b.x - a.x);
        out.push_back({y, y, true});
      }
    }
  };
  // The closed wall's inside between its sorted crossings, once its edges are done.
  auto inside = [&]() {
    if (crossings.size() >= 2) {
      std::sort(crossings.begin(), crossings.end());
      for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
        const double lo = crossings[k] + opt.tol, hi = crossings[k + 1] - opt.tol;
        if (lo < hi) out.push_back({lo, hi, false});
      }
    }
    crossings.clear();
  };
  if (opt.index && opt.index->built_from(walls)) {
    // Only the edges near X = u (every other one adds nothing above); each closed wall's crossings
    // gathered by wall, then taken wall by wall as the full scan takes them.
    thread_local std::vector<std::pair<std::uint32_t, double>> by_wall;
    // A contact with a radius: the long monotone runs of straight edges answer for theirs, one
    // interval and one crossing a run (geometry/edge_chains.hpp), the other edges one by one.
    const bool runs = rho > 0.0 && opt.index->chains().runs() > 0;
    if (runs) opt.index->query_outside_runs(u, rho, candidates);
    else opt.index->query(u, std::max(rho, 0.0), candidates);
    by_wall.clear();
    crossings.clear();
    for (const EdgeRef& c : candidates) {
      edge(walls[c.wall], c.edge);
      for (double y : crossings) by_wall.push_back({c.wall, y});
      crossings.clear();
    }
    if (runs)
      opt.index->chains().on_vertical_line(walls, u, rho, [&](std::uint32_t w, const Interval& near, bool crosses, double y) {
        if (!near.empty()) out.push_back({near.lo, near.hi, false});
        if (crosses) by_wall.push_back({w, y});
      });
    std::sort(by_wall.begin(), by_wall.end());
    for (std::size_t k = 0; k < by_wall.size(); ++k) {
      crossings.push_back(by_wall[k].second);
      if (k + 1 == by_wall.size() || by_wall[k + 1].first != by_wall[k].first) inside();
    }
  } else {
    for (const Wall& w : walls) {
      crossings.clear();
      for (std::size_t e = 0; e < w.edge_count(); ++e) edge(w, e);
      inside();
    }
  }
  std::sort(out.begin(), out.end(), [](const Barrier& p, const Barrier& q) { return p.lo < q.lo; });
  std::size_t m = 0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (m > 0 && out[k].lo <= out[m - 1].hi) {
      out[m - 1].hi = std::max(out[m - 1].hi, out[k].hi);
      out[m - 1].point = out[m - 1].point && out[k].point;
    } else {
      out[m++] = out[k];
    }
  }
  out.resize(m);
}

void rooms_on_vertical_line(const std::vector<Wall>& walls, double r, double u,
                            const SliceOptions& opt, std::vector<Interval>& out) {
  thread_local std::vector<Barrier> barriers;
  barriers_on_vertical_line(walls, r, u, opt, barriers);
  out.clear();
  double lo = -kInf;
  for (const Barrier& b : barriers) {
    // A point barrier separates two rooms that both reach it, within the tolerance.
    const double hi = b.point ? b.lo + opt.tol : b.lo;
    if (lo <= hi) out.push_back({lo, hi});
    lo = b.point ? b.hi - opt.tol : b.hi;
  }
  out.push_back({lo, kInf});
}

}  // namespace vj
