#include "synth/optimize/dycors_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "synth/optimize/rbf_surrogate.hpp"

namespace vj {

namespace {

using Point = std::vector<double>;  // in the unit cube

double distance2(const Point& a, const Point& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

// The surrogate's data. A feasible point: its value, capped at the median of the feasible
// values. An infeasible one: its value plus a penalty of kPenalty times the spread of the feasible
// values (their median less their least) per unit of violation, capped likewise; with no value, the
// median. With no feasible point yet, the violations, capped at their median.
//
// Why the penalty and not the median for every infeasible point: where the feasible set is in
// pieces and the best designs sit at their edges (P1P1 on specs/default.json, whose load cases are
// not carried between the pieces), the median hid the slope that runs on through the infeasible
// gap, and the chains stayed in the piece they started in. At 240 evaluations, seeds 1 to 10, the
// mean result went from 3.16 to 2.97 deg with kPenalty = 0.1 (0.25: 2.99, 0.5: 3.00, 1: 3.03), and
// on specs/push_only.json from 2.6971 to 2.6033 on the worst seed; P2P2, feasible throughout, is
// unchanged (docs/synthesis.md, "The seed table").
constexpr double kPenalty = 0.1;

std::vector<double> merits(const std::vector<Trial>& trials) {
  std::vector<double> feasible;
  for (const Trial& t : trials)
    if (t.feasible() && std::isfinite(t.value)) feasible.push_back(t.value);
  const bool any = !feasible.empty();
  if (!any)
    for (const Trial& t : trials) feasible.push_back(t.violation);
  const double least = *std::min_element(feasible.begin(), feasible.end());
  std::nth_element(feasible.begin(), feasible.begin() + feasible.size() / 2, feasible.end());
  const double cap = feasible[feasible.size() / 2];
  std::vector<double> m;
  for (const Trial& t : trials) {
    double v = t.violation;
    if (any) v = t.feasible() ? t.value : std::isfinite(t.value) ? t.value + kPenalty * (cap - least) * t.violation : cap;
    m.push_back(std::isfinite(v) ? std::min(v, cap) : cap);
  }
  return m;
}

}  // namespace

OptimizerSummary DycorsOptimizer::minimize(const OptimizationProblem& problem, std::vector<double> start,
                                           const MinimizeOptions& options) const {
  OptimizerSummary s;
  const std::size_t d = start.size();
  if (d == 0 || problem.lower.size() != d || problem.upper.size() != d) {
    s.termination = Termination::invalid_arguments;
    s.message = "dycors: the start and the box differ in size";
    return s;
  }
  for (std::size_t k = 0; k < d; ++k)
    if (!(problem.lower[k] <= problem.upper[k])) {
      s.termination = Termination::invalid_arguments;
      s.message = "dycors: a lower bound above its upper bound";
      return s;
    }
  std::mt19937 rng(options.seed);
  auto to_box = [&](const Point& u) {
    std::vector<double> x(d);
    for (std::size_t k = 0; k < d; ++k) x[k] = problem.lower[k] + u[k] * (problem.upper[k] - problem.lower[k]);
    return x;
  };
  std::vector<Point> points;
  std::vector<Trial> trials;
  // x: the point in the box (the start as given, else u mapped).
  auto rate_at = [&](const Point& u, const std::vector<double>& x) {
    const Trial t = problem.rate(x);
    ++s.evaluations;
    if (s.x.empty() || better(t, s.best)) {
      s.best = t;
      s.x = x;
    }
    points.push_back(u);
    trials.push_back(t);
    return t;
  };
  auto rate = [&](const Point& u) { return rate_at(u, to_box(u)); };
  auto budget_left = [&] { return s.evaluations < options.budget; };

  // The start, then a symmetric Latin hypercube of 2(d+1) points. The first point of each mirrored
  // pair takes the lower half in every coordinate (Ye's construction picks each coordinate's half at
  // random): a weaker spread, measured with and left as it is (docs/synthesis.md, "Limits").
  Point u0(d);
  for (std::size_t k = 0; k < d; ++k) {
    start[k] = std::clamp(start[k], problem.lower[k], problem.upper[k]);
    const double w = problem.upper[k] - problem.lower[k];
    u0[k] = w > 0.0 ? (start[k] - problem.lower[k]) / w : 0.0;
  }
  if (budget_left()) rate_at(u0, start);
  const int m = 2 * static_cast<int>(d + 1);
  {
    std::vector<std::vector<int>> perm(d);
    for (std::size_t k = 0; k < d; ++k) {
      perm[k].resize(static_cast<std::size_t>(m / 2));
      std::iota(perm[k].begin(), perm[k].end(), 0);
      std::shuffle(perm[k].begin(), perm[k].end(), rng);
    }
    for (int i = 0; i < m / 2 && budget_left(); ++i) {
      Point a(d), b(d);
      for (std::size_t k = 0; k < d; ++k) {
        const int j = perm[k][static_cast<std::size_t>(i)];
        a[k] = (j + 0.5) / m;
        b[k] = 1.0 - a[k];
      }
      rate(a);
      if (budget_left()) rate(b);
    }
  }
  const int n0 = s.evaluations;

  // The adaptive phase (Regis and Shoemaker 2013, section 3).
  const double sigma_max = 0.2, sigma_min = 0.2 * std::pow(0.5, 6);
  double sigma = sigma_max;
  int successes = 0, failures = 0;
  const int fail_limit = std::max(5, static_cast<int>(d));
  const double weights[] = {0.3, 0.5, 0.8, 0.95};
  const int candidates = static_cast<int>(std::min<std::size_t>(100 * d, 5000));
  const double too_close2 = 1e-6;  // squared: a candidate within 1e-3 of a rated point adds nothing
  const double p0 = std::min(1.0, 20.0 / static_cast<double>(d));
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  RbfSurrogate surrogate;
  int step = 0;
  while (budget_left()) {
    if (sigma < sigma_min) break;  // converged: the steps are below the smallest width
    if (!surrogate.fit(points, merits(trials))) break;
    std::size_t ib = 0;
    for (std::size_t i = 1; i < trials.size(); ++i)
      if (better(trials[i], trials[ib])) ib = i;
    const Point best = points[ib];
    const Trial best_trial = trials[ib];
    const int done = s.evaluations - n0;
    const double p = std::max(1.0 / static_cast<double>(d),
                              p0 * (1.0 - std::log(done + 1.0) / std::log(static_cast<double>(kHorizon))));
    std::vector<Point> cand;
    cand.reserve(static_cast<std::size_t>(candidates));
    for (int c = 0; c < candidates; ++c) {
      Point y = best;
      bool moved = false;
      for (std::size_t k = 0; k < d; ++k)
        if (uniform(rng) < p) {
          y[k] = std::clamp(y[k] + sigma * normal(rng), 0.0, 1.0);
          moved = true;
        }
      if (!moved) {
        const std::size_t k = static_cast<std::size_t>(rng() % d);
        y[k] = std::clamp(y[k] + sigma * normal(rng), 0.0, 1.0);
      }
      cand.push_back(std::move(y));
    }
    std::vector<double> sv(cand.size()), dv(cand.size());
    for (std::size_t c = 0; c < cand.size(); ++c) {
      sv[c] = surrogate(cand[c]);
      double dmin = std::numeric_limits<double>::infinity();
      for (const Point& q : points) dmin = std::min(dmin, distance2(cand[c], q));
      dv[c] = dmin;
    }
    const auto [smin, smax] = std::minmax_element(sv.begin(), sv.end());
    const auto [dmin, dmax] = std::minmax_element(dv.begin(), dv.end());
    const double w = weights[step++ % 4];
    std::size_t pick = cand.size();
    double pick_score = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < cand.size(); ++c) {
      if (dv[c] < too_close2) continue;
      const double vs = *smax > *smin ? (sv[c] - *smin) / (*smax - *smin) : 1.0;
      const double vd = *dmax > *dmin ? (*dmax - dv[c]) / (*dmax - *dmin) : 1.0;
      const double score = w * vs + (1.0 - w) * vd;
      if (score < pick_score) {
        pick_score = score;
        pick = c;
      }
    }
    if (pick == cand.size()) {  // every candidate repeats a rated point: narrow the steps
      sigma *= 0.5;
      continue;
    }
    const Trial t = rate(cand[pick]);
    const bool success = better(t, best_trial) &&
                         (!best_trial.feasible() || t.value < best_trial.value - 1e-3 * std::fabs(best_trial.value));
    if (success) {
      ++successes;
      failures = 0;
    } else {
      ++failures;
      successes = 0;
    }
    if (successes >= 3) {
      sigma = std::min(2.0 * sigma, sigma_max);
      successes = 0;
    }
    if (failures >= fail_limit) {
      sigma *= 0.5;
      failures = 0;
    }
  }
  s.termination = budget_left() ? Termination::converged : Termination::budget_used;
  return s;
}

}  // namespace vj
