#include "geometry/edge_chains.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/vertical_slice.hpp"

namespace vj {

EdgeChains::EdgeChains(const std::vector<Wall>& walls) {
  held_.resize(walls.size());
  for (std::uint32_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    const std::size_t n = wall.edge_count();
    held_[w].assign(n, 0);
    // Maximal runs of straight edges along which x never turns back (the closing edge of a closed
    // wall may start a run; runs do not wrap).
    std::size_t e = 0;
    while (e < n) {
      if (wall.edge_bulge(e) != 0.0) { ++e; continue; }
      const double dx0 = wall.edge_end(e).x - wall.edge_start(e).x;
      int dir = dx0 > 0.0 ? 1 : dx0 < 0.0 ? -1 : 0;
      std::size_t k = e + 1;
      while (k < n && wall.edge_bulge(k) == 0.0) {
        const double dx = wall.edge_end(k).x - wall.edge_start(k).x;
        const int d = dx > 0.0 ? 1 : dx < 0.0 ? -1 : 0;
        if (d != 0 && dir != 0 && d != dir) break;
        if (dir == 0) dir = d;
        ++k;
      }
      if (k - e >= kMinEdges && dir != 0) {
        Run r{w, static_cast<std::uint32_t>(e), static_cast<std::uint32_t>(k - e), dir > 0, 0.0, 0.0, -1};
        r.root = build(wall, r, 0, r.count);
        r.x0 = nodes_[static_cast<std::size_t>(r.root)].x0;
        r.x1 = nodes_[static_cast<std::size_t>(r.root)].x1;
        runs_.push_back(r);
        for (std::size_t i = e; i < k; ++i) held_[w][i] = 1;
      }
      e = k;
    }
  }
}

bool EdgeChains::holds(std::uint32_t w, std::uint32_t e) const { return w < held_.size() && e < held_[w].size() && held_[w][e]; }

std::int32_t EdgeChains::build(const Wall& w, const Run& r, std::uint32_t lo, std::uint32_t hi) {
  Node node{INFINITY, -INFINITY, INFINITY, -INFINITY, lo, hi, -1, -1};
  if (hi - lo == 1) {
    const Vec2 a = w.edge_start(r.first + lo), b = w.edge_end(r.first + lo);
    node.x0 = std::min(a.x, b.x), node.x1 = std::max(a.x, b.x), node.y0 = std::min(a.y, b.y), node.y1 = std::max(a.y, b.y);
  } else {
    const std::uint32_t mid = lo + (hi - lo) / 2;
    node.left = build(w, r, lo, mid);
    node.right = build(w, r, mid, hi);
    const Node &l = nodes_[static_cast<std::size_t>(node.left)], &q = nodes_[static_cast<std::size_t>(node.right)];
    node.x0 = std::min(l.x0, q.x0), node.x1 = std::max(l.x1, q.x1), node.y0 = std::min(l.y0, q.y0), node.y1 = std::max(l.y1, q.y1);
  }
  nodes_.push_back(node);
  return static_cast<std::int32_t>(nodes_.size() - 1);
}

Interval EdgeChains::neighbourhood(const Wall& w, const Run& r, double u, double rho) const {
  Interval best{INFINITY, -INFINITY};
  // Depth first, the nearer child first; a subtree is skipped when its reach on the line, widened
  // by 1e-12 of its size for the rounding of the edges' own arithmetic, stays inside best.
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = r.root;
  while (top > 0) {
    const Node& nd = nodes_[static_cast<std::size_t>(stack[--top])];
    const double d = std::max({0.0, nd.x0 - u, u - nd.x1});
    if (d >= rho) continue;  // every edge here: u <= x_lo - rho or u >= x_hi + rho, as the slice skips it
    const double reach = std::sqrt(rho * rho - d * d), slack = 1e-12 * (std::fabs(nd.y0) + std::fabs(nd.y1) + rho);
    if (!(nd.y1 + reach + slack > best.hi) && !(nd.y0 - reach - slack < best.lo)) continue;
    if (nd.left < 0) {
      const std::size_t e = r.first + nd.lo;
      const Interval c = capsule_on_vertical_line(w.edge_start(e), w.edge_end(e), rho, u);
      if (!c.empty()) best = {std::min(best.lo, c.lo), std::max(best.hi, c.hi)};
      continue;
    }
    const Node &l = nodes_[static_cast<std::size_t>(nd.left)], &q = nodes_[static_cast<std::size_t>(nd.right)];
    const double dl = std::max({0.0, l.x0 - u, u - l.x1}), dq = std::max({0.0, q.x0 - u, u - q.x1});
    // Pushed so that the nearer one is taken first.
    if (dl <= dq) { stack[top++] = nd.right; stack[top++] = nd.left; }
    else { stack[top++] = nd.left; stack[top++] = nd.right; }
  }
  return best;
}

bool EdgeChains::run_crossing(const Wall& w, const Run& r, double u, double& y) {
  // The edge with (a.x <= u) != (b.x <= u): x is monotone along the run, so at most one, found
  // by bisection on its vertices.
  auto vx = [&](std::uint32_t i) { return w.points[(r.first + i) % w.points.size()].x; };  // vertex i of the run, i in [0, count]
  auto above = [&](std::uint32_t i) { return r.increasing ? vx(i) > u : vx(i) <= u; };  // false, then true, along the run
  if (above(0) || !above(r.count)) return false;
  std::uint32_t lo = 0, hi = r.count;  // above(lo) false, above(hi) true
  while (hi - lo > 1) {
    const std::uint32_t mid = lo + (hi - lo) / 2;
    (above(mid) ? hi : lo) = mid;
  }
  const Vec2 a = w.edge_start(r.first + lo), b = w.edge_end(r.first + lo);
  y = a.y + (u - a.x) * (b.y - a.y) / (b.x - a.x);
  return true;
}

}  // namespace vj
