// The lower bound of the reachable search (objectives/reachable, docs/evaluator.md): grids of
// exact feasible y-intervals whose nodes are joined only by moves proved feasible, each level
// twice as fine as the one before and seeded with every node proved before. Every node it holds is
// reachable from the desired path by its chain of parents.
#pragma once
#include <vector>

#include "geometry/interval.hpp"
#include "geometry/vertical_slice.hpp"
#include "objectives/joint.hpp"

namespace vj::reach {

struct Proved {
  Pose pose;       // (x, middle of the interval, psi)
  Interval s;      // the exact feasible y-intervals at (x, psi) that holds it
  int level = 0;   // grid level and indices, so that finer grids find it again
  long long i = 0, r = 0;
  int parent = -1; // the node it was reached from (-1: on the desired path)
};

class LowerGrid {
 public:
  // Level 0: nx columns over the window, m rows per side up to +-limit. tol: touching tolerance.
  LowerGrid(const Joint& j, Interval win, double limit, double tol, int nx, int m)
      : j_(j), win_(win), limit_(limit), so_{tol}, nx_(nx), m_(m) {}

  // Searches level `level` over the x-range `box`, from the desired path there and from every node
  // proved before that lies on this grid (dyadic: a coarser grid's points are this one's, bit for
  // bit). Stops early once work() reaches `budget` or on reaching the limit (escape()).
  void run(int level, Interval box, long long budget);

  // A proved move from node a to the interval s at (x2, psi2): a pure rotation by the exact arc
  // test, a straight move with the |a| dpsi^2 / 8 margin, or a slide (link_slice.hpp).
  bool connected(const Proved& a, double x2, double psi2, const Interval& s) const;

  const std::vector<Proved>& nodes() const { return nodes_; }
  int escape() const { return escape_; }  // a node at +-limit, or -1
  long long work() const { return work_; }  // slices computed

 private:
  const Joint& j_;
  Interval win_;
  double limit_;
  SliceOptions so_;
  int nx_, m_;
  std::vector<Proved> nodes_;
  int escape_ = -1;
  long long work_ = 0;
};

}  // namespace vj::reach
