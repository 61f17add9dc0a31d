#include "objectives/reachable.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "geometry/vertical_slice.hpp"
#include "objectives/evaluate.hpp"
#include "objectives/link_slice.hpp"

namespace vj {

std::string ReachOptions::invalid_reason() const {
  std::ostringstream os;
  if (!(psi_limit > 0.0 && psi_limit <= 3.14159265358979)) os << "psi_limit: expected (0, pi], got " << psi_limit;
  else if (x_cells < 1) os << "x_cells: expected at least 1, got " << x_cells;
  else if (!(dpsi > 0.0 && dpsi < psi_limit)) os << "dpsi: expected (0, psi_limit), got " << dpsi;
  else if (!(tol_rel > 0.0)) os << "tol_rel: expected > 0, got " << tol_rel;
  return os.str();
}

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

struct Grid {
  Interval win;
  int nx = 0, m = 0;  // columns 0..nx, rows -m..m
  double dx = 0.0, dpsi = 0.0;
  double x(int i) const { return win.lo + i * dx; }
  double psi(int j) const { return std::clamp(j * dpsi, -m * dpsi, m * dpsi); }
  long long key(int i, int j) const { return static_cast<long long>(i) * (2 * m + 2) + (j + m); }
};

// ---- lower bound: certified moves between exact slice intervals --------------------------------

struct LowerSearch {
  const Joint& j;
  const Grid& g;
  SliceOptions so;
  std::unordered_map<long long, std::vector<Interval>> slices;
  std::unordered_map<long long, std::vector<char>> seen;

  const std::vector<Interval>& at(int i, int jj) {
    auto it = slices.find(g.key(i, jj));
    if (it != slices.end()) return it->second;
    std::vector<Interval> v;
    feasible_link_y(j, g.x(i), g.psi(jj), so, v);
    seen[g.key(i, jj)].assign(v.size(), 0);
    return slices.emplace(g.key(i, jj), std::move(v)).first->second;
  }

  // A proved move from interval s at (i, jj) to interval n at (i2, j2).
  bool connected(int i, int jj, const Interval& s, int i2, int j2, const Interval& n) {
    const Pose a{g.x(i), 0.0, g.psi(jj)}, b{g.x(i2), 0.0, g.psi(j2)};
    const Interval o = intersect(s, n);
    if (!o.empty() && std::isfinite(o.lo) && std::isfinite(o.hi)) {
      const double y = midpoint(o);
      if (i == i2 && rotation_clear(j, a.x, y, a.psi, b.psi, so.tol)) return true;
      if (pose_move_clear(j, Pose{a.x, y, a.psi}, Pose{b.x, y, b.psi}, so.tol)) return true;
    }
    if (!std::isfinite(midpoint(s)) || !std::isfinite(midpoint(n))) return false;
    if (pose_move_clear(j, Pose{a.x, midpoint(s), a.psi}, Pose{b.x, midpoint(n), b.psi}, so.tol)) return true;
    // Turning at fixed x with a contact held in a zero-play channel (see slide_clear).
    return i == i2 && slide_clear(j, a.x, midpoint(s), a.psi, midpoint(n), b.psi, so.tol);
  }
};

// ---- upper bound: supersets of each cell's feasible y ------------------------------------------

// The y blocked for a circle of radius r at EVERY vertical line X in [u0, u1], merged and sorted.
void always_blocked(const std::vector<Wall>& walls, double rho, double u0, double u1, std::vector<Interval>& out) {
  out.clear();
  for (const Wall& w : walls)
    for (std::size_t e = 0; e < w.edge_count(); ++e) {
      const Vec2 a = w.edge_start(e), b = w.edge_end(e);
      if (u0 <= std::min(a.x, b.x) - rho || u1 >= std::max(a.x, b.x) + rho) continue;  // misses a line
      const Interval c0 = capsule_on_vertical_line(a, b, rho, u0), c1 = capsule_on_vertical_line(a, b, rho, u1);
      if (c0.empty() || c1.empty()) continue;
      const Interval both = intersect(c0, c1);  // convex capsule: the intersection over [u0, u1]
      if (!both.empty()) out.push_back(both);
    }
  std::sort(out.begin(), out.end(), [](const Interval& p, const Interval& q) { return p.lo < q.lo; });
  std::size_t k = 0;
  for (const Interval& s : out) {
    if (k > 0 && s.lo <= out[k - 1].hi) out[k - 1].hi = std::max(out[k - 1].hi, s.hi);
    else out[k++] = s;
  }
  out.resize(k);
}

void cell_superset(const Joint& j, const Grid& g, int i, int jj, double tol, std::vector<Interval>& out) {
  thread_local std::vector<Interval> blocked, next;
  out.assign(1, Interval{-kInf, kInf});
  const double pa = g.psi(jj), pb = g.psi(jj + 1);
  for (const Contact& c : j.contacts) {
    const double rho = norm(c.center), phi = std::atan2(c.center.y, c.center.x);
    const Interval cx = cos_range(phi + pa, phi + pb), sy = cos_range(phi + pa - 0.5 * kPi, phi + pb - 0.5 * kPi);
    const double u0 = g.x(i) + rho * cx.lo, u1 = g.x(i + 1) + rho * cx.hi;
    const double v_lo = rho * sy.lo, v_hi = rho * sy.hi;
    always_blocked(j.walls, c.radius - tol, u0, u1, blocked);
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
    // Shifted rooms may overlap: merge.
    std::sort(next.begin(), next.end(), [](const Interval& p, const Interval& q) { return p.lo < q.lo; });
    out.clear();
    for (const Interval& s : next) {
      if (!out.empty() && s.lo <= out.back().hi) out.back().hi = std::max(out.back().hi, s.hi);
      else out.push_back(s);
    }
    if (out.empty()) return;
  }
}

}  // namespace

