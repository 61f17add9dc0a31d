#include "objectives/evaluate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "geometry/wall_piece.hpp"
#include "objectives/link_slice.hpp"
#include "objectives/rotation_extent.hpp"
#include "objectives/x_pruning.hpp"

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
  std::vector<Interval> up_last, down_last;  // the component at each side's end
};

// Where the warm evaluation's column at exactly x ended on side dir (+1: psi_plus, -1: psi_minus):
// a profile column, else one its peak refinement computed (the highest there), else null.
const ColumnEnd* warm_end(const Evaluation* warm, double x, int dir) {
  if (!warm) return nullptr;
  auto has = [dir](const ColumnEnd& e) { return !(dir > 0 ? e.up_last : e.down_last).empty(); };
  const std::vector<ColumnEnd>& ends = warm->column_ends;
  const auto it = std::lower_bound(ends.begin(), ends.end(), x, [](const ColumnEnd& e, double v) { return e.x < v; });
  if (it != ends.end() && it->x == x && has(*it)) return &*it;
  const ColumnEnd* best = nullptr;
  for (const ColumnEnd& e : warm->peak_ends)
    if (e.x == x && has(e) && (!best || (dir > 0 ? e.psi_plus > best->psi_plus : e.psi_minus < best->psi_minus))) best = &e;
  return best;
}

Column column(const Joint& j, double x, const ExtentOptions& eo, bool up, bool down, const Evaluation* warm = nullptr) {
  Column c;
  c.point.x = x;
  // From psi = 0, or from where a joint whose slices lie inside this one's ended (warm): its
  // certified path is one here too, so the continuation goes on from its end.
  auto warm_from = [&](bool asked, int dir) -> const ColumnEnd* {
    const ColumnEnd* e = asked ? warm_end(warm, x, dir) : nullptr;
    const double psi0 = e ? (dir > 0 ? e->psi_plus : e->psi_minus) : 0.0;
    return e && psi0 != 0.0 && std::fabs(psi0) < eo.psi_limit ? e : nullptr;
  };
  const ColumnEnd* const warm_up = warm_from(up, +1);
  const ColumnEnd* const warm_down = warm_from(down, -1);
  // The desired pose's slice, unless every side asked goes on warm: a warm end says the desired
  // pose was free in the warm joint's slice, so it is in this one's.
  std::vector<Interval> start;
  if ((up && !warm_up) || (down && !warm_down)) {
    start = desired_intervals(j, x, eo.slice);
    if (start.empty()) {
      c.point.desired_feasible = false;
      return c;
    }
  }
  const double yd = desired_y(j, x);
  double y_lo = kInf, y_hi = -kInf;
  auto absorb = [&](const ExtentResult& r) {
    y_lo = std::min(y_lo, r.y_lo);
    y_hi = std::max(y_hi, r.y_hi);
    c.trials += r.trials;
    c.converged = c.converged && r.converged;
  };
  auto extent = [&](int dir) {
    if (const ColumnEnd* e = dir > 0 ? warm_up : warm_down)
      return rotation_extent_from(j, x, dir > 0 ? e->up_last : e->down_last, dir > 0 ? e->psi_plus : e->psi_minus, dir, eo);
    return rotation_extent(j, x, start, dir, eo);
  };
  if (up) {
    ExtentResult r = extent(+1);
    c.point.psi_plus = r.psi;
    c.up_limit = r.reached_limit;
    absorb(r);
    c.up_last = std::move(r.last);
  }
  if (down) {
    ExtentResult r = extent(-1);
    c.point.psi_minus = r.psi;
    c.down_limit = r.reached_limit;
    absorb(r);
    c.down_last = std::move(r.last);
  }
  c.y_unbounded = std::isinf(y_lo) || std::isinf(y_hi);
  c.point.translation = c.y_unbounded ? kInf : std::max(y_hi - yd, yd - y_lo);
  return c;
}

double peak(const ProfilePoint& p) { return std::max(p.psi_plus, -p.psi_minus); }

