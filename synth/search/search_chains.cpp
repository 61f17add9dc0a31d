// Step 3 of synthesis, the search (synth/search/synthesis_steps.hpp): the problem as the
// optimizer sees it, one chain's schedule of rounds, and the chains side by side.
#include <algorithm>
#include <cmath>
#include <map>

#include "objectives/work_meter.hpp"
#include "synth/optimize/optimizer.hpp"
#include "synth/search/load_relative_radii.hpp"
#include "synth/search/start_thread.hpp"
#include "synth/search/synthesis_steps.hpp"

namespace vj::synthesis {

namespace {

// The synthesis problem of one family for a spec, as the optimizer sees it: the box of the search
// coordinates (the design vector, each radius relative to its load-derived minimum:
// load_relative_radii.hpp) and a rating that remembers the best design rated, across stages.
struct Search {
  const Spec& spec;
  const JointFamily& family;
  std::vector<DesignVariable> vars;
  LoadRelativeRadii radii;
  Evaluation sizing_profile;            // the nominal design's: the poses that hold the link
  std::vector<double> nominal_minima;   // per variable: a radius's minimum at the nominal design
  int evaluations = 0;
  Trial best;
  std::vector<double> best_u;           // the best search point
  std::vector<double> best_x;           // its design vector
  std::map<std::vector<double>, Trial> memo;  // search point -> its rating
  unsigned seed = 0;                    // the stages' seed: the chain's, then one more a round

  Search(const Spec& s, const JointFamily& f, std::vector<DesignVariable> v, unsigned seed0)
      : spec(s), family(f), vars(std::move(v)), radii(s, f, vars), seed(seed0) {}
  Search(const Search&) = delete;  // radii refers to vars

  // Sets the seed for one round and restores the chain's after it.
  struct Seed {
    Search& s;
    unsigned old;
    Seed(Search& search, unsigned seed) : s(search), old(search.seed) { s.seed = seed; }
    ~Seed() { s.seed = old; }
  };

  JointParams params(const std::vector<double>& x) const { return family.params(spec, vars, x); }

  OptimizationProblem problem() {
    OptimizationProblem pr;
    radii.box(pr.lower, pr.upper);
    pr.rate = [this](const std::vector<double>& u) { return rate(u); };
    return pr;
  }

  Trial rate(const std::vector<double>& u) {
    ++evaluations;
    // NLopt's simplex methods revisit points: the rating is a function of the search point, so a
    // revisit costs nothing (it is still counted: it is the optimizer's budget).
    if (const auto it = memo.find(u); it != memo.end()) return it->second;
    charge_work(kTrialWork);  // what a rating costs beyond its contact-edge tests (objectives/work_meter.hpp)
    const double beat = best.feasible() ? best.value : kInf;
    std::vector<double> x = radii.design(u, nominal_minima, sizing_profile);
    Assessment a = assess(spec, family, params(x), Depth::search, beat);
    if (radii.short_of_load(x, a.loads)) {
      // The design's own profile holds the link at other poses than the nominal's: placed again
      // with the loads there, it meets its minima (or is rated as it then stands).
      x = radii.design(u, radii.minima(a.loads), a.eval);
      a = assess(spec, family, params(x), Depth::search, beat);
    }
    memo[u] = a.trial;
    if (better(a.trial, best)) {
      best = a.trial;
      best_u = u;
      best_x = x;
    }
    return a.trial;
  }

