#include "objectives/evaluate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "objectives/rotation_extent.hpp"

namespace vj {

std::string EvalOptions::invalid_reason() const {
  std::ostringstream os;
  if (!(tol_rel > 0.0 && tol_rel < 1e-3)) os << "tol_rel: expected a number in (0, 1e-3), got " << tol_rel;
  else if (!(psi_limit > 0.0 && psi_limit <= 3.14159265358979)) os << "psi_limit: expected (0, pi], got " << psi_limit;
  else if (!(psi_tol > 0.0 && psi_tol < 1e-3)) os << "psi_tol: expected (0, 1e-3), got " << psi_tol;
  else if (samples < 2) os << "samples: expected at least 2, got " << samples;
  else if (!(x_tol_rel > 0.0)) os << "x_tol_rel: expected > 0, got " << x_tol_rel;
  else if (window && !(window->lo < window->hi)) os << "window: expected lo < hi, got [" << window->lo << ", " << window->hi << "]";
  return os.str();
}

Interval resolve_window(const Joint& j, const std::optional<Interval>& override_window,
                        std::string* source) {
  if (override_window) { if (source) *source = "option"; return *override_window; }
  if (j.window) { if (source) *source = "file"; return *j.window; }
  if (source) *source = "default";
  return default_window(j);
}

namespace {

// One column of the profile, computed in the requested directions.
struct Column {
  ProfilePoint point;
  bool up_limit = false, down_limit = false, y_unbounded = false;
  int trials = 0;
};

Column column(const Joint& j, double x, const ExtentOptions& eo, bool up, bool down) {
  Column c;
  c.point.x = x;
  const std::vector<Interval> start = desired_intervals(j, x, eo.slice);
  if (start.empty()) {
    c.point.desired_feasible = false;
    return c;
  }
  const double yd = desired_y(j, x);
  double y_lo = kInf, y_hi = -kInf;
  auto absorb = [&](const ExtentResult& r) {
    y_lo = std::min(y_lo, r.y_lo);
    y_hi = std::max(y_hi, r.y_hi);
    c.trials += r.trials;
  };
  if (up) {
    const ExtentResult r = rotation_extent(j, x, start, +1, eo);
    c.point.psi_plus = r.psi;
    c.up_limit = r.reached_limit;
    absorb(r);
  }
  if (down) {
    const ExtentResult r = rotation_extent(j, x, start, -1, eo);
    c.point.psi_minus = r.psi;
    c.down_limit = r.reached_limit;
    absorb(r);
  }
  c.y_unbounded = std::isinf(y_lo) || std::isinf(y_hi);
  c.point.translation = c.y_unbounded ? kInf : std::max(y_hi - yd, yd - y_lo);
  return c;
}

double peak(const ProfilePoint& p) { return std::max(p.psi_plus, -p.psi_minus); }

}  // namespace

Evaluation evaluate_exact(const Joint& j, const EvalOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Evaluation ev;
  ev.method = "exact";
  ev.psi_limit = opt.psi_limit;
  ev.window = resolve_window(j, opt.window, &ev.window_source);
  const double scale = joint_scale(j);
  ExtentOptions eo;
  eo.psi_limit = opt.psi_limit;
  eo.psi_tol = opt.psi_tol;
  eo.slice.tol = opt.tol_rel * scale;

  ev.block = check_desired_path(j, ev.window, eo.slice.tol);
  ev.blocked = ev.block.blocked;

  // Coarse profile.
  const int n = opt.samples;
  const double dx = ev.window.width() / (n - 1);
  std::vector<Column> cols;
  for (int k = 0; k < n; ++k) {
    cols.push_back(column(j, ev.window.lo + k * dx, eo, true, true));
    ev.work += cols.back().trials;
  }
  auto note = [&ev](const Column& c) {
    ev.rotation_unbounded = ev.rotation_unbounded || c.up_limit || c.down_limit;
    ev.translation_unbounded = ev.translation_unbounded || c.y_unbounded;
  };
  for (const Column& c : cols) note(c);

  // Refine the rotation peak by golden-section search on the side (up or down) that holds it.
  int best = 0;
  for (int k = 1; k < n; ++k)
    if (peak(cols[k].point) > peak(cols[best].point)) best = k;
  std::vector<ProfilePoint> extra;
  auto refine = [&](int k, auto&& value, bool up, bool down) {
    double a = ev.window.lo + std::max(k - 1, 0) * dx, b = ev.window.lo + std::min(k + 1, n - 1) * dx;
    const double g = 0.5 * (std::sqrt(5.0) - 1.0), x_tol = opt.x_tol_rel * scale;
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    Column c1 = column(j, x1, eo, up, down), c2 = column(j, x2, eo, up, down);
    Column best_c = cols[k];
    while (b - a > x_tol) {
      if (value(c1) >= value(c2)) { b = x2; x2 = x1; c2 = c1; x1 = b - g * (b - a); c1 = column(j, x1, eo, up, down); ev.work += c1.trials; }
      else { a = x1; x1 = x2; c1 = c2; x2 = a + g * (b - a); c2 = column(j, x2, eo, up, down); ev.work += c2.trials; }
      for (const Column* c : {&c1, &c2}) if (value(*c) > value(best_c)) best_c = *c;
    }
    return best_c;
  };
  const bool peak_up = cols[best].point.psi_plus >= -cols[best].point.psi_minus;
  if (peak(cols[best].point) > 0.0 && !cols[best].up_limit && !cols[best].down_limit) {
    auto value = [peak_up](const Column& c) { return peak_up ? c.point.psi_plus : -c.point.psi_minus; };
    Column r = refine(best, value, peak_up, !peak_up);
    if (value(r) > peak(cols[best].point)) {
      // Complete the refined column in the other direction for the profile.
      Column full = column(j, r.point.x, eo, true, true);
      ev.work += full.trials;
      extra.push_back(full.point);
      note(full);
    }
  }
  ev.profile.reserve(cols.size() + extra.size());
  for (const Column& c : cols) ev.profile.push_back(c.point);
  ev.profile.insert(ev.profile.end(), extra.begin(), extra.end());
  std::sort(ev.profile.begin(), ev.profile.end(), [](const ProfilePoint& p, const ProfilePoint& q) { return p.x < q.x; });

  for (const ProfilePoint& p : ev.profile) {
    if (peak(p) > ev.max_rotation) {
      ev.max_rotation = peak(p);
      ev.argmax_x = p.x;
      ev.argmax_psi = p.psi_plus >= -p.psi_minus ? p.psi_plus : p.psi_minus;
    }
    if (p.translation > ev.max_translation) {
      ev.max_translation = p.translation;
      ev.argmax_translation_x = p.x;
    }
  }
  ev.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return ev;
}

}  // namespace vj
