#include "objectives/x_pruning.hpp"

#include "geometry/contact_shape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace vj {

XPruningResult prune_samples(const std::vector<double>& xs, const XPruning& p) {
  XPruningResult r;
  const std::size_t n = xs.size();
  if (n == 0) return r;
  std::vector<char> done(n, 0);
  std::vector<ColumnValue> val(n);
  double best_peak = -std::numeric_limits<double>::infinity(), best_translation = best_peak;
  auto evaluate = [&](std::size_t k) {
    if (done[k]) return;
    done[k] = 1;
    val[k] = p.column(k);
    best_peak = std::max(best_peak, val[k].peak);
    best_translation = std::max(best_translation, val[k].translation);
  };
  const std::size_t first = std::min(n, std::max<std::size_t>(p.first, 2));
  for (std::size_t i = 0; i < first; ++i) evaluate(first == 1 ? 0 : i * (n - 1) / (first - 1));

  // The gaps between evaluated samples, the one beside the highest column first: the peak is
  // found early, and the bounds then skip more.
  struct Gap {
    std::size_t lo, hi;
    double key;
    bool operator<(const Gap& o) const { return key < o.key; }
  };
  std::priority_queue<Gap> gaps;
  auto push = [&](std::size_t lo, std::size_t hi) {
    if (hi > lo + 1) gaps.push({lo, hi, std::max(val[lo].peak, val[hi].peak)});
  };
  for (std::size_t k = 0, last = 0; k < n; ++k)
    if (done[k]) {
      if (k > 0) push(last, k);
      last = k;
    }
  while (!gaps.empty()) {
    const Gap g = gaps.top();
    gaps.pop();
    if (g.hi - g.lo - 1 <= p.leaf) {
      for (std::size_t k = g.lo + 1; k < g.hi; ++k) evaluate(k);
      continue;
    }
    const double m = 0.5 * (xs[g.lo] + xs[g.hi]), h = 0.5 * (xs[g.hi] - xs[g.lo]);
    if (const std::optional<ColumnValue> b = p.bound(m, h)) {
      ++r.bounds;
      const bool rotation_below = b->bounded && b->peak < best_peak;
      const bool translation_below = !p.translation || b->translation + p.desired_shift(m, h) <= 0.5 * best_translation;
      if (rotation_below && translation_below) {
        r.skipped.push_back({xs[g.lo], xs[g.hi]});
        r.skipped_samples += g.hi - g.lo - 1;
        continue;
      }
    }
    const std::size_t mid = g.lo + (g.hi - g.lo) / 2;
    evaluate(mid);
    push(g.lo, mid);
    push(mid, g.hi);
  }
  std::sort(r.skipped.begin(), r.skipped.end());
  return r;
}

std::optional<ColumnValue> shrunk_column(const Joint& j, Joint& shrunk, double m, double h, const ExtentOptions& eo, long long& work) {
  for (std::size_t k = 0; k < j.contacts.size(); ++k) {
    const std::optional<ContactShape> s = offset_shape(j.contacts[k].shape, -h);
    if (!s) return std::nullopt;
    shrunk.contacts[k].shape = *s;
  }
  ColumnValue v;
  const std::vector<Interval> start = desired_intervals(shrunk, m, eo.slice);
  if (start.empty()) {  // cannot be where the desired path is clear: no bound
    v.bounded = false;
    return v;
  }
  const ExtentResult up = rotation_extent(shrunk, m, start, +1, eo), down = rotation_extent(shrunk, m, start, -1, eo);
  work += up.trials + down.trials;
  v.peak = std::max(up.psi, -down.psi) + eo.psi_tol;  // the true ends lie within psi_tol above the column's
  const double yd = desired_y(shrunk, m), y_lo = std::min(up.y_lo, down.y_lo), y_hi = std::max(up.y_hi, down.y_hi);
  const bool y_bounded = std::isfinite(y_lo) && std::isfinite(y_hi);
  v.translation = y_bounded ? std::max(y_hi - yd, yd - y_lo) : std::numeric_limits<double>::infinity();
  v.bounded = !up.reached_limit && !down.reached_limit && up.converged && down.converged && y_bounded;
  return v;
}

}  // namespace vj
