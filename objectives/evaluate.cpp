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
  bool converged = true;  // every psi search ended by itself, not by its trial cap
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
    c.converged = c.converged && r.converged;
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

// Where a feature of the profile can start: each contact's closest approach, along the desired
// path, to each wall vertex (every undesired motion comes from a corner: straight walls that a
// contact touches leave no play), and that point +- r.
std::vector<double> event_xs(const Joint& j, Interval window) {
  std::vector<double> xs{0.0};
  const Vec2 dir{1.0, std::tan(j.theta)};
  for (const Contact& c : j.contacts)
    for (const Wall& w : j.walls)
      for (Vec2 v : w.points) {
        const double x1 = std::min(v.x - c.center.x, 0.0);
        const double x2 = std::max(dot(v - c.center, dir) / dot(dir, dir), 0.0);
        for (double x : {x1, x2})
          for (double k : {-1.0, 0.0, 1.0}) xs.push_back(x + k * std::max(c.radius, 1e-3 * joint_scale(j)));
      }
  std::vector<double> out;
  for (double x : xs)
    if (x > window.lo && x < window.hi) out.push_back(x);
  return out;
}

// Refines a peak of f over [lo, hi] that holds the best sample: the peak is usually a kink
// where two smooth branches cross, so each step intersects the lines through the two nearest
// samples on either side of the best one; golden-section steps guard it. Stops when the samples
// around the best are x_tol apart.
template <class F>
std::pair<double, Column> refine_peak(F&& f, std::vector<std::pair<double, Column>> pts, double x_tol, long long& work) {
  auto by_x = [](const auto& p, const auto& q) { return p.first < q.first; };
  for (int iter = 0; iter < 80; ++iter) {
    std::sort(pts.begin(), pts.end(), by_x);
    std::size_t b = 0;
    for (std::size_t k = 1; k < pts.size(); ++k)
      if (f(pts[k].second) > f(pts[b].second)) b = k;
    if (b == 0 || b + 1 == pts.size()) {
      // The best sample is at the bracket's end: the peak is there (monotone piece).
      if (pts.size() < 2 || std::fabs(pts[1].first - pts[0].first) <= x_tol) break;
      const std::size_t o = b == 0 ? 1 : pts.size() - 2;
      const double x = 0.5 * (pts[b].first + pts[o].first);
      pts.push_back({x, {}});
    } else {
      const double xl = pts[b - 1].first, xr = pts[b + 1].first;
      if (xr - xl <= x_tol) break;
      double x = -1.0;
      bool have = false;
      if (b >= 2 && b + 2 < pts.size()) {
        // Left branch through b-2, b-1 and right branch through b+1, b+2, both meeting near b.
        const double x0 = pts[b - 2].first, x1 = xl, x2 = xr, x3 = pts[b + 2].first;
        const double sl = (f(pts[b - 1].second) - f(pts[b - 2].second)) / (x1 - x0);
        const double sr = (f(pts[b + 2].second) - f(pts[b + 1].second)) / (x3 - x2);
        if (sl > 0.0 && sr < 0.0) {
          x = (f(pts[b + 1].second) - f(pts[b - 1].second) + sl * x1 - sr * x2) / (sl - sr);
          const double margin = 0.02 * (xr - xl);
          have = x > xl + margin && x < xr - margin && std::fabs(x - pts[b].first) > 0.25 * x_tol;
        }
      }
      if (!have) {  // golden section in the larger side
        const double g = 0.381966011250105;
        x = (pts[b].first - xl > xr - pts[b].first) ? pts[b].first - g * (pts[b].first - xl)
                                                    : pts[b].first + g * (xr - pts[b].first);
      }
      pts.push_back({x, {}});
    }
    pts.back().second = f.column(pts.back().first);
    work += pts.back().second.trials;
  }
  std::size_t b = 0;
  for (std::size_t k = 1; k < pts.size(); ++k)
    if (f(pts[k].second) > f(pts[b].second)) b = k;
  return pts[b];
}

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
  eo.slice.tol = opt.tol_rel * scale;
  // Profile columns need less accuracy than the peak: they only locate it.
  ExtentOptions eo_fine = eo;
  eo_fine.psi_tol = opt.psi_tol;
  eo.psi_tol = std::max(opt.psi_tol, opt.profile_psi_tol);

  ev.block = check_desired_path(j, ev.window, eo.slice.tol);
  ev.blocked = ev.block.blocked;

  // 1. Uniform samples and the corner events.
  std::vector<double> xs = event_xs(j, ev.window);
  for (int k = 0; k < opt.samples; ++k) xs.push_back(ev.window.lo + k * ev.window.width() / (opt.samples - 1));
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end(), [scale](double a, double b) { return b - a < 1e-12 * scale; }), xs.end());
  std::vector<Column> cols;
  auto full = [&](double x) {
    Column c = column(j, x, eo, true, true);
    ev.work += c.trials;
    return c;
  };
  for (double x : xs) cols.push_back(full(x));

  // 2. Densify where the profile is alive: bisect every gap with an active end, three times.
  const double alive = 10.0 * eo.psi_tol + 10.0 * eo.slice.tol / scale;
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<Column> added;
    for (std::size_t k = 0; k + 1 < cols.size(); ++k)
      if (peak(cols[k].point) > alive || peak(cols[k + 1].point) > alive)
        added.push_back(full(0.5 * (cols[k].point.x + cols[k + 1].point.x)));
    if (added.empty()) break;
    cols.insert(cols.end(), added.begin(), added.end());
    std::sort(cols.begin(), cols.end(), [](const Column& a, const Column& b) { return a.point.x < b.point.x; });
  }
  for (const Column& c : cols) {
    ev.converged = ev.converged && c.converged;
    ev.rotation_unbounded = ev.rotation_unbounded || c.up_limit || c.down_limit;
    ev.translation_unbounded = ev.translation_unbounded || c.y_unbounded;
  }

  // 3. Refine the highest peak of psi_plus and of -psi_minus, each on its own side.
  std::vector<ProfilePoint> extra;
  if (!ev.rotation_unbounded) {
    for (int dir : {+1, -1}) {
      struct Side {
        const Joint& j; const ExtentOptions& eo; int dir;
        double operator()(const Column& c) const { return dir > 0 ? c.point.psi_plus : -c.point.psi_minus; }
        Column column(double x) const { return vj::column(j, x, eo, dir > 0, dir < 0); }
      } side{j, eo_fine, dir};
      std::size_t b = 0;
      for (std::size_t k = 1; k < cols.size(); ++k)
        if (side(cols[k]) > side(cols[b])) b = k;
      if (side(cols[b]) <= alive) continue;
      std::vector<std::pair<double, Column>> pts;
      for (std::size_t k = (b >= 2 ? b - 2 : 0); k <= std::min(b + 2, cols.size() - 1); ++k) {
        Column c = side.column(cols[k].point.x);  // again, to the fine tolerance
        ev.work += c.trials;
        pts.push_back({c.point.x, c});
      }
      const auto best = refine_peak(side, pts, opt.x_tol_rel * scale, ev.work);
      if (side(best.second) > side(cols[b])) {
        Column c = full(best.first);  // the other direction too, for the profile
        (dir > 0 ? c.point.psi_plus : c.point.psi_minus) = dir > 0 ? best.second.point.psi_plus : best.second.point.psi_minus;
        extra.push_back(c.point);
      }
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
