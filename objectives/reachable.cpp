#include "objectives/reachable.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <sstream>
#include <vector>

#include "geometry/angles.hpp"
#include "objectives/evaluate.hpp"
#include "objectives/link_slice.hpp"
#include "objectives/reach_steps.hpp"

namespace vj {

std::string ReachOptions::invalid_reason() const {
  std::ostringstream os;
  if (!(psi_limit > 0.0 && psi_limit <= kPi)) os << "psi_limit: expected (0, pi], got " << psi_limit;
  else if (!(tol > 0.0 && tol < psi_limit)) os << "tol: expected (0, psi_limit), got " << tol;
  else if (!(tol_rel > 0.0 && tol_rel < 1e-3)) os << "tol_rel: expected (0, 1e-3), got " << tol_rel;
  else if (window && !(window->lo < window->hi)) os << "window: expected lo < hi";
  else if (max_work < 1000) os << "max_work: expected at least 1000, got " << max_work;
  return os.str();
}

namespace {

// A developer trace of the rounds, on stderr (VJ_TRACE_REACH set).
void trace_round(const reach::UpperTree& upper, const reach::UpperTree::Component& comp, const reach::Splits& sp, const ReachResult& res) {
  double hmin = kInf, hmax = 0, wmin = kInf, wmax = 0, fx0 = kInf, fx1 = -kInf, fp0 = kInf, fp1 = -kInf;
  for (const auto& [id, q] : comp.frontier) {
    const reach::Cell& c = upper.cell(id);
    hmin = std::min(hmin, c.p1 - c.p0); hmax = std::max(hmax, c.p1 - c.p0);
    wmin = std::min(wmin, c.x1 - c.x0); wmax = std::max(wmax, c.x1 - c.x0);
    fx0 = std::min(fx0, c.x0); fx1 = std::max(fx1, c.x1); fp0 = std::min(fp0, c.p0); fp1 = std::max(fp1, c.p1);
  }
  std::fprintf(stderr, "round %d lo %.6f hi %.6f/%.6f frontier %zu split %zu+%zu h [%.3g %.3g] w [%.3g %.3g] x [%.4f %.4f] p [%.4f %.4f] work %lld\n",
               res.rounds, res.rotation() / kDegToRad, res.up_hi / kDegToRad, -res.down_hi / kDegToRad, comp.frontier.size(),
               sp.frontier_cells.size(), sp.chain_cells.size(), hmin, hmax, wmin, wmax, fx0, fx1, fp0 / kDegToRad, fp1 / kDegToRad,
               upper.work());
}

}  // namespace

ReachResult reachable_rotation(const Joint& joint, const Evaluation& ev, const ReachOptions& opt) {
  if (const std::optional<Joint> k = joint_for_index(joint, opt.wall_index)) return reachable_rotation(*k, ev, opt);
  using namespace reach;  // the steps, objectives/reach_steps.hpp
  const Joint& j = joint;
  const auto t0 = std::chrono::steady_clock::now();
  ReachResult res;
  const Interval win = opt.window ? *opt.window : ev.window;
  res.window = win;
  const double limit = opt.psi_limit, tol = opt.tol;
  const double tol_len = opt.tol_rel * joint_scale(j);
  auto finish = [&]() -> ReachResult& {
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  };

  // A blocked desired path has no motion to bound: the link cannot travel it (issue 27, item 6).
  if (ev.blocked) {
    res.skipped = "the desired path is blocked";
    res.upper_available = false;
    res.up_hi = limit;
    res.down_hi = -limit;
    res.translation_hi = kInf;
    return finish();
  }
  if (seed_from_slice(j, ev, win, limit, res)) return finish();

  res.upper_available = true;
  for (const Contact& c : j.contacts) res.upper_available = res.upper_available && inscribed_radius(c.shape) > tol_len;
  const double lo0 = std::max(res.up_lo, -res.down_lo);
  const Resolution grid = resolution_for(j, win, limit, tol, lo0);
  LowerBound lower(j, win, limit, tol, tol_len, grid);

  if (!res.upper_available) {
    // No superset to bound with point contacts: the lower bound alone, one grid level.
    const int escape = lower.run_level(0, win, opt.max_work, res);
    res.levels = 1;
    if (escape >= 0) { res.escapes = true; res.witness = escape_witness(lower.grid(), escape); }
    else lower.lift(0, opt.each_side, res);
    res.up_hi = limit;
    res.down_hi = -limit;
    res.may_escape = !res.escapes;
    res.translation_hi = kInf;
    res.tight = res.escapes;
    res.nodes = lower.work();
    return finish();
  }

  UpperTree upper(j, win, limit, tol_len, grid.tree_nx, grid.tree_dp);
  WorkBudget budget{opt.max_work};
  CutWidening widening;
  int level = -1;
  while (true) {
    const Cut cut = widening.cut(res, opt.each_side, tol);
    const BoundRound round = bound_round(upper, cut, opt.each_side, tol, res);
    if (round.decided) break;
    if (res.rotation() >= opt.stop_above) {
      res.stopped_by = "stop_above: the proved rotation passed the caller's cut";
      break;
    }
    if (budget.spent(upper.work(), lower.work(), res.trials)) {
      res.stopped_by = "max_work: " + std::to_string(opt.max_work) + " cells, nodes and continuation trials";
      break;
    }
    if (budget.lower_turn(upper.work(), lower.work())) {
      // The next grid level, over the x-range of the upper bound's frontier (the whole window at
      // level 0) with a margin of four of the level's columns.
      double ux0 = kInf, ux1 = -kInf;
      for (const auto& [id, q] : round.comp.frontier) {
        ux0 = std::min(ux0, upper.cell(id).x0);
        ux1 = std::max(ux1, upper.cell(id).x1);
      }
      ++level;
      const double margin = 4.0 * std::ldexp(win.width() / grid.grid_nx, -level);
      const Interval box = level == 0 ? win : Interval{std::max(win.lo, ux0 - margin), std::min(win.hi, ux1 + margin)};
      const int escape = lower.run_level(level, box, budget.lower_budget(upper.work(), lower.work()), res);
      budget.lower_ran(upper.work());
      res.levels = level + 1;
      if (escape >= 0) {
        res.escapes = true;
        res.witness = escape_witness(lower.grid(), escape);
        res.up_hi = limit;
        res.down_hi = -limit;
        res.tight = true;
        break;
      }
      lower.lift(level, opt.each_side, res);
      continue;  // the cut moved: flood again
    }
    // Refine the frontier: the cells where the component first passes the cut. A frontier cell
    // whose centre holds a truly feasible pose in its interval cannot be emptied by splitting:
    // either the component truly rises there (the lower bound must catch up, or the cut widens)
    // or the flood reached it through a neck of coarser cells below the cut (a leak), whose chain
    // is cut then. Every frontier cell is tested so, however small: a cell finer than the
    // tolerance was once taken as feasible untested, and a leak through such a cell was never cut
    // (P1P1 near its best design on specs/default.json: [2.7937, 45] deg after 200,000 work at the
    // 1e-3 deg tolerance, where 1e-2 and 1e-4 gave tight brackets in 4 ms; issue 27). Splitting is
    // no part of the proof, only of its progress: the bound is certified whatever is split.
    const Splits sp = frontier_splits(j, upper, round.comp, cut, tol_len);
    res.trials += sp.trials;
    // P2P2 at 85 deg, ch1 2, ch2 1, r 0.05 stayed at [2.1844, 45] deg after 200,000 work until the
    // cut was widened (step 7).
    widening.after_round(sp.frontier_cells.empty());
    if (std::getenv("VJ_TRACE_REACH")) trace_round(upper, round.comp, sp, res);
    if (sp.chain_cells.empty() && sp.frontier_cells.empty()) {
      res.stopped_by = "resolution: the frontier cells are finer than the tolerance and their chains as fine";
      break;
    }
    split_cells(upper, sp, cut);
  }
  res.may_escape = !res.escapes && res.rotation_upper() >= limit;
  res.cells = upper.work();
  res.nodes = lower.work();
  return finish();
}

RotationMeasures combine_measures(const Joint& j, const Evaluation& ev, const ReachResult& rr) {
  RotationMeasures m;
  m.slice = ev.max_rotation;
  m.reachable = std::max(rr.rotation(), m.slice);
  m.reachable_pose = m.slice >= rr.rotation() ? slice_peak_pose(j, ev) : (rr.up_lo >= -rr.down_lo ? rr.up_pose : rr.down_pose);
  m.reachable_upper = std::max(rr.rotation_upper(), m.reachable);
  m.escapes = rr.escapes || ev.rotation_unbounded;
  m.may_escape = rr.may_escape && !m.escapes;  // undecided only: the work limit stopped the search first
  m.translation = std::max(rr.translation_lo, ev.max_translation);
  m.translation_upper = std::max(rr.translation_hi, m.translation);
  return m;
}

}  // namespace vj
