#include "objectives/x_pruning.hpp"

#include "geometry/contact_shape.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace vj {

XPruningResult prune_samples(const std::vector<double>& xs, const XPruning& p) {
  XPruningResult r;
  const std::size_t n = xs.size();
  if (n == 0) return r;
  std::vector<char> done(n, 0);
  std::vector<ColumnValue> val(n);
  double best_peak = -std::numeric_limits<double>::infinity();
  std::vector<double> top;  // the largest translations found, largest first, at most p.translation_rank
  auto evaluate = [&](std::size_t k) {
    if (done[k]) return;
    done[k] = 1;
    val[k] = p.column(k);
    best_peak = std::max(best_peak, val[k].peak);
    top.insert(std::upper_bound(top.begin(), top.end(), val[k].translation, std::greater<double>()), val[k].translation);
    if (top.size() > p.translation_rank) top.pop_back();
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
    // A profile whose bounds skip nothing in their first tries (a zero-play joint whose rotation
    // grows fast with play) gets a column at every sample from then on: at most that many bounds lost.
    const bool bounding = !(r.skipped.empty() && r.bounds >= p.give_up_after);
    if (const std::optional<ColumnValue> b = bounding ? p.bound(m, h, false) : std::nullopt) {
      ++r.bounds;
      const double shift = p.translation ? p.desired_shift(m, h) : 0.0;
      bool below = b->bounded && b->peak < best_peak;
      // The translation: below half of the largest (sampled), else, refined as step 5 refines a
      // column's, below the least of the largest translation_rank found.
      if (below && p.translation && !(b->translation + shift <= 0.5 * top.front())) {
        below = false;
        // (Refining only raises a column's translation: where the sampled one is not below, neither is it.)
        if (top.size() == p.translation_rank && b->translation + shift < top.back())
          if (const std::optional<ColumnValue> f = p.bound(m, h, true)) {
            ++r.bounds;
            below = f->bounded && f->translation + shift < top.back();
          }
      }
      if (below) {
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

std::optional<ColumnValue> shrunk_column(const Joint& j, Joint& shrunk, double m, double h, const ExtentOptions& eo, bool translation, long long& work) {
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
  ExtentOptions ey = eo;
  ey.refine_y = translation;  // the translation as step 5 reads a column's: refined between psi steps
  const ExtentResult up = rotation_extent(shrunk, m, start, +1, ey), down = rotation_extent(shrunk, m, start, -1, ey);
  work += up.trials + down.trials;
  v.peak = std::max(up.psi, -down.psi) + eo.psi_tol;  // the true ends lie within psi_tol above the column's
  const double yd = desired_y(shrunk, m), y_lo = std::min(up.y_lo, down.y_lo), y_hi = std::max(up.y_hi, down.y_hi);
  const bool y_bounded = std::isfinite(y_lo) && std::isfinite(y_hi);
  v.translation = y_bounded ? std::max(y_hi - yd, yd - y_lo) : std::numeric_limits<double>::infinity();
  v.bounded = !up.reached_limit && !down.reached_limit && up.converged && down.converged && y_bounded;
  return v;
}

}  // namespace vj
