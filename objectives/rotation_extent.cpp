#include "objectives/rotation_extent.hpp"

#include <algorithm>
#include <cmath>

#include "objectives/link_slice.hpp"

namespace vj {

std::vector<Interval> desired_intervals(const Joint& j, double x, const SliceOptions& opt) {
  std::vector<Interval> all, out;
  feasible_link_y(j, x, 0.0, opt, all);
  const double yd = desired_y(j, x);
  for (const Interval& s : all)
    if (s.lo - opt.tol <= yd && yd <= s.hi + opt.tol) out.push_back(s);
  return out;
}

namespace {

double widest(const std::vector<Interval>& v) {
  double w = 0.0;
  for (const Interval& s : v) w = std::max(w, s.width());
  return w;
}

}  // namespace

ExtentResult rotation_extent(const Joint& j, double x, const std::vector<Interval>& start,
                             int direction, const ExtentOptions& opt) {
  ExtentResult res;
  if (start.empty()) return res;
  const double tol = opt.slice.tol;
  std::vector<Interval> tracked = start, trial, accepted;
  for (const Interval& s : tracked) {
    res.y_lo = std::min(res.y_lo, s.lo);
    res.y_hi = std::max(res.y_hi, s.hi);
  }
  // Work in t = |psi| >= 0; psi = direction * t.
  double t = 0.0, w = widest(tracked);
  double t_prev = -1.0, w_prev = 0.0;  // the accepted step before, for the secant
  double t_fail = kInf;                // smallest t known to fail
  // First trial from a rough rate: interval ends move at most about 2 |a| per radian.
  double rate = 0.0;
  for (const Contact& c : j.contacts) rate = std::max(rate, 2.0 * norm(c.center));
  double step = std::clamp(rate > 0.0 ? 0.5 * w / rate : 0.01, opt.psi_tol, 0.02);
  int stalled = 0;

  while (true) {
    if (t >= opt.psi_limit) {
      res.reached_limit = true;
      break;
    }
    double target;
    if (t_fail < kInf) {
      const double gap = t_fail - t;
      if (gap <= opt.psi_tol) break;
      target = t + 0.5 * gap;
      if (t_prev >= 0.0 && w_prev > w && stalled < 2) {
        // Secant prediction of where the width reaches zero, kept inside the bracket.
        const double pred = t + w * (t - t_prev) / (w_prev - w);
        target = std::clamp(pred, t + std::min(opt.psi_tol, 0.5 * gap), t_fail - 0.01 * gap);
      }
    } else {
      target = t + step;
      if (t_prev >= 0.0 && w_prev > w) {
        const double pred = t + w * (t - t_prev) / (w_prev - w);
        if (pred > t && pred < target) target = std::max(pred, t + opt.psi_tol);
      }
      target = std::min(target, opt.psi_limit);
    }

    ++res.trials;
    feasible_link_y(j, x, direction * target, opt.slice, trial);
    accepted.clear();
    for (const Interval& n : trial) {
      for (const Interval& s : tracked) {
        const Interval o = intersect(n, s);
        if (o.empty()) continue;
        const double ym = 0.5 * (o.lo + o.hi);
        if (rotation_clear(j, x, ym, direction * t, direction * target, tol)) {
          accepted.push_back(n);
          break;
        }
      }
    }
    if (accepted.empty()) {
      const double old_gap = t_fail - t;
      t_fail = target;
      stalled = (t_fail - t) > 0.5 * old_gap ? stalled + 1 : 0;
      continue;
    }
    const double new_w = widest(accepted);
    t_prev = t;
    w_prev = w;
    const double old_gap = t_fail - t;
    t = target;
    w = new_w;
    if (t_fail < kInf) stalled = (t_fail - t) > 0.5 * old_gap ? stalled + 1 : 0;
    step *= 2.0;
    tracked.swap(accepted);
    for (const Interval& s : tracked) {
      res.y_lo = std::min(res.y_lo, s.lo);
      res.y_hi = std::max(res.y_hi, s.hi);
    }
  }
  res.psi = direction * t;
  return res;
}

}  // namespace vj
