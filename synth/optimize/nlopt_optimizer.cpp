#include "synth/optimize/nlopt_optimizer.hpp"

#include <exception>

#include <new>
#include <stdexcept>

#include <nlopt.hpp>

namespace vj {

namespace {

nlopt::algorithm to_nlopt(NloptAlgorithm a) {
  switch (a) {
    case NloptAlgorithm::crs2_lm: return nlopt::GN_CRS2_LM;
    case NloptAlgorithm::isres: return nlopt::GN_ISRES;
    case NloptAlgorithm::direct_l: return nlopt::GN_DIRECT_L;
    case NloptAlgorithm::sbplx: return nlopt::LN_SBPLX;
    case NloptAlgorithm::cobyla: return nlopt::LN_COBYLA;
  }
  return nlopt::LN_SBPLX;
}

Termination from_nlopt(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return Termination::converged;
    case nlopt::STOPVAL_REACHED: return Termination::stop_value;
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED: return Termination::converged;
    case nlopt::MAXEVAL_REACHED:
    case nlopt::MAXTIME_REACHED: return Termination::budget_used;
    default: return Termination::failure;
  }
}

struct Run {
  const OptimizationProblem& problem;
  OptimizerSummary& summary;
  std::exception_ptr error = nullptr;  // what the problem's rating threw, if it did
};

double penalized(const std::vector<double>& x, std::vector<double>&, void* data) {
  Run& run = *static_cast<Run*>(data);
  Trial t;
  try {
    t = run.problem.rate(x);
  } catch (...) {
    // NLopt's C++ wrapper would swallow it (an "nlopt failure"): kept, NLopt stopped, rethrown.
    run.error = std::current_exception();
    throw nlopt::forced_stop();
  }
  ++run.summary.evaluations;
  if (run.summary.x.empty() || better(t, run.summary.best)) {
    run.summary.best = t;
    run.summary.x = x;
  }
  return t.feasible() ? t.value : NloptOptimizer::kPenaltyBase + t.violation;
}

}  // namespace

std::string NloptOptimizer::name() const {
  switch (algorithm_) {
    case NloptAlgorithm::crs2_lm: return "crs2";
    case NloptAlgorithm::isres: return "isres";
    case NloptAlgorithm::direct_l: return "direct";
    case NloptAlgorithm::sbplx: return "sbplx";
    case NloptAlgorithm::cobyla: return "cobyla";
  }
  return "?";
}

OptimizerSummary NloptOptimizer::minimize(const OptimizationProblem& problem, std::vector<double> start,
                                          const MinimizeOptions& options) const {
  OptimizerSummary s;
  Run run{problem, s};
  try {
    nlopt::srand(options.seed);
    nlopt::opt o(to_nlopt(algorithm_), static_cast<unsigned>(start.size()));
    o.set_lower_bounds(problem.lower);
    o.set_upper_bounds(problem.upper);
    o.set_min_objective(penalized, &run);
    o.set_maxeval(options.budget);
    o.set_xtol_rel(options.xtol_rel);
    double f = 0.0;
    s.termination = from_nlopt(o.optimize(start, f));
  } catch (const nlopt::roundoff_limited& e) {
    s.termination = Termination::roundoff_limited;
    s.message = std::string("roundoff-limited: ") + e.what();
  } catch (const nlopt::forced_stop& e) {
    s.termination = Termination::forced_stop;
    s.message = std::string("forced stop: ") + e.what();
  } catch (const std::invalid_argument& e) {
    s.termination = Termination::invalid_arguments;
    s.message = std::string("invalid arguments: ") + e.what();
  } catch (const std::bad_alloc&) {
    s.termination = Termination::out_of_memory;
    s.message = "out of memory";
  } catch (const std::runtime_error& e) {
    s.termination = Termination::failure;
    s.message = std::string("NLopt failure: ") + e.what();
  }
  if (run.error) std::rethrow_exception(run.error);  // the problem's own exception, as it was thrown
  return s;
}

}  // namespace vj
