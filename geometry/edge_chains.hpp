// A detailed wall's long runs of straight edges monotone in x, for the slice at X = u (issue 26,
// item 4): along a wave of 19,000 points a contact of radius rho meets some 2,000 edges on one
// line, and almost all of them are dominated by the few nearest the line.
//
// Why one interval per run. The points of a run with |p.x - u| < rho are one connected piece of
// it (x is monotone along the run), and each gives a nonempty chord of its disk on X = u that
// moves continuously with it; so the run's neighbourhood of radius rho meets X = u in one
// interval, [the least lower end, the largest upper end] over the edges with d(u, x-extent) < rho.
// (The slice's own merge gives the same: each pair of consecutive edges that meet the line shares
// a vertex with |v.x - u| < rho, whose chord both capsules hold.)
//
// Why the bound. Every point of an edge's capsule on X = u lies within sqrt(rho^2 - d^2) of some
// point of the edge in y, d the line's distance from the edge's x-extent. A subtree of edges with
// x-extent [x0, x1] and y-extent [y0, y1] reaches no higher on the line than y1 + sqrt(rho^2 - d^2)
// and no lower than y0 - sqrt(rho^2 - d^2); a subtree whose bounds (a little more, for rounding)
// stay inside the ends found so far is skipped. The ends are then the ones every edge gives, bit
// for bit (each edge met is computed as the full scan computes it).
#pragma once
#include <cstdint>
#include <vector>

#include "geometry/interval.hpp"
#include "geometry/shapes.hpp"

namespace vj {

class EdgeChains {
 public:
  static constexpr std::size_t kMinEdges = 16;  // a shorter run stays with the other edges

  explicit EdgeChains(const std::vector<Wall>& walls);
  // Whether edge e of wall w belongs to a run (and so is answered here, not edge by edge).
  bool holds(std::uint32_t w, std::uint32_t e) const;
  std::size_t runs() const { return runs_.size(); }

  // For the certificates: calls f(wall, piece) on the runs' edges whose x-extent meets [lo, hi],
  // skipping every subtree for which apart(x0, x1, y0, y1) says no edge in that box can make f
  // true, until f returns true; returns whether one did.
  template <class Apart, class F>
  bool any_in_runs(const std::vector<Wall>& walls, double lo, double hi, Apart&& apart, F&& f) const {
    for (const Run& r : runs_) {
      if (r.x1 < lo || r.x0 > hi) continue;
      std::int32_t stack[128];
      int top = 0;
      stack[top++] = r.root;
      while (top > 0) {
        const Node& nd = nodes_[static_cast<std::size_t>(stack[--top])];
        if (nd.x1 < lo || nd.x0 > hi || apart(nd.x0, nd.x1, nd.y0, nd.y1)) continue;
        if (nd.left < 0) {
          if (f(walls[r.wall], walls[r.wall].piece(r.first + nd.lo))) return true;
          continue;
        }
        stack[top++] = nd.right;
        stack[top++] = nd.left;
      }
    }
    return false;
  }

  // For each run that X = u meets (rho > 0): its wall, the run's interval of the contact's
  // neighbourhood of radius rho on the line (empty when no edge is near), and, when the wall is
  // closed, where the run crosses the line (the half-open rule of vertical_slice.cpp; NaN when
  // it does not). Visits each such run once, in order.
  template <class F>
  void on_vertical_line(const std::vector<Wall>& walls, double u, double rho, F&& f) const {
    for (const Run& r : runs_) {
      if (!(u > r.x0 - rho && u < r.x1 + rho)) continue;  // the slice skips such edges too
      double crossing = 0.0;
      const bool crosses = walls[r.wall].closed && run_crossing(walls[r.wall], r, u, crossing);
      f(r.wall, neighbourhood(walls[r.wall], r, u, rho), crosses, crossing);
    }
  }

 private:
  struct Node {
    double x0, x1, y0, y1;
    std::uint32_t lo, hi;        // the run's edges [lo, hi) (offsets from the run's first edge)
    std::int32_t left, right;    // children, -1 for a leaf (one edge)
  };
  struct Run {
    std::uint32_t wall, first, count;  // edges first .. first + count - 1 of the wall
    bool increasing;                   // x nondecreasing along the run (else nonincreasing)
    double x0, x1;                     // the run's x-extent
    std::int32_t root;
  };
  std::int32_t build(const Wall& w, const Run& r, std::uint32_t lo, std::uint32_t hi);
  Interval neighbourhood(const Wall& w, const Run& r, double u, double rho) const;
  static bool run_crossing(const Wall& w, const Run& r, double u, double& y);

  std::vector<Run> runs_;
  std::vector<Node> nodes_;
  std::vector<std::vector<char>> held_;  // per wall, per edge
};

}  // namespace vj