ReachResult reachable_rotation(const Joint& j, const ReachOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  ReachResult res;
  Grid g;
  g.win = opt.window ? *opt.window : (j.window ? *j.window : default_window(j));
  res.window = g.win;
  g.nx = opt.x_cells;
  g.dx = g.win.width() / g.nx;
  g.m = static_cast<int>(std::ceil(opt.psi_limit / opt.dpsi));
  g.dpsi = opt.psi_limit / g.m;  // so that the last row is the limit itself
  const double tol = opt.tol_rel * joint_scale(j);

  // Lower bound: breadth-first over certified moves from the desired path's nodes.
  LowerSearch lo{j, g, SliceOptions{tol}, {}, {}};
  struct Node { int i, jj, k; };
  std::deque<Node> queue;
  for (int i = 0; i <= g.nx; ++i) {
    const std::vector<Interval>& v = lo.at(i, 0);
    const double yd = desired_y(j, g.x(i));
    for (std::size_t k = 0; k < v.size(); ++k)
      if (v[k].lo - tol <= yd && yd <= v[k].hi + tol) {
        lo.seen[g.key(i, 0)][k] = 1;
        queue.push_back({i, 0, static_cast<int>(k)});
      }
  }
  while (!queue.empty()) {
    if (++res.nodes > opt.max_nodes) { res.complete = false; break; }
    const Node n = queue.front();
    queue.pop_front();
    const Interval s = lo.at(n.i, n.jj)[n.k];
    const double psi = g.psi(n.jj), yd = desired_y(j, g.x(n.i));
    if (psi > res.up_lo) { res.up_lo = psi; res.up_pose = {g.x(n.i), midpoint(s), psi}; }
    if (psi < res.down_lo) { res.down_lo = psi; res.down_pose = {g.x(n.i), midpoint(s), psi}; }
    res.translation_lo = std::max(res.translation_lo, std::max(s.hi - yd, yd - s.lo));
    if (std::abs(n.jj) == g.m) {
      res.escapes = true;  // proved: nothing more to learn from either search
      break;
    }
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        const int i2 = n.i + di, j2 = n.jj + dj;
        if ((di == 0 && dj == 0) || i2 < 0 || i2 > g.nx || std::abs(j2) > g.m) continue;
        const std::vector<Interval>& v2 = lo.at(i2, j2);
        std::vector<char>& seen2 = lo.seen[g.key(i2, j2)];
        for (std::size_t k2 = 0; k2 < v2.size(); ++k2) {
          if (seen2[k2]) continue;
          if (!lo.connected(n.i, n.jj, s, i2, j2, v2[k2])) continue;
          seen2[k2] = 1;
          queue.push_back({i2, j2, static_cast<int>(k2)});
        }
      }
  }

  // Upper bound: flood fill over cell supersets from the cells the desired path runs through.
  res.upper_available = true;
  for (const Contact& c : j.contacts) res.upper_available = res.upper_available && c.radius > tol;
  if (res.escapes) {  // proved to reach the limit: the upper bounds are the limit itself
    res.up_hi = opt.psi_limit;
    res.down_hi = -opt.psi_limit;
    res.may_escape = true;
    res.translation_hi = kInf;
  } else if (!res.upper_available) {
    res.up_hi = opt.psi_limit;
    res.down_hi = -opt.psi_limit;
    res.translation_hi = kInf;
    res.may_escape = true;
  } else {
    std::unordered_map<long long, std::vector<Interval>> cells;
    std::unordered_map<long long, std::vector<char>> seen;
    auto cell = [&](int i, int jj) -> const std::vector<Interval>& {
      auto it = cells.find(g.key(i, jj));
      if (it != cells.end()) return it->second;
      std::vector<Interval> v;
      cell_superset(j, g, i, jj, tol, v);
      seen[g.key(i, jj)].assign(v.size(), 0);
      return cells.emplace(g.key(i, jj), std::move(v)).first->second;
    };
    std::deque<Node> q;
    for (int i = 0; i < g.nx; ++i) {
      const double y0 = desired_y(j, g.x(i)), y1 = desired_y(j, g.x(i + 1));
      const Interval path{y0, y1};  // y_d is non-decreasing in x
      for (int jj : {-1, 0}) {
        const std::vector<Interval>& v = cell(i, jj);
        for (std::size_t k = 0; k < v.size(); ++k)
          if (!intersect(v[k], Interval{path.lo - tol, path.hi + tol}).empty()) {
            seen[g.key(i, jj)][k] = 1;
            q.push_back({i, jj, static_cast<int>(k)});
          }
      }
    }
    while (!q.empty()) {
      if (++res.cells > opt.max_nodes) { res.complete = false; res.up_hi = opt.psi_limit; res.down_hi = -opt.psi_limit; res.may_escape = true; break; }
      const Node n = q.front();
      q.pop_front();
      const Interval s = cell(n.i, n.jj)[n.k];
      res.up_hi = std::max(res.up_hi, g.psi(n.jj + 1));
      res.down_hi = std::min(res.down_hi, g.psi(n.jj));
      const double ya = desired_y(j, g.x(n.i)), yb = desired_y(j, g.x(n.i + 1));
      res.translation_hi = std::max(res.translation_hi, std::max(s.hi - std::min(ya, yb), std::max(ya, yb) - s.lo));
      if (n.jj + 1 == g.m || n.jj == -g.m) res.may_escape = true;
      for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj) {
          const int i2 = n.i + di, j2 = n.jj + dj;
          if ((di == 0 && dj == 0) || i2 < 0 || i2 >= g.nx || j2 < -g.m || j2 >= g.m) continue;
          const std::vector<Interval>& v2 = cell(i2, j2);
          std::vector<char>& seen2 = seen[g.key(i2, j2)];
          for (std::size_t k2 = 0; k2 < v2.size(); ++k2)
            if (!seen2[k2] && !intersect(s, v2[k2]).empty()) {
              seen2[k2] = 1;
              q.push_back({i2, j2, static_cast<int>(k2)});
            }
        }
    }
    // The rows next to psi = 0 are always reached; the extent is at least the lower bound's.
    res.up_hi = std::max(res.up_hi, res.up_lo);
    res.down_hi = std::min(res.down_hi, res.down_lo);
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

RotationMeasures combine_measures(const Joint& j, const Evaluation& ev, const ReachResult& rr) {
  RotationMeasures m;
  m.slice = ev.max_rotation;
  const Pose slice_pose = slice_peak_pose(j, ev);
  const double up = rr.up_lo, down = -rr.down_lo;
  const double grid_best = std::max(up, down);
  if (m.slice >= grid_best) {
    m.reachable = m.slice;
    m.reachable_pose = slice_pose;
  } else {
    m.reachable = grid_best;
    m.reachable_pose = up >= down ? rr.up_pose : rr.down_pose;
  }
  m.reachable_upper = std::max({rr.up_hi, -rr.down_hi, m.reachable});
  m.escapes = rr.escapes || ev.rotation_unbounded;
  m.may_escape = rr.may_escape || m.escapes;
  m.translation = std::max(rr.translation_lo, ev.max_translation);
  m.translation_upper = std::max(rr.translation_hi, m.translation);
  return m;
}

}  // namespace vj