// The x at which the warm evaluation refined its peak on side dir (+1: psi_plus, -1: psi_minus),
// to start this one's refinement from when its best sample on that side is at x, the x of the
// warm one's best sample there (the peak has not moved far); else none. All of them: the peak of
// a joint whose value grows with play may have moved by about the play, and the refinement then
// finds it among them (a jump at a wall's end, tests/test_play.cpp).
std::vector<double> replayed_peak(const Evaluation* warm, int dir, double x) {
  std::vector<double> out;
  if (!warm || warm->column_ends.empty()) return out;
  auto side = [dir](const ColumnEnd& e) { return dir > 0 ? e.psi_plus : -e.psi_minus; };
  const ColumnEnd* best = &warm->column_ends.front();
  for (const ColumnEnd& e : warm->column_ends)
    if (side(e) > side(*best)) best = &e;
  if (best->x != x) return out;
  for (const ColumnEnd& e : warm->peak_ends)
    if (!(dir > 0 ? e.up_last : e.down_last).empty()) out.push_back(e.x);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Where a feature of the profile can start: each contact's closest approach, along the desired
// path, to each wall vertex (every undesired motion comes from a corner: straight walls that a
// contact touches leave no play) and each arc's center and middle, and that point +- r.
std::vector<double> event_xs(const Joint& j, Interval window) {
  std::vector<double> xs{0.0};
  const Vec2 dir{1.0, std::tan(j.theta)};
  // An arc's features: its center (where a contact's path comes closest to the arc's circle, or
  // runs square to it) and its middle point, besides its ends (wall vertices).
  std::vector<Vec2> features;
  for (const Wall& w : j.walls) {
    features.insert(features.end(), w.points.begin(), w.points.end());
    if (!w.has_arcs()) continue;
    for (std::size_t e = 0; e < w.edge_count(); ++e) {
      const WallPiece p = w.piece(e);
      if (p.straight()) continue;
      const Arc arc = piece_arc(p);
      features.push_back(arc.center);
      features.push_back(arc.point_at(arc.start + 0.5 * arc.sweep));
    }
  }
  for (const Contact& c : j.contacts)
    for (Vec2 v : features) {
      const double x1 = std::min(v.x - c.center.x, 0.0);
      const double x2 = std::max(dot(v - c.center, dir) / dot(dir, dir), 0.0);
      for (double x : {x1, x2})
        for (double k : {-1.0, 0.0, 1.0}) xs.push_back(x + k * std::max(bounding_radius(c.shape), 1e-3 * joint_scale(j)));
    }
  std::vector<double> out;
  for (double x : xs)
    if (x > window.lo && x < window.hi) out.push_back(x);
  return out;
}

// From this many sample x (a detailed profile's corner events) the samples are pruned: below it
// the bounds would cost about what they save.
constexpr std::size_t kPruneFromSamples = 400;

// Step 5 refines the translation of this many of the largest columns (the pruning keeps them).
constexpr std::size_t kTranslationColumns = 4;

// A column's value as the pruning reads it.
ColumnValue column_value(const Column& c) {
  return {peak(c.point), c.point.translation, !(c.up_limit || c.down_limit || c.y_unbounded) && c.converged && c.point.desired_feasible};
}

// Step 1 for a detailed profile: the columns at the samples no bound skips (objectives/x_pruning.hpp),
// appended to cols; the bounds' columns are the joint's with every contact shrunk, on a copy of
// its walls with their own broad phase.
template <class Full>
std::vector<std::pair<double, double>> pruned_columns(const Joint& j, const std::vector<double>& xs, const ExtentOptions& eo,
                                                      const EvalOptions& opt, Evaluation& ev, std::vector<Column>& cols, Full& full) {
  Joint shrunk = j.wall_index && j.wall_index->built_from(j.walls) ? with_wall_index(j) : j;
  XPruning p;
  p.translation = opt.translation;
  p.translation_rank = kTranslationColumns;
  p.column = [&](std::size_t k) {
    cols.push_back(full(xs[k]));
    return column_value(cols.back());
  };
  p.bound = [&](double m, double h, bool refined) { return shrunk_column(j, shrunk, m, h, eo, refined, ev.work); };
  p.desired_shift = [&](double m, double h) {
    const double y = desired_y(j, m);  // y_d is continuous and nondecreasing
    return std::max(desired_y(j, m + h) - y, y - desired_y(j, m - h));
  };
  XPruningResult r = prune_samples(xs, p);
  ev.samples_skipped = r.skipped_samples;
  ev.sample_bounds = r.bounds;
  return std::move(r.skipped);
}

// Refines a peak of f that holds the best sample. The peak is usually a kink where two smooth
// branches cross, so each step intersects the lines of the two branches: the best sample lies on
// one of them, with its nearer neighbour, and the other branch is the two samples on the other
// side (both hypotheses are tried; a valid one puts the crossing between the best sample and the
// other branch). The search stops when the crossing is within f_tol of the best sample and the
// neighbours are close enough for the branches to be straight there (their slope times the
// bracket below 1000 f_tol), or when the neighbours are x_tol apart.
// Golden-section steps guard it.
template <class F>
std::pair<double, Column> refine_peak(F&& f, std::vector<std::pair<double, Column>> pts, double x_tol,
                                      double f_tol, long long& work, std::vector<std::pair<double, Column>>* visited = nullptr) {
  auto by_x = [](const auto& p, const auto& q) { return p.first < q.first; };
  double steep = 0.0;  // the larger branch slope of the last crossing [f per unit x]
  auto line_cross = [&](std::size_t a0, std::size_t a1, std::size_t b0, std::size_t b1, double& x, double& y) {
    const double xa0 = pts[a0].first, xa1 = pts[a1].first, xb0 = pts[b0].first, xb1 = pts[b1].first;
    const double sa = (f(pts[a1].second) - f(pts[a0].second)) / (xa1 - xa0);
    const double sb = (f(pts[b1].second) - f(pts[b0].second)) / (xb1 - xb0);
    if (!(sa > 0.0 && sb < 0.0)) return false;
    x = (f(pts[b0].second) - f(pts[a1].second) + sa * xa1 - sb * xb0) / (sa - sb);
    y = f(pts[a1].second) + sa * (x - xa1);
    steep = std::max(sa, -sb);
    return true;
  };
  for (int iter = 0; iter < 80; ++iter) {
    std::sort(pts.begin(), pts.end(), by_x);
    std::size_t b = 0;
    for (std::size_t k = 1; k < pts.size(); ++k)
      if (f(pts[k].second) > f(pts[b].second)) b = k;
    double x = 0.0;
    if (b == 0 || b + 1 == pts.size()) {
      // The best sample is at the bracket's end: the peak is there (monotone piece).
      if (pts.size() < 2 || std::fabs(pts[1].first - pts[0].first) <= x_tol) break;
      const std::size_t o = b == 0 ? 1 : pts.size() - 2;
      x = 0.5 * (pts[b].first + pts[o].first);
    } else {
      const double xl = pts[b - 1].first, xb = pts[b].first, xr = pts[b + 1].first, fb = f(pts[b].second);
      if (xr - xl <= x_tol) break;
      bool have = false;
      double xc, yc;
      // Best sample on the left branch: the crossing lies in (xb, xr).
      if (b + 2 < pts.size() && line_cross(b - 1, b, b + 1, b + 2, xc, yc) && xc > xb && xc < xr) {
        if (yc - fb < f_tol && (xr - xl) * steep < 1e3 * f_tol) break;
        x = xc;
        have = true;
      } else if (b >= 2 && line_cross(b - 2, b - 1, b, b + 1, xc, yc) && xc > xl && xc < xb) {
        if (yc - fb < f_tol && (xr - xl) * steep < 1e3 * f_tol) break;
        x = xc;
        have = true;
      }
      // Keep away from existing samples, else golden section in the larger side.
      const double gap = std::min(std::fabs(x - xb), std::min(std::fabs(x - xl), std::fabs(x - xr)));
      if (!have || gap < 0.01 * (xr - xl)) {
        const double g = 0.381966011250105;
        x = (xb - xl > xr - xb) ? xb - g * (xb - xl) : xb + g * (xr - xb);
        if (have && gap >= 0.25 * x_tol) x = xc;  // a crossing right beside the best is still worth one sample
      }
    }
    pts.push_back({x, f.column(x)});
    work += pts.back().second.trials;
  }
  std::size_t b = 0;
  for (std::size_t k = 1; k < pts.size(); ++k)
    if (f(pts[k].second) > f(pts[b].second)) b = k;
  const std::pair<double, Column> best = pts[b];
  if (visited) *visited = std::move(pts);
  return best;
}
}  // namespace

