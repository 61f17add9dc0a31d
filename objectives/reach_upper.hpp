// The upper bound of the reachable search (objectives/reachable, docs/evaluator.md): a tree of
// (x, psi) cells, each with a superset of its feasible y, flood-filled from the desired path. The
// highest cell the flood reaches bounds the rotation; only the frontier (cells past the caller's
// cut that the inside reaches) is split, so the bound tightens where it is decided.
#pragma once
#include <utility>
#include <vector>

#include "geometry/interval.hpp"
#include "objectives/joint.hpp"

namespace vj::reach {

struct Cell {
  Cell(double a, double b, double c, double d) : x0(a), x1(b), p0(c), p1(d) {}
  double x0, x1, p0, p1;       // [x0, x1] [length] x [p0, p1] [rad]
  int kid = -1;                // the first of two children (kid, kid + 1), or -1 for a leaf
  char made_by = 0;            // the axis of the split that made it: 'x', 'p', or 0 for a root
  bool computed = false;
  double t = 0.0;              // shear: ys holds y - t x (0, or tan theta for a cell right of the
                               // transition whose sheared superset is the tighter; set by compute)
  std::vector<Interval> ys;    // superset of the feasible y - t x over the cell (cell_superset.hpp)
  std::vector<int> seen;       // per interval: the round that reached it
  std::vector<std::pair<int, int>> from;  // per interval: the (cell, interval) it was reached from
  std::vector<int> nbr;        // a leaf's neighbours: the other leaves its closed rectangle meets
};

// Whether interval a (of y - ta x) and interval b (of y - tb x) may hold one pose (x, y) with x in
// [x0, x1], the common boundary's x-range of two touching cells. Same shear: the same coordinate
// there, compared as they stand. Otherwise both in y over [x0, x1] (a superset: it may join more,
// never less).
bool sheared_intervals_meet(double ta, Interval a, double tb, Interval b, double x0, double x1);
// An interval of y - from x over x in [x0, x1], as an interval of y - to x (a superset of it):
// a child cell sheared where its parent is not takes the parent's superset so.
Interval reshear(Interval a, double from, double to, double x0, double x1);

class UpperTree {
 public:
  // nx root columns over the window; root rows of height dp from psi = 0 (the last ones clipped
  // at +-limit). tol: the touching tolerance [length].
  UpperTree(const Joint& j, Interval win, double limit, double tol, int nx, double dp);

  struct Component {
    double hi_up = 0.0, hi_down = 0.0;     // highest p1 / lowest p0 of the component's cells [rad]
    double translation = 0.0;              // largest |y - y_d| over the component's intervals [length]
    std::vector<std::pair<int, int>> frontier;  // (cell, interval) past the cut, reached from inside it
    std::vector<std::pair<int, int>> reached;   // every (cell, interval) the flood reached: the component lies in them
  };

  // The flood fill over the current leaves, in two phases: first within the cells inside the cut
  // [-thr_down, thr_up] (collecting the frontier: the cells past it that this part reaches), then
  // on from the frontier, for the component's full extent. Certified: the component of feasible
  // poses holding the desired path lies in the cells it reaches.
  Component flood(double thr_up, double thr_down);

  // The cells the last flood reached (cell, interval) through, back to the desired path.
  std::vector<int> chain(int id, int q) const;

  // Splits a leaf in x or in psi: the split that empties more children, else the other axis than
  // the one that made it (a kd-tree: a long cell along a straight channel, where x decides
  // nothing, stays long). A child's superset is intersected with its parent's: never looser.
  void split(int id);

  const Cell& cell(int id) const { return cells_[id]; }
  // Interval q of cell id in y: at reference-point x, and over the whole cell (a superset of both).
  Interval y_at(int id, int q, double x) const;
  Interval y_over(int id, int q) const;
  long long work() const { return work_; }  // supersets computed

 private:
  double x(int i) const;
  double p(int r) const;
  double arm() const;  // the largest |a_i|
  void compute(Cell& k, const Cell* parent);
  void ensure(int id);
  // Every leaf whose closed rectangle meets [x0, x1] x [p0, p1]. Cell edges are inherited by copy
  // from the bisection that made them, so neighbours compare equal exactly.
  void leaves_touching(double x0, double x1, double p0, double p1, std::vector<int>& out) const;
  // Whether two cells' closed rectangles meet (the same test as leaves_touching's).
  bool touch(int a, int b) const;
  // The shear a cell starting at x0 may take besides 0: tan theta where the whole cell is right of
  // the transition (the desired path's second, straight piece), else 0.
  double shear_at(double x0) const;
  // The range of y_d(x) - t x over the cell: the desired path in the cell's coordinates.
  Interval path_offset(const Cell& k) const;
  // Whether interval a of cell ka and interval b of cell kb (touching cells) may hold one pose of
  // their common boundary (sheared_intervals_meet).
  bool joined(const Cell& ka, const Interval& a, const Cell& kb, const Interval& b) const;

  const Joint& j_;
  Interval win_;
  double limit_, tol_;
  int nx_, m_ = 0;
  double dx_ = 0.0, dp_ = 0.0;
  std::vector<Cell> cells_;
  int round_ = 0;
  long long work_ = 0;
};

}  // namespace vj::reach