  // One stage from search point x; its status and message are kept, x becomes the best so far.
  void stage(const Optimizer& o, std::vector<double>& x, int budget, Termination& termination, std::string& message) {
    MinimizeOptions mo;
    mo.budget = budget;
    mo.xtol_rel = spec.optimizer.tolerance;
    mo.seed = seed;
    const OptimizerSummary s = o.minimize(problem(), x, mo);
    termination = s.termination;
    if (!s.message.empty()) message += s.message + "; ";
    x = best_u;
  }
};

// Each coordinate of the best design so far at both ends of its range (2 per coordinate, fewer
// where it already sits at one). The best designs sit on faces of the box (ch1 at its largest, c1
// and c2 at their load minima, c3 at the spec's smallest radius, c4 at its largest), and a design
// with one radius at the wrong end is a basin the chain does not leave: with a third load case
// set, half the seeds kept c4 at its minimum, 0.03 deg worse. Seeds 1 to 10 of specs/default.json,
// push_only.json and that spec, P2P2, within 0.02 deg of the best found with 12,000 evaluations:
// 9, 8 and 4 of 10 without the probe (and 0.8 of a round global), 10, 10 and 9 with it and half a
// round each (docs/synthesis.md, "The seed table").
template <class Room>
void probe_faces(Search& pb, const Room& room) {
  const OptimizationProblem box = pb.problem();
  const std::vector<double> b = pb.best_u;
  for (std::size_t k = 0; k < b.size(); ++k)
    for (double end : {box.lower[k], box.upper[k]})
      if (room(1) > 0 && b[k] != end) {
        std::vector<double> v = b;
        v[k] = end;
        pb.rate(v);
      }
}

// Toward the edge of a constraint that steps: between the best design and the nearest rated one that
// is better in value but infeasible (in the unit box), `steps` bisections, keeping the feasible end.
// At 75 deg on specs/default.json the best P2P2 sits where c2, at the spec's largest radius, meets
// its load's need: the rotation falls on as ch2 grows, and one step further the design breaks the
// load check, a step the local stage approaches only to 0.05 to 0.2 mm. Seeds 1 to 10 within 0.02
// deg of the 12,000 reference: 5 with 6 bisections, 1 without (11 to 30: 7 and 4); the other specs
// of the seed table as they were, to a seed (docs/synthesis.md, "The seed table").
template <class Room>
void bisect_to_edge(Search& pb, const Room& room, int steps) {
  if (!pb.best.feasible()) return;
  const OptimizationProblem box = pb.problem();
  auto dist2 = [&](const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      const double w = box.upper[k] - box.lower[k];
      if (w > 0.0) d += (a[k] - b[k]) * (a[k] - b[k]) / (w * w);
    }
    return d;
  };
  const std::vector<double>* near = nullptr;
  double nd = kInf;
  for (const auto& [u, t] : pb.memo)
    if (!t.feasible() && t.value < pb.best.value && dist2(u, pb.best_u) < nd) {
      nd = dist2(u, pb.best_u);
      near = &u;
    }
  if (!near) return;
  std::vector<double> a = pb.best_u, b = *near;
  for (int i = 0; i < steps && room(1) > 0; ++i) {
    std::vector<double> m(a.size());
    for (std::size_t k = 0; k < a.size(); ++k) m[k] = 0.5 * (a[k] + b[k]);
    (pb.rate(m).feasible() ? a : b) = m;
  }
}

// The chains of the search: their number (fixed, so a result does not depend on the machine) and
// how far apart their seeds are (a chain's rounds take its seed, then one more a round).
constexpr int kChains = 2;
// A round's last evaluations: the bisections toward a constraint's edge (bisect_to_edge).
constexpr int kEdgeSteps = 6;
constexpr unsigned kChainSeedStep = 1000;

// One chain: the schedule of rounds from the nominal design with its own seed, within `budget`.
// The schedule does not depend on the budget: rounds of kRound evaluations, the budget cutting the
// sequence where it runs out. A run is then the first part of any longer run with the same seed
// (the optimizers' trajectories do not depend on their budget), so a larger budget can only find a
// better design (issue 10, item 5; Synthesis.ALargerBudgetIsNeverWorse). Each round is a global
// stage with the round's seed (the chain's, then one more a round), the faces' probe, a local
// stage from the best so far and the bisections toward a constraint's edge; each later round is twice as long as the one before (a global stage
// needs room to explore: rounds of a fixed 119 stalled at 1.3255 deg from 500 evaluations on,
// measured before the load-relative radii).
Chain run_chain(const Spec& spec, const JointFamily& family, const Start& start, unsigned seed, int budget) {
  Chain c;
  Search pb(spec, family, start.vars, seed);
  pb.sizing_profile = start.nominal.eval;
  pb.nominal_minima = pb.radii.minima(start.nominal.loads);
  pb.best = start.nominal.trial;
  pb.best_x = start.x;
  pb.best_u = pb.radii.search(start.x, pb.nominal_minima);
  const Strategy strategy = make_strategy(spec.optimizer.algorithm);
  constexpr int kRound = 119;
  auto room = [&](int size) { return std::min(size, budget - pb.evaluations); };
  auto say = [&](const std::string& line) { c.lines.push_back(line); };
  for (int round = 1, size = kRound; room(1) > 0; ++round, size = std::min(2 * size, 1 << 24)) {
    const int before = pb.evaluations;
    Search::Seed next{pb, seed + static_cast<unsigned>(round - 1)};
    const int global = strategy.global ? std::max(5, static_cast<int>(strategy.global_share * size)) : 0;
    std::vector<double> u = pb.best_u;
    if (strategy.global) {
      pb.stage(*strategy.global, u, room(global), c.termination, c.message);
      c.searched = true;
      if (round == 1)
        say("global stage (" + strategy.global->name() + "): best " + objective_words(pb.best) + " after " +
            std::to_string(pb.evaluations) + " evaluations");
    }
    probe_faces(pb, room);
    u = pb.best_u;
    // The local stage gets the rest of the round (the global stage may stop early, converged).
    if (const int local = room(std::max(5, before + size - pb.evaluations - kEdgeSteps)); local > 0) {
      pb.stage(*strategy.local, u, local, c.termination, c.message);
      c.searched = true;
    }
    bisect_to_edge(pb, room, kEdgeSteps);
    say((round == 1 ? std::string("local stage") : "round " + std::to_string(round)) + ": best " +
        objective_words(pb.best) + " after " + std::to_string(pb.evaluations) + " evaluations");
    if (pb.evaluations == before) break;  // nothing left to try
  }
  c.best = pb.best;
  c.best_x = pb.best_x;  // never worse than the nominal: it was the first rated
  c.evaluations = pb.evaluations;
  return c;
}

}  // namespace