Evaluation evaluate_exact(const Joint& joint, const EvalOptions& opt) {
  // A detailed profile's slices see only the edges near the link (geometry/wall_index.hpp).
  if (const std::optional<Joint> k = joint_for_index(joint, opt.wall_index)) return evaluate_exact(*k, opt);
  const Joint& j = joint;
  const auto t0 = std::chrono::steady_clock::now();
  Evaluation ev;
  ev.method = "exact";
  ev.psi_limit = opt.psi_limit;
  ev.window = resolve_window(j, opt.window, &ev.window_source);
  const double scale = joint_scale(j);
  ExtentOptions eo;
  eo.psi_limit = opt.psi_limit;
  eo.slice.tol = opt.tol_rel * scale;
  // Steps of at most 0.02 rad where the translation is refined (step 5 ranks columns by their
  // sampled translation), 0.05 where it is not asked for (synthesis's search).
  eo.max_step = opt.refine_translation && opt.refine_peak ? 0.02 : 0.05;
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
    Column c = column(j, x, eo, true, true, opt.warm_start);
    ev.work += c.trials;
    return c;
  };
  // The gaps of samples a bound proved below the best column (detailed profiles); none skipped
  // otherwise. Sorted by x; their ends are columns.
  std::vector<std::pair<double, double>> skipped;
  if (opt.prune_samples && !ev.blocked && xs.size() >= kPruneFromSamples) {
    skipped = pruned_columns(j, xs, eo, opt, ev, cols, full);
  } else {
    for (double x : xs) cols.push_back(full(x));
  }
  std::sort(cols.begin(), cols.end(), [](const Column& a, const Column& b) { return a.point.x < b.point.x; });
  auto in_skipped_gap = [&](double a, double b) {
    const auto it = std::lower_bound(skipped.begin(), skipped.end(), std::pair{a, -kInf});
    return it != skipped.end() && it->first == a && it->second == b;
  };

  // 2. Densify: once wherever the profile is alive, then twice more beside the two highest
  // samples of each side (psi_plus and -psi_minus), where the peaks are.
  const double alive = 10.0 * eo.psi_tol + 10.0 * eo.slice.tol / scale;
  auto by_x = [](const Column& a, const Column& b) { return a.point.x < b.point.x; };
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<char> near_peak(cols.size(), pass == 0);
    if (pass > 0) {
      for (int dir : {+1, -1}) {
        std::vector<std::size_t> order(cols.size());
        for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
        auto side = [&](std::size_t k) { return dir > 0 ? cols[k].point.psi_plus : -cols[k].point.psi_minus; };
        std::partial_sort(order.begin(), order.begin() + std::min<std::size_t>(2, order.size()), order.end(),
                          [&](std::size_t a, std::size_t b) { return side(a) > side(b); });
        for (std::size_t i = 0; i < std::min<std::size_t>(2, order.size()); ++i) {
          near_peak[order[i]] = 1;
          if (order[i] > 0) near_peak[order[i] - 1] = 1;
        }
      }
    }
    std::vector<Column> added;
    for (std::size_t k = 0; k + 1 < cols.size(); ++k)
      if ((near_peak[k] || (pass > 0 && near_peak[k + 1] && k + 1 < cols.size())) &&
          (peak(cols[k].point) > alive || peak(cols[k + 1].point) > alive) && !in_skipped_gap(cols[k].point.x, cols[k + 1].point.x))
        added.push_back(full(0.5 * (cols[k].point.x + cols[k + 1].point.x)));
    if (added.empty()) break;
    cols.insert(cols.end(), added.begin(), added.end());
    std::sort(cols.begin(), cols.end(), by_x);
  }
  // The columns' ends, for a warm start (the play probe); moved: nothing below reads them.
  for (Column& c : cols) ev.column_ends.push_back({c.point.x, c.point.psi_plus, c.point.psi_minus, std::move(c.up_last), std::move(c.down_last)});
  for (const Column& c : cols) {
    ev.converged = ev.converged && c.converged;
    if (!ev.rotation_unbounded && (c.up_limit || c.down_limit)) ev.unbounded_x = c.point.x;
    ev.rotation_unbounded = ev.rotation_unbounded || c.up_limit || c.down_limit;
    ev.translation_unbounded = ev.translation_unbounded || c.y_unbounded;
  }

  // 3. Refine the highest peak of psi_plus and of -psi_minus, each on its own side; a side is
  // skipped when even its most optimistic peak (its best sample plus the steeper neighbouring
  // slope times the gap beside it) stays below the other side's best sample.
  std::vector<ProfilePoint> extra;
  if (!ev.rotation_unbounded && opt.refine_peak) {
    struct Side {
      const Joint& j; const ExtentOptions& eo; int dir;
      double operator()(const Column& c) const { return dir > 0 ? c.point.psi_plus : -c.point.psi_minus; }
      Column column(double x, const Evaluation* warm = nullptr) const { return vj::column(j, x, eo, dir > 0, dir < 0, warm); }
    };
    auto best_of = [&](const Side& side) {
      std::size_t b = 0;
      for (std::size_t k = 1; k < cols.size(); ++k)
        if (side(cols[k]) > side(cols[b])) b = k;
      return b;
    };
    auto optimistic = [&](const Side& side, std::size_t b) {
      double up = side(cols[b]);
      for (std::size_t n : {b - 1, b + 1}) {
        if (n >= cols.size()) continue;  // b - 1 wraps to a huge index at b = 0
        const std::size_t o = n < b ? (n >= 1 ? n - 1 : n) : std::min(n + 1, cols.size() - 1);
        const double gap = std::fabs(cols[n].point.x - cols[b].point.x);
        const double slope = o == n ? 0.0 : std::fabs(side(cols[n]) - side(cols[o])) / std::fabs(cols[n].point.x - cols[o].point.x);
        up = std::max(up, side(cols[b]) + 1.2 * slope * gap);  // straight branches: 1.0
      }
      return up;
    };
    const Side sides[2] = {{j, eo_fine, +1}, {j, eo_fine, -1}};
    const std::size_t bests[2] = {best_of(sides[0]), best_of(sides[1])};
    for (int s = 0; s < 2; ++s) {
      const Side& side = sides[s];
      const std::size_t b = bests[s];
      if (side(cols[b]) <= alive) continue;
      if (optimistic(side, b) < sides[1 - s](cols[bests[1 - s]])) continue;
      // The best sample and its neighbours again, to the fine tolerance; or, where the warm
      // evaluation's best sample is this one's, the x its refinement went to (its columns going on).
      std::vector<double> at = replayed_peak(opt.warm_start, side.dir, cols[b].point.x);
      if (at.empty())
        for (std::size_t k = (b >= 1 ? b - 1 : 0); k <= std::min(b + 1, cols.size() - 1); ++k) at.push_back(cols[k].point.x);
      std::vector<std::pair<double, Column>> pts;
      for (double x : at) {
        Column c = side.column(x, opt.warm_start);
        ev.work += c.trials;
        pts.push_back({x, c});
      }
      const auto best = refine_peak(side, pts, opt.x_tol_rel * scale, opt.psi_tol, ev.work, &pts);
      for (auto& q : pts)  // for a warm start; moved: best is a copy, and pts is not read again
        ev.peak_ends.push_back({q.first, q.second.point.psi_plus, q.second.point.psi_minus, std::move(q.second.up_last), std::move(q.second.down_last)});
      if (side(best.second) > side(cols[b])) {
        Column c = full(best.first);  // the other direction too, for the profile
        ProfilePoint point = c.point;
        (side.dir > 0 ? point.psi_plus : point.psi_minus) = side.dir > 0 ? best.second.point.psi_plus : best.second.point.psi_minus;
        extra.push_back(point);
        ev.peak_ends.push_back({c.point.x, c.point.psi_plus, c.point.psi_minus, std::move(c.up_last), std::move(c.down_last)});
      }
    }
  }
  // 4. Refine the largest translation the same way (it peaks where psi does not, so the x
  // samples alone can miss a narrow peak by several percent: P1P1 v3 at 60 deg read 8% low).
  if (!ev.translation_unbounded && opt.refine_peak && opt.translation) {
    struct Shift {
      const Joint& j; const ExtentOptions& eo;
      double operator()(const Column& c) const { return c.point.translation; }
      Column column(double x) const { return vj::column(j, x, eo, true, true); }
    };
    const Shift shift{j, eo};  // the profile's accuracy: psi itself is not what is refined here
    std::size_t b = 0;
    for (std::size_t k = 1; k < cols.size(); ++k)
      if (shift(cols[k]) > shift(cols[b])) b = k;
    if (shift(cols[b]) > 10.0 * eo.slice.tol) {
      std::vector<std::pair<double, Column>> pts;
      for (std::size_t k = (b >= 1 ? b - 1 : 0); k <= std::min(b + 1, cols.size() - 1); ++k) {
        Column c = shift.column(cols[k].point.x);
        ev.work += c.trials;
        pts.push_back({c.point.x, c});
      }
      // x to 1e-7 of the joint's size: the translation then to its slope times that.
      const auto best = refine_peak(shift, pts, std::max(opt.x_tol_rel, 1e-7) * scale, 1e-9 * scale, ev.work);
      if (shift(best.second) > shift(cols[b])) {
        // At a sampled x (the peak was a sample, only read more finely) the sample is replaced.
        auto same = std::find_if(cols.begin(), cols.end(), [&](const Column& c) { return std::fabs(c.point.x - best.first) < 1e-12 * scale; });
        auto again = std::find_if(extra.begin(), extra.end(), [&](const ProfilePoint& q) { return std::fabs(q.x - best.first) < 1e-12 * scale; });
        if (same != cols.end()) same->point = best.second.point;
        else if (again != extra.end()) again->translation = std::max(again->translation, best.second.point.translation);
        else extra.push_back(best.second.point);
      }
    }
  }
  ev.profile.reserve(cols.size() + extra.size());
  for (const Column& c : cols) ev.profile.push_back(c.point);
  ev.profile.insert(ev.profile.end(), extra.begin(), extra.end());
  std::sort(ev.profile.begin(), ev.profile.end(), [](const ProfilePoint& p, const ProfilePoint& q) { return p.x < q.x; });

  // 5. The translation between psi steps: the component's highest or lowest y may lie between
  // two certified steps, and steps are up to 0.05 rad long (P1P1 v3 at 45 deg read 0.020073 at
  // x = 0 for 0.021908; at 35 deg, r = 0.16, 0.029384 for 0.037527, and so another column
  // looked largest). Up to 4 columns, largest first, among those within half
  // of the largest, once more with the ends refined in psi (ExtentOptions::refine_y).
  if (!ev.translation_unbounded && opt.refine_peak && opt.refine_translation && opt.translation && !ev.profile.empty()) {
    ExtentOptions ey = eo;
    ey.refine_y = true;
    std::vector<std::size_t> order(ev.profile.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    const std::size_t top = std::min(kTranslationColumns, order.size());
    std::partial_sort(order.begin(), order.begin() + top, order.end(), [&](std::size_t a, std::size_t b) {
      return ev.profile[a].translation > ev.profile[b].translation;
    });
    const double largest = ev.profile[order[0]].translation;
    for (std::size_t i = 0; i < top; ++i) {
      ProfilePoint& p = ev.profile[order[i]];
      if (!p.desired_feasible || !(p.translation > 10.0 * eo.slice.tol) || p.translation < 0.5 * largest) continue;
      const Column c = column(j, p.x, ey, true, true);
      ev.work += c.trials;
      p.translation = std::max(p.translation, c.point.translation);
    }
  }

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

Pose slice_peak_pose(const Joint& j, const Evaluation& ev) { return pose_turned_at(j, ev.argmax_x, ev.argmax_psi * (1.0 - 1e-6)); }

Pose pose_turned_at(const Joint& j, double x, double psi) {
  Pose q{x, desired_y(j, x), psi};
  SliceOptions so;
  so.tol = touching_tolerance(j);
  std::vector<Interval> ys;
  feasible_link_y(j, q.x, q.psi, so, ys);
  const double yd = q.y;
  double gap = kInf;
  for (const Interval& s : ys) {
    if (!std::isfinite(s.lo) || !std::isfinite(s.hi)) continue;
    const double m = midpoint(s);
    if (std::fabs(m - yd) < gap) {
      gap = std::fabs(m - yd);
      q.y = m;
    }
  }
  return q;
}

}  // namespace vj
