// DYCORS (Regis and Shoemaker, "Combining radial basis function surrogates and dynamic coordinate
// search in high-dimensional expensive black-box optimization", Engineering Optimization 45(5),
// 2013): a global search for objectives that cost milliseconds a point and have no gradient.
//
// It rates a symmetric Latin hypercube (2(d+1) points, the start first), then, one point at a
// time: fits a cubic RBF surrogate (rbf_surrogate.hpp) to every point rated; draws candidates by
// perturbing the best point, each coordinate with a probability that falls as the search goes on,
// by a normal step of width sigma, clipped to the box (so a coordinate can land on its bound, where
// synthesis's optima often sit); rates the candidate with the best weighted score of surrogate value
// and distance from the points rated (the weights cycle 0.3, 0.5, 0.8, 0.95); doubles sigma after
// 3 successes in a row and halves it after max(5, d) failures. A point's merit for the surrogate is
// its value if feasible; infeasible points and values above the median are capped at the median of
// the feasible values (so a blocked design's 45 deg does not flatten the surrogate).
//
// The trajectory does not depend on the budget (the probability's schedule has a fixed horizon),
// so a run is the first part of any longer run with the same seed.
#pragma once
#include <string>

#include "synth/optimize/optimizer.hpp"

namespace vj {

class DycorsOptimizer : public Optimizer {
 public:
  std::string name() const override { return "dycors"; }
  OptimizerSummary minimize(const OptimizationProblem& problem, std::vector<double> start,
                            const MinimizeOptions& options) const override;

  // The evaluations over which the perturbation probability falls to its floor, 1/d.
  static constexpr int kHorizon = 120;
};

}  // namespace vj
