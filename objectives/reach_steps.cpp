#include "objectives/reach_steps.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/angles.hpp"
#include "objectives/evaluate.hpp"
#include "objectives/link_slice.hpp"

namespace vj::reach {

namespace {

// The smallest power of two n with total / n <= step (at least `floor`).
int dyadic_count(double total, double step, int floor, int cap) {
  int n = floor;
  while (n < cap && total / n > step) n *= 2;
  return n;
}

// A feasible pose at (x, psi) nearest y_ref, for showing where a bound is attained.
Pose pose_at(const Joint& j, double x, double psi, double y_ref, double tol) {
  std::vector<Interval> ys;
  feasible_link_y(j, x, psi, SliceOptions{tol}, ys);
  Pose q{x, y_ref, psi};
  double gap = kInf;
  for (const Interval& s : ys) {
    const double y = std::clamp(y_ref, s.lo, s.hi);
    if (std::fabs(y - y_ref) < gap) { gap = std::fabs(y - y_ref); q.y = std::isfinite(y) ? y : y_ref; }
  }
  return q;
}

ExtentOptions extent_options(double limit, double tol, double tol_len) {
  ExtentOptions eo;
  eo.psi_limit = limit;
  eo.psi_tol = std::min(1e-10, 0.01 * tol);
  eo.slice.tol = tol_len;
  return eo;
}

}  // namespace

bool seed_from_slice(const Joint& j, const Evaluation& ev, Interval win, double limit, ReachResult& res) {
  if (!(ev.window.lo == win.lo && ev.window.hi == win.hi)) return false;
  for (const ProfilePoint& pt : ev.profile) {
    if (pt.psi_plus > res.up_lo) { res.up_lo = pt.psi_plus; res.up_pose = {pt.x, desired_y(j, pt.x), pt.psi_plus}; }
    if (pt.psi_minus < res.down_lo) { res.down_lo = pt.psi_minus; res.down_pose = {pt.x, desired_y(j, pt.x), pt.psi_minus}; }
    if (std::isfinite(pt.translation)) res.translation_lo = std::max(res.translation_lo, pt.translation);
  }
  if (!ev.rotation_unbounded) return false;
  // The slice continuation itself reached the limit: proved.
  res.escapes = true;
  res.up_lo = std::max(res.up_lo, std::min(limit, ev.psi_limit));
  res.up_hi = limit;
  res.down_hi = -limit;
  res.tight = true;
  res.translation_hi = kInf;
  res.witness = {Pose{ev.unbounded_x, desired_y(j, ev.unbounded_x), 0.0}};
  return true;
}

Resolution resolution_for(const Joint& j, Interval win, double limit, double tol, double lo0) {
  double r_min = kInf;
  for (const Contact& c : j.contacts) r_min = std::min(r_min, inscribed_radius(c.shape));
  const double scale = joint_scale(j);
  const double feature = std::max(std::isfinite(r_min) ? r_min : scale, scale / 64.0);
  Resolution r;
  r.grid_nx = dyadic_count(win.width(), feature, 4, 1 << 14);
  r.grid_m = dyadic_count(limit, std::max(lo0 / 8.0, 0.05 * kDegToRad), 8, 1 << 14);
  r.tree_nx = dyadic_count(win.width(), 4.0 * scale, 1, 1 << 12);
  const double cut = lo0 + 0.5 * tol;
  r.tree_dp = cut / std::ceil(cut / std::max(0.5 * lo0, 0.25 * kDegToRad));
  return r;
}

LowerBound::LowerBound(const Joint& j, Interval win, double limit, double tol, double tol_len, const Resolution& r)
    : j_(j), win_(win), tol_(tol), tol_len_(tol_len), x_floor_(1e-7 * joint_scale(j)), grid_nx_(r.grid_nx),
      eo_(extent_options(limit, tol, tol_len)), grid_(j, win, limit, tol_len, r.grid_nx, r.grid_m) {}

int LowerBound::run_level(int level, Interval box, long long budget, ReachResult& res) {
  grid_.run(level, box, budget);
  absorb(res);
  return grid_.escape();
}

void LowerBound::absorb(ReachResult& res) {
  for (; absorbed_ < grid_.nodes().size(); ++absorbed_) {
    const Proved& p = grid_.nodes()[absorbed_];
    if (p.pose.psi > res.up_lo) { res.up_lo = p.pose.psi; res.up_pose = p.pose; }
    if (p.pose.psi < res.down_lo) { res.down_lo = p.pose.psi; res.down_pose = p.pose; }
    const double yd = desired_y(j_, p.pose.x);
    if (std::isfinite(p.s.lo) && std::isfinite(p.s.hi))
      res.translation_lo = std::max(res.translation_lo, std::max(p.s.hi - yd, yd - p.s.lo));
  }
}

void LowerBound::lift(int level, bool each_side, ReachResult& res) const {
  const double dx_level = std::ldexp(win_.width() / grid_nx_, -std::max(level, 0));
  const std::vector<Proved>& nodes = grid_.nodes();
  for (int dir : {+1, -1}) {
    // Only a side whose upper bound is still undecided is worth the climb.
    const double side_lo = each_side ? (dir > 0 ? res.up_lo : -res.down_lo) : res.rotation();
    if ((dir > 0 ? res.up_hi : -res.down_hi) <= side_lo + tol_ && res.rounds > 0) continue;
    std::vector<int> order;
    for (int k = 0; k < static_cast<int>(nodes.size()); ++k)
      if (dir * nodes[k].pose.psi > 0.0) order.push_back(k);
    if (order.empty()) continue;
    // The highest node (partial_sort's pick among equals, as the search has always made it).
    std::partial_sort(order.begin(), order.begin() + 1, order.end(),
                      [&](int a, int b) { return dir * nodes[a].pose.psi > dir * nodes[b].pose.psi; });
    const Proved p = nodes[order.front()];
    climb(res, dir, p.pose.x, {p.s}, p.pose.psi, dx_level);
  }
}

void LowerBound::record(ReachResult& res, int dir, double x, double psi, double y_ref) const {
  if (dir > 0 && psi > res.up_lo) { res.up_lo = psi; res.up_pose = pose_at(j_, x, psi, y_ref, tol_len_); }
  if (dir < 0 && psi < res.down_lo) { res.down_lo = psi; res.down_pose = pose_at(j_, x, psi, y_ref, tol_len_); }
}

// The climb lifts a proved node by the certified continuation at its x, then climbs along x: from
// the component's intervals a little below the top (tol), a straight move at that fixed psi to a
// neighbouring x (pose_move_clear: no rotation, so no margin), and the continuation up from
// there; a step that gains is kept and doubled, one that does not is halved. Every pose it reaches
// is joined to a proved node by certified moves.
void LowerBound::climb(ReachResult& res, int dir, double x, std::vector<Interval> seed, double seed_psi, double step) const {
  ExtentResult top = rotation_extent_from(j_, x, seed, seed_psi, dir, eo_);
  res.trials += top.trials;
  if (top.reached_limit) return;
  double psi_top = top.psi;
  record(res, dir, x, psi_top, midpoint(seed.front()));
  std::vector<Interval> ys;
  for (int it = 0; it < 100 && step > x_floor_; ++it) {
    const double below = dir * std::max(dir * seed_psi, dir * psi_top - tol_);
    ExtentOptions stop = eo_;
    stop.psi_limit = std::fabs(below);
    const ExtentResult at = rotation_extent_from(j_, x, seed, seed_psi, dir, stop);
    res.trials += at.trials;
    if (!at.reached_limit) return;  // cannot happen: the continuation passed there before
    bool gained = false;
    for (double sgn : {+1.0, -1.0}) {
      const double x2 = x + sgn * step;
      if (x2 < win_.lo || x2 > win_.hi) continue;
      feasible_link_y(j_, x2, below, eo_.slice, ys);
      ++res.trials;
      for (const Interval& n : ys) {
        if (!std::isfinite(n.lo) || !std::isfinite(n.hi)) continue;
        const bool joined = std::any_of(at.last.begin(), at.last.end(), [&](const Interval& s) {
          return std::isfinite(midpoint(s)) &&
                 pose_move_clear(j_, Pose{x, midpoint(s), below}, Pose{x2, midpoint(n), below}, tol_len_);
        });
        if (!joined) continue;
        const ExtentResult up = rotation_extent_from(j_, x2, {n}, below, dir, eo_);
        res.trials += up.trials;
        if (up.reached_limit) return;
        if (dir * up.psi > dir * psi_top + 1e-3 * tol_) {
          x = x2;
          seed = {n};
          seed_psi = below;
          psi_top = up.psi;
          record(res, dir, x, psi_top, midpoint(n));
          gained = true;
          break;
        }
      }
      if (gained) break;
    }
    step *= gained ? 2.0 : 0.5;  // a line search: grow while it gains
  }
}

std::vector<int> escape_chain(const LowerGrid& grid, int id) {
  std::vector<int> chain;
  for (int k = id; k >= 0; k = grid.nodes()[k].parent) chain.push_back(k);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

std::vector<Pose> escape_witness(const LowerGrid& grid, int id) {
  std::vector<Pose> path;
  for (int k : escape_chain(grid, id)) path.push_back(grid.nodes()[k].pose);
  return path;
}

BoundRound bound_round(UpperTree& upper, Cut cut, bool each_side, double tol, ReachResult& res) {
  BoundRound out;
  out.comp = upper.flood(cut.up, cut.down);
  ++res.rounds;
  res.up_hi = std::max(out.comp.hi_up, res.up_lo);
  res.down_hi = std::min(out.comp.hi_down, res.down_lo);
  res.translation_hi = std::max(out.comp.translation, res.translation_lo);
  out.decided = each_side ? res.up_hi - res.up_lo <= tol && res.down_lo - res.down_hi <= tol
                          : res.rotation_upper() - res.rotation() <= tol;
  if (out.decided) {
    res.tight = true;
    for (const auto& [id, q] : out.comp.reached) {
      const Cell& c = upper.cell(id);
      res.component.push_back({{c.x0, c.x1}, upper.y_over(id, q), {c.p0, c.p1}});
    }
  }
  return out;
}

Splits frontier_splits(const Joint& j, UpperTree& upper, const UpperTree::Component& comp, Cut cut, double tol_len) {
  Splits out;
  std::vector<Interval> exact;
  int chains = 0;
  for (const auto& [id, q] : comp.frontier) {
    const Cell& c = upper.cell(id);
    const double h = c.p1 - c.p0, w = c.x1 - c.x0;
    // The middle of the part of the cell past the cut: a cell straddling it may hold feasible
    // poses below it, which say nothing.
    const double p_test = c.p1 > cut.up ? 0.5 * (std::max(c.p0, cut.up) + c.p1) : 0.5 * (c.p0 + std::min(c.p1, -cut.down));
    feasible_link_y(j, 0.5 * (c.x0 + c.x1), p_test, SliceOptions{tol_len}, exact);
    ++out.trials;
    const Interval sup = upper.y_at(id, q, 0.5 * (c.x0 + c.x1));
    const bool feasible = std::any_of(exact.begin(), exact.end(), [&](const Interval& e) { return !intersect(e, sup).empty(); });
    if (!feasible) { out.frontier_cells.push_back(id); continue; }
    if (chains >= 16) continue;
    ++chains;
    const std::vector<int> path = upper.chain(id, q);
    bool any = false;
    for (int k : path) {
      const Cell& a = upper.cell(k);
      if (k != id && (a.p1 - a.p0 >= 4.0 * h || a.x1 - a.x0 >= 4.0 * w)) { out.chain_cells.push_back(k); any = true; }
    }
    if (!any) out.chain_cells.insert(out.chain_cells.end(), path.begin(), path.end());
  }
  return out;
}

void split_cells(UpperTree& upper, const Splits& s, Cut cut) {
  std::vector<int> to_split = s.chain_cells;
  for (int id : s.frontier_cells) {
    upper.split(id);
    for (int k : {upper.cell(id).kid, upper.cell(id).kid + 1}) {
      const Cell& c = upper.cell(k);
      if (!c.ys.empty() && (c.p1 > cut.up || c.p0 < -cut.down)) to_split.push_back(k);
    }
  }
  std::sort(to_split.begin(), to_split.end());
  to_split.erase(std::unique(to_split.begin(), to_split.end()), to_split.end());
  for (int id : to_split) upper.split(id);
}

Cut CutWidening::cut(const ReachResult& res, bool each_side, double tol) const {
  const double lo_all = res.rotation();
  return Cut{(each_side ? res.up_lo : lo_all) + widen * tol, (each_side ? -res.down_lo : lo_all) + widen * tol};
}

void CutWidening::after_round(bool every_frontier_cell_feasible) {
  stuck = every_frontier_cell_feasible ? stuck + 1 : 0;
  if (stuck >= 4) {
    widen *= 2.0;
    stuck = 0;
  }
}

long long WorkBudget::lower_budget(long long upper, long long lower) const {
  return lower + std::max<long long>(upper, 2000) + 2 * (upper - upper_at_last_level);
}

}  // namespace vj::reach
