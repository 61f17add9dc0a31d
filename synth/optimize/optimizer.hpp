// The optimizer behind synthesis, as one interface (after Ceres's Problem / Solver split and its
// Solver::Summary): a problem rates a design point by its objective and by how much it breaks
// the constraints, kept apart; an optimizer minimizes it in a box from a start, within a budget,
// seeded. How an algorithm folds constraints in (NLopt's: a penalty) stays inside its adapter and
// never reaches a result.
#pragma once
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace vj {

// What one design point is worth.
struct Trial {
  double value = std::numeric_limits<double>::infinity();  // the objective [the problem's unit]
  double violation = 0.0;  // how much it breaks the constraints; 0: it meets them all
  bool feasible() const { return violation == 0.0; }
};

// The order every optimizer here minimizes in: a feasible point beats an infeasible one; two
// feasible points by value; two infeasible ones by violation.
inline bool better(const Trial& a, const Trial& b) {
  if (a.feasible() != b.feasible()) return a.feasible();
  return a.feasible() ? a.value < b.value : a.violation < b.violation;
}

struct OptimizationProblem {
  std::vector<double> lower, upper;                        // the box
  std::function<Trial(const std::vector<double>&)> rate;   // must accept any point in the box
};

struct MinimizeOptions {
  int budget = 100;          // calls of `rate`, at most
  double xtol_rel = 1e-4;    // stop when a step moves every coordinate by less (relative)
  unsigned seed = 1;         // for algorithms that draw random points
};

enum class Termination {
  converged,          // the x tolerance (or an f tolerance) was met
  budget_used,        // every call of the budget was made
  stop_value,         // a target value was reached
  roundoff_limited,   // the algorithm could not improve further in floating point
  forced_stop,        // the problem asked to stop
  invalid_arguments,  // the box, start or options were refused
  out_of_memory,
  failure,            // anything else the library reports
};

// The words summary.json and the report use for a termination ("xtol reached", ...).
std::string termination_name(Termination t);

struct OptimizerSummary {
  Termination termination = Termination::failure;
  std::string message;           // the library's words when it failed, else ""
  std::vector<double> x;         // the best point rated, in the `better` order
  Trial best;
  int evaluations = 0;           // calls of `rate`
};

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual std::string name() const = 0;  // "dycors", "crs2", "sbplx", ...
  virtual OptimizerSummary minimize(const OptimizationProblem& problem, std::vector<double> start,
                                    const MinimizeOptions& options) const = 0;
};

// A search strategy by name, as the spec's optimizer.algorithm gives it: an optional global
// stage (given `global_share` of the budget) and a local stage from the global stage's best.
struct Strategy {
  std::string name;
  std::unique_ptr<Optimizer> global;  // null: local stage only
  std::unique_ptr<Optimizer> local;
  double global_share = 0.6;
};

// The registered strategy names, "auto" first: auto, dycors+sbplx, crs2+sbplx, isres+cobyla,
// direct+sbplx, sbplx, cobyla.
const std::vector<std::string>& strategy_names();
// The strategy `name` ("auto" is dycors+sbplx); nullptr-free: throws std::invalid_argument for a
// name not in strategy_names() (specs are validated against that list first).
Strategy make_strategy(const std::string& name);

}  // namespace vj