// Step 3. See synthesis_steps.hpp.
Chain search_chains(const Spec& spec, const JointFamily& family, const Start& start, int& evaluations, const Say& say) {
  Chain best;
  best.best = start.nominal.trial;
  best.best_x = start.x;
  if (start.vars.empty()) return best;
  const int rest = std::max(10, spec.optimizer.max_evaluations) - 1;
  auto chain = [&](int k) {
    const int share = rest / kChains + (k >= kChains - rest % kChains ? 1 : 0);  // the last ones get the remainder
    return run_chain(spec, family, start, spec.optimizer.seed + static_cast<unsigned>(k) * kChainSeedStep, share);
  };
  std::vector<std::future<Chain>> others;
  for (int k = 1; k < kChains; ++k) others.push_back(start_thread([&chain, k] { return chain(k); }));
  std::vector<Chain> chains{chain(0)};
  for (auto& f : others) chains.push_back(f.get());
  std::size_t winner = 0;
  for (std::size_t k = 1; k < chains.size(); ++k)
    if (better(chains[k].best, chains[winner].best)) winner = k;
  // The chains' lines after all end, chain by chain, so the output does not depend on timing.
  for (std::size_t k = 0; k < chains.size(); ++k) {
    for (const std::string& line : chains[k].lines) say("chain " + std::to_string(k + 1) + ": " + line);
    evaluations += chains[k].evaluations;
  }
  say("the better chain: " + std::to_string(winner + 1));
  return std::move(chains[winner]);
}

}  // namespace vj::synthesis
