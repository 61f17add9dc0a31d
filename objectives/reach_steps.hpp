// The named steps of the reachable search (objectives/reachable.hpp, docs/evaluator.md,
// "Reachable rotation"), each a piece of its own so that it can be read and tested alone.
// reachable_rotation() only orders them:
//   1. seed_from_slice: the slice measure's certified profile, the first lower bound;
//   2. resolution_for: the grid and tree resolution, from the geometry;
//   3. LowerBound: the grids of proved nodes and the climb from their best ones (cannot leak);
//   4. escape_chain: the escape witness, a chain of proved moves from the desired path;
//   5. bound_round: one flood of the upper tree, and the bounds it certifies (cannot miss);
//   6. frontier_splits / split_cells: where the tree is refined next (progress, not proof);
//   7. CutWidening: the cut past the proved rotation, widened when the frontier stays feasible;
//   8. WorkBudget: when the search stops, and when the lower bound gets its turn.
#pragma once
#include <vector>

#include "geometry/interval.hpp"
#include "objectives/evaluation.hpp"
#include "objectives/joint.hpp"
#include "objectives/reach_lower.hpp"
#include "objectives/reach_upper.hpp"
#include "objectives/reachable.hpp"
#include "objectives/rotation_extent.hpp"

namespace vj::reach {

// Step 1. The slice measure's certified profile bounds the reachable rotation and translation
// from below (the slice component lies in the reachable one), when the evaluation analysed the
// same window `win`. Returns true when the slice continuation itself reached the limit: an escape
// is proved then, and `res` is final.
bool seed_from_slice(const Joint& j, const Evaluation& ev, Interval win, double limit, ReachResult& res);

// Step 2. Resolution from the geometry, never a fixed count: grid columns about the smallest
// contact radius apart (the width of the features that make rotation), rows fine enough to see
// the rotation proved so far (lo0); tree roots a few contact sizes wide, with a row boundary just
// past lo0 (half the tolerance above it), so that no root row straddles the cut all along a
// channel where nothing turns.
struct Resolution {
  int grid_nx = 4, grid_m = 8;  // the lower grid's level-0 columns, and rows per side
  int tree_nx = 1;              // the upper tree's root columns
  double tree_dp = 0.0;         // the upper tree's root row height [rad]
};
Resolution resolution_for(const Joint& j, Interval win, double limit, double tol, double lo0);

// Step 3. The lower bound: grid levels of nodes joined only by proved moves (LowerGrid), each
// node's pose and interval taken into `res` (up_lo, down_lo, their poses, translation_lo), then
// the highest node of each side still undecided lifted by the certified continuation and a climb
// along x. Every bound it raises is attained by a pose reachable from the desired path.
class LowerBound {
 public:
  LowerBound(const Joint& j, Interval win, double limit, double tol, double tol_len, const Resolution& r);

  // Runs grid level `level` over the x-range `box` until the grid's work reaches `budget`, and
  // takes its nodes into res. Returns the node at the limit (an escape) or -1.
  int run_level(int level, Interval box, long long budget, ReachResult& res);
  // Lifts the highest node of each side whose bracket is still open in res (each_side: each
  // side's own; else the overall rotation's), climbing at the level's column width.
  void lift(int level, bool each_side, ReachResult& res) const;

  const LowerGrid& grid() const { return grid_; }
  long long work() const { return grid_.work(); }

 private:
  void absorb(ReachResult& res);
  void climb(ReachResult& res, int dir, double x, std::vector<Interval> seed, double seed_psi, double step) const;
  void record(ReachResult& res, int dir, double x, double psi, double y_ref) const;

  const Joint& j_;
  Interval win_;
  double tol_, tol_len_, x_floor_;
  int grid_nx_;
  ExtentOptions eo_;
  LowerGrid grid_;
  std::size_t absorbed_ = 0;  // grid nodes before this index are already in res
};

// Step 4. The escape witness: the nodes from one on the desired path (parent -1) to `id`, each
// reached from the one before by a proved move (LowerGrid::connected), and their poses.
std::vector<int> escape_chain(const LowerGrid& grid, int id);
std::vector<Pose> escape_witness(const LowerGrid& grid, int id);

// The cut past which an upper-tree cell is undecided: psi above `up` or below -`down` [rad].
struct Cut {
  double up = 0.0, down = 0.0;
};

// Step 5. One round of the upper bound: the flood from the desired path over the tree's leaves at
// `cut`, and the bounds it certifies written into res (up_hi, down_hi, translation_hi, never below
// the proved ones). Decided when the bracket is within tol (each side's with each_side); the
// component's cells are then kept in res.component and res.tight is set.
struct BoundRound {
  UpperTree::Component comp;
  bool decided = false;
};
BoundRound bound_round(UpperTree& upper, Cut cut, bool each_side, double tol, ReachResult& res);

// Step 6. What a round of the upper bound splits. A frontier cell whose centre holds no truly
// feasible pose in its interval is split itself (frontier_cells); one that does is reached either
// because the component truly rises there or through a neck of coarser cells below the cut (a
// leak): the coarser cells of its chain are split then (chain_cells), at most 16 chains a round.
struct Splits {
  std::vector<int> chain_cells, frontier_cells;
  long long trials = 0;  // exact slice tests made
};
Splits frontier_splits(const Joint& j, UpperTree& upper, const UpperTree::Component& comp, Cut cut, double tol_len);
// Splits them: a frontier cell twice over (once in each axis, unless a split empties a child), as
// its children past the cut would be the next round's frontier anyway; each cell once.
void split_cells(UpperTree& upper, const Splits& s, Cut cut);

// Step 7. The cut is the proved rotation plus `widen` tolerances. When every frontier cell stays
// truly feasible for 4 rounds the component truly passes the cut by more than the lower bound has
// proved; the cut is doubled then, so that the frontier empties and the bound comes down to the
// wider cut (certified at any cut; tight only if the lower bound catches up).
struct CutWidening {
  double widen = 1.0;
  int stuck = 0;
  Cut cut(const ReachResult& res, bool each_side, double tol) const;
  void after_round(bool every_frontier_cell_feasible);
};

// Step 8. The work budget: cells + nodes + continuation trials, against the caller's max_work; and
// the balance between the bounds (either may be the loose one): the lower bound runs its next
// level once the upper tree has spent more than twice the lower's work (plus 1000) since the last
// level, with a budget of what the upper tree has spent, at least 2000, plus twice its latest spend.
struct WorkBudget {
  long long max_work = 0;
  long long upper_at_last_level = 0;
  bool spent(long long upper, long long lower, long long trials) const { return upper + lower + trials > max_work; }
  bool lower_turn(long long upper, long long lower) const { return upper - upper_at_last_level > 2 * lower + 1000; }
  long long lower_budget(long long upper, long long lower) const;
  void lower_ran(long long upper) { upper_at_last_level = upper; }
};

}  // namespace vj::reach
