// The result of evaluating a joint, shared by the exact method and the grid method
// (a Ceres-style summary: what was found, where, how, and how long it took).
#pragma once
#include <string>
#include <vector>

#include "geometry/interval.hpp"
#include "objectives/blocked.hpp"

namespace vj {

struct ProfilePoint {
  double x = 0.0;          // reference-point x [length]
  double psi_plus = 0.0;   // largest rotation >= 0 in the component at this x [rad]
  double psi_minus = 0.0;  // smallest rotation <= 0 [rad]
  double translation = 0.0;  // largest |y - y_d(x)| in the component [length]
  bool desired_feasible = true;  // the desired pose itself is feasible at this x
};

// Where a profile column's continuations ended: each side's last certified rotation and the
// component's intervals there (objectives/rotation_extent.hpp: ExtentResult::last). A joint whose
// slices hold this one's (the same joint with more play) reaches them too, so its own columns at
// the same x may start there (EvalOptions::warm_start: the play probe).
struct ColumnEnd {
  double x = 0.0;                              // [length]
  double psi_plus = 0.0, psi_minus = 0.0;      // [rad]
  std::vector<Interval> up_last, down_last;    // y of the component there [length]
};

struct Evaluation {
  std::string method;             // "exact" or "grid"
  bool blocked = false;           // the desired path is blocked (see `block`)
  BlockedReport block;
  double max_rotation = 0.0;      // max over the window of max(psi_plus, -psi_minus) [rad]
  double argmax_x = 0.0;          // x where it is reached [length]
  double argmax_psi = 0.0;        // the signed rotation there [rad]
  bool rotation_unbounded = false;  // the component reaches the rotation limit somewhere
  double unbounded_x = 0.0;       // the first x (profile order) where it does [length]
  double psi_limit = 0.0;         // that limit [rad]
  double max_translation = 0.0;   // max over the window of the translation [length]
  double argmax_translation_x = 0.0;
  bool translation_unbounded = false;  // the component's y is unbounded somewhere
  Interval window;                // x-range analysed [length]
  std::string window_source;      // "file", "option" or "default"
  std::vector<ProfilePoint> profile;  // sorted by x
  bool converged = true;          // false if some psi search hit its trial cap (values are lower bounds)
  double seconds = 0.0;           // the evaluation's own wall time, without start-up and I/O
  long long work = 0;             // slice computations (exact) or poses tested (grid)
  std::size_t samples_skipped = 0;  // exact: sample x a bound proved below the best column (objectives/x_pruning.hpp)
  std::size_t sample_bounds = 0;    // exact: the shrunk columns those bounds took
  std::vector<ColumnEnd> column_ends;  // the exact method's profile columns, by x (not written out)
  // The columns its peak refinement computed (one side each, the other's empty) and the column at
  // each refined peak: the play probe's columns at the same x go on from them (not written out).
  std::vector<ColumnEnd> peak_ends;
};

}  // namespace vj
