// Which of the slice measure's sample x need a column (issue 26, item 4): a branch and bound over
// the sorted sample x, for detailed profiles whose every wall vertex brings corner events.
//
// The bound. Let |x' - m| <= h. The link at (x', y, psi) is the link at (m, y, psi) moved by
// x' - m along x, so each contact's shape at the first pose holds the same shape shrunk by h
// (eroded: `offset_shape(s, -h)`) at the second. A pose free at x' is therefore free at m for the
// joint with every contact shrunk by h, and the move maps the slice at x' into that joint's slice
// at m, psi kept. The desired pose (x', y_d(x'), 0) lands on (m, y_d(x'), 0), joined to (m,
// y_d(m), 0) at psi = 0 by the images of the desired poses between x' and m (y_d is continuous).
// So the component at x' lands inside the shrunk joint's component at m:
//   psi_plus(x') <= psi_plus_shrunk(m),  -psi_minus(x') <= -psi_minus_shrunk(m),
//   translation(x') <= translation_shrunk(m) + max |y_d(x') - y_d(m)|.
// A column is accurate to its psi_tol (objectives/rotation_extent.hpp: the true end lies in
// [extent, extent + psi_tol]), so a gap of sample x whose shrunk column at its middle, plus
// psi_tol, stays below the best column found holds no sample that could be the peak, and its
// samples are skipped. The translation's columns are sampled at psi steps, and evaluate_exact's
// step 5 refines the four largest (those within half of the largest) between steps; a gap is
// skipped for the translation when its bound, sampled, is below half of the largest found (step 5
// would not refine its columns), or, refined between steps as step 5 refines a column, below the
// fourth largest found (its columns are not among the four step 5 refines, and stay below what
// they read). Both read a column's translation as step 5 does: as sampled, or refined, between
// certified psi steps, not as a bound between them. A profile whose first 64 bounds skip nothing
// gets a column at every sample from then on.
#pragma once
#include <functional>
#include <optional>
#include <vector>

#include "objectives/joint.hpp"
#include "objectives/rotation_extent.hpp"

namespace vj {

// What the pruning reads of a column.
struct ColumnValue {
  double peak = 0.0;         // max(psi_plus, -psi_minus) [rad]
  double translation = 0.0;  // [length]
  bool bounded = true;       // false: the rotation reached its limit, or y is unbounded, or a psi search did not converge
};

struct XPruning {
  // Evaluate the exact column at sample k (the caller keeps it).
  std::function<ColumnValue(std::size_t k)> column;
  // The shrunk joint's column at x = m, every contact shrunk by h; none where a contact cannot be
  // shrunk that far. Its peak includes the columns' psi_tol. refined: its translation refined
  // between psi steps (ExtentOptions::refine_y), as step 5 refines the largest.
  std::function<std::optional<ColumnValue>(double m, double h, bool refined)> bound;
  // The largest |y_d(x') - y_d(m)| over |x' - m| <= h [length].
  std::function<double(double m, double h)> desired_shift;
  bool translation = true;  // the translation counts: gaps are kept where it could be large
  std::size_t translation_rank = 4;  // evaluate_exact's step 5 refines this many of the largest translations (it sets this)
  std::size_t first = 64;   // evenly spread samples evaluated before any bound
  std::size_t leaf = 8;     // a gap of at most this many samples is evaluated, not bounded
  std::size_t give_up_after = 64;  // bounds that skip nothing before the rest is evaluated sample by sample
};

struct XPruningResult {
  std::vector<std::pair<double, double>> skipped;  // the gaps skipped, as (x before, x after): both evaluated
  std::size_t skipped_samples = 0;
  std::size_t bounds = 0;  // shrunk columns computed
};

// xs sorted. Every sample not in a skipped gap gets its column.
XPruningResult prune_samples(const std::vector<double>& xs, const XPruning& p);

// The bound above for the gap [m - h, m + h]: the column at m of j with every contact shrunk by h,
// its peak plus eo.psi_tol; none where a contact is smaller than h. `shrunk` is scratch: a copy of
// j (its walls and their broad phase reused, its contacts overwritten). Its slices are added to work.
std::optional<ColumnValue> shrunk_column(const Joint& j, Joint& shrunk, double m, double h, const ExtentOptions& eo, bool translation, long long& work);

}  // namespace vj
