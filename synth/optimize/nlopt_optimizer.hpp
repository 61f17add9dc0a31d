// The NLopt adapter of the Optimizer interface: one NLopt algorithm, bound constrained. NLopt
// sees one number per point: the value of a feasible point, kPenaltyBase + violation for an
// infeasible one (above any value the problems here give: rotations are at most pi/4 rad), so
// it prefers every feasible point to every infeasible one. The penalty never leaves this file.
#pragma once
#include <string>

#include "synth/optimize/optimizer.hpp"

namespace vj {

enum class NloptAlgorithm { crs2_lm, isres, direct_l, sbplx, cobyla };

class NloptOptimizer : public Optimizer {
 public:
  explicit NloptOptimizer(NloptAlgorithm a) : algorithm_(a) {}
  std::string name() const override;
  OptimizerSummary minimize(const OptimizationProblem& problem, std::vector<double> start,
                            const MinimizeOptions& options) const override;

  static constexpr double kPenaltyBase = 10.0;

 private:
  NloptAlgorithm algorithm_;
};

}  // namespace vj
