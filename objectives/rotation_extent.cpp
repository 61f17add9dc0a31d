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

// The middle of an interval, or its finite end when it is unbounded on one side.
double mid(const Interval& s) {
  if (std::isinf(s.lo) && std::isinf(s.hi)) return 0.0;
  if (std::isinf(s.lo)) return s.hi - 1.0;
  if (std::isinf(s.hi)) return s.lo + 1.0;
  return midpoint(s);
}

double widest(const std::vector<Interval>& v) {
  double w = 0.0;
  for (const Interval& s : v) w = std::max(w, s.width());
  return w;
}

}  // namespace

ExtentResult rotation_extent(const Joint& j, double x, const std::vector<Interval>& start,
                             int direction, const ExtentOptions& opt) {
  return rotation_extent_from(j, x, start, 0.0, direction, opt);
}

ExtentResult rotation_extent_from(const Joint& j, double x, const std::vector<Interval>& start,
                                  double psi_start, int direction, const ExtentOptions& opt) {
  ExtentResult res;
  res.psi = psi_start;
  if (start.empty()) return res;
  const double tol = opt.slice.tol;
  std::vector<Interval> tracked = start, trial, accepted;
  for (const Interval& s : tracked) {
    res.y_lo = std::min(res.y_lo, s.lo);
    res.y_hi = std::max(res.y_hi, s.hi);
  }
  // Work in t = |psi| >= 0; psi = direction * t. Step control: a certified step doubles the
  // next one, a failed one halves it; a failure says only that this step could not be certified
  // (the interval may have moved, not ended), so it never bounds later steps. Near the end the
  // width falls roughly linearly, and a secant prediction of where it reaches zero lets the
  // steps land just short of it.
  double t = std::max(0.0, direction * psi_start), w = widest(tracked);
  double t_prev = -1.0, w_prev = 0.0;  // the accepted step before, for the secant
  double rate = 0.0;  // rough rate at which interval ends move: about 2 |a| per radian
  for (const Contact& c : j.contacts) rate = std::max(rate, 2.0 * norm(c.center));
  double h = std::clamp(opt.first_step > 0.0 ? opt.first_step : rate > 0.0 ? 0.5 * w / rate : 0.01, opt.psi_tol,
                        std::min(0.02, opt.max_step));
  const double arm = 0.5 * rate;  // the largest |a_i|
  bool prediction_held = false;
  // Certify a path from s (at t0) to n (at t1): a pure rotation where they overlap, else (or if
  // that fails) a straight move between their middles, else a slide with one contact's center on
  // a straight chord (a contact held in a zero-play channel). Sliding within an interval at fixed
  // psi is feasible by construction. The slide is tried only where the play is what defeated the
  // straight move: both intervals narrower than a few times its |a| dpsi^2 / 8 margin (a cost
  // gate: elsewhere the straight move fails on a wall, and so would the slide).
  auto certified = [&](const Interval& s, double t0, const Interval& n, double t1) {
    const Interval o = intersect(n, s);
    const double dpsi = t1 - t0, margin = arm * dpsi * dpsi / 8.0;
    const bool thin = s.width() <= 8.0 * margin + 4.0 * tol && n.width() <= 8.0 * margin + 4.0 * tol;
    return (!o.empty() && rotation_clear(j, x, 0.5 * (o.lo + o.hi), direction * t0, direction * t1, tol)) ||
           move_clear(j, x, mid(s), direction * t0, mid(n), direction * t1, tol) ||
           (thin && slide_clear(j, x, mid(s), direction * t0, mid(n), direction * t1, tol));
  };
  std::vector<std::pair<double, std::vector<Interval>>> steps;  // (t, tracked), with refine_y
  if (opt.refine_y) steps.push_back({t, tracked});

  while (true) {
    if (t >= opt.psi_limit) {
      res.reached_limit = true;
      break;
    }
    double step = h;
    bool predicted = false;
    if (t_prev >= 0.0 && w_prev > w) {
      // Land short of the predicted end: 90% of the way, 99% once a prediction has held.
      const double to_end = w * (t - t_prev) / (w_prev - w);
      const double reach = (prediction_held ? 0.99 : 0.9) * to_end;
      // A prediction closer than psi_tol is not followed: plain halving settles the end.
      if (reach < step && reach >= opt.psi_tol) {
        step = reach;
        predicted = true;
      }
    }
    const double target = std::min(t + step, opt.psi_limit);

    if (++res.trials > opt.max_trials) {
      res.converged = false;
      break;
    }
    feasible_link_y(j, x, direction * target, opt.slice, trial);
    accepted.clear();
    for (const Interval& n : trial) {
      for (const Interval& s : tracked) {
        if (certified(s, t, n, target)) {
          accepted.push_back(n);
          break;
        }
      }
    }
    if (accepted.empty()) {
      if (target - t <= opt.psi_tol) break;  // not even the smallest step: the component ends
      h = 0.5 * (target - t);
      prediction_held = false;
      continue;
    }
    prediction_held = predicted;
    t_prev = t;
    w_prev = w;
    t = target;
    w = widest(accepted);
    h = std::min(2.0 * (target - t_prev), opt.max_step);
    tracked.swap(accepted);
    for (const Interval& s : tracked) {
      res.y_lo = std::min(res.y_lo, s.lo);
      res.y_hi = std::max(res.y_hi, s.hi);
    }
    if (opt.refine_y) steps.push_back({t, tracked});
  }
  if (opt.refine_y && steps.size() >= 2 && std::isfinite(res.y_lo) && std::isfinite(res.y_hi)) {
    // The end of an interval at tm certified from the last step at or below tm (sign +1: the
    // highest hi, -1: minus the lowest lo); -inf where nothing is certified.
    auto value_at = [&](double tm, int sign) {
      std::size_t b = 0;
      while (b + 1 < steps.size() && steps[b + 1].first <= tm) ++b;
      ++res.trials;
      feasible_link_y(j, x, direction * tm, opt.slice, trial);
      double best = -kInf;
      for (const Interval& n : trial)
        for (const Interval& s : steps[b].second)
          if (certified(s, steps[b].first, n, tm)) {
            best = std::max(best, sign > 0 ? n.hi : -n.lo);
            break;
          }
      return best;
    };
    // Only an end that could decide the translation |y - y_d|: within half of the other's.
    const double yd = desired_y(j, x), up = res.y_hi - yd, down = yd - res.y_lo;
    for (int sign : {+1, -1}) {
      if ((sign > 0 ? up : down) < 0.5 * std::max(up, down)) continue;
      std::size_t k = 0;
      double at_k = -kInf;
      for (std::size_t i = 0; i < steps.size(); ++i)
        for (const Interval& s : steps[i].second)
          if ((sign > 0 ? s.hi : -s.lo) > at_k) { at_k = sign > 0 ? s.hi : -s.lo; k = i; }
      double a = steps[k > 0 ? k - 1 : 0].first, b = steps[std::min(k + 1, steps.size() - 1)].first, best = at_k;
      const double g = 0.5 * (std::sqrt(5.0) - 1.0);
      double c = b - g * (b - a), d = a + g * (b - a), fc = value_at(c, sign), fd = value_at(d, sign);
      // 24 golden steps: the bracket (two steps, at most 0.1 rad) to 5e-6 of itself.
      for (int it = 0; it < 24 && b - a > opt.psi_tol; ++it) {
        best = std::max({best, fc, fd});
        if (fc >= fd) { b = d; d = c; fd = fc; c = b - g * (b - a); fc = value_at(c, sign); }
        else { a = c; c = d; fc = fd; d = a + g * (b - a); fd = value_at(d, sign); }
      }
      best = std::max({best, fc, fd});
      if (sign > 0) res.y_hi = std::max(res.y_hi, best);
      else res.y_lo = std::min(res.y_lo, -best);
    }
  }
  res.psi = direction * t;
  res.last = tracked;
  return res;
}

}  // namespace vj
