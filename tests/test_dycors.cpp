// The surrogate optimizer (issue 10, item 5): the cubic RBF interpolant against what its form
// promises (it passes through its data; with the linear tail it reproduces any linear function
// exactly), and DYCORS's promises (it stays in its box, reaches a bound exactly, a run is the first
// part of any longer run with the same seed, it finds the minimum of smooth test functions).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "synth/optimize/dycors_optimizer.hpp"
#include "synth/optimize/rbf_surrogate.hpp"

using namespace vj;

namespace {

std::vector<std::vector<double>> random_points(int n, int d, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::vector<double>> p(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(d)));
  for (auto& x : p)
    for (double& v : x) v = u(rng);
  return p;
}

// A problem rating f, remembering every point rated.
struct Recorded {
  std::vector<std::vector<double>> points;
  OptimizationProblem problem(std::vector<double> lo, std::vector<double> hi, std::function<double(const std::vector<double>&)> f) {
    OptimizationProblem pr;
    pr.lower = std::move(lo);
    pr.upper = std::move(hi);
    pr.rate = [this, f](const std::vector<double>& x) {
      points.push_back(x);
      return Trial{f(x), 0.0};
    };
    return pr;
  }
};

}  // namespace

TEST(RbfSurrogate, PassesThroughItsData) {
  const auto p = random_points(20, 3, 1);
  std::vector<double> f;
  for (const auto& x : p) f.push_back(std::sin(3 * x[0]) + x[1] * x[2]);
  RbfSurrogate s;
  ASSERT_TRUE(s.fit(p, f));
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(s(p[i]), f[i], 1e-9) << i;
}

// The weights are orthogonal to the linear tail, so linear data give zero weights and the tail
// alone: the function is reproduced away from the data too.
TEST(RbfSurrogate, ReproducesALinearFunction) {
  const auto p = random_points(12, 4, 2);
  auto lin = [](const std::vector<double>& x) { return 0.5 - 2.0 * x[0] + 3.0 * x[1] + x[3]; };
  std::vector<double> f;
  for (const auto& x : p) f.push_back(lin(x));
  RbfSurrogate s;
  ASSERT_TRUE(s.fit(p, f));
  for (const auto& y : random_points(10, 4, 3)) EXPECT_NEAR(s(y), lin(y), 1e-9);
}

// Points on a hyperplane leave the linear tail undetermined: the fit says so.
TEST(RbfSurrogate, PointsOnAHyperplaneAreRefused) {
  auto p = random_points(8, 3, 4);
  for (auto& x : p) x[2] = 0.25;
  RbfSurrogate s;
  EXPECT_FALSE(s.fit(p, std::vector<double>(p.size(), 1.0)));
}

TEST(Dycors, StaysInTheBoxAndFindsASphereMinimum) {
  Recorded rec;
  const std::vector<double> c = {0.3, -1.2, 2.0, 0.7};
  auto sphere = [&c](const std::vector<double>& x) {
    double s = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) s += (x[k] - c[k]) * (x[k] - c[k]);
    return s;
  };
  const std::vector<double> lo = {-1, -2, 0, 0}, hi = {1, 0, 3, 1};
  MinimizeOptions mo;
  mo.budget = 100;
  mo.seed = 7;
  const OptimizerSummary s = DycorsOptimizer().minimize(rec.problem(lo, hi, sphere), {0.9, -0.1, 0.1, 0.9}, mo);
  EXPECT_LE(s.evaluations, 100);
  EXPECT_EQ(static_cast<int>(rec.points.size()), s.evaluations);
  for (const auto& x : rec.points)
    for (std::size_t k = 0; k < x.size(); ++k) {
      EXPECT_GE(x[k], lo[k]);
      EXPECT_LE(x[k], hi[k]);
    }
  // The start is the first point rated.
  EXPECT_EQ(rec.points.front(), (std::vector<double>{0.9, -0.1, 0.1, 0.9}));
  // The box's diagonal is about 3.6; 100 points at random come within about 0.5 of c.
  EXPECT_LT(s.best.value, 1e-3) << s.best.value;
}

// A linear objective's minimum is a vertex of the box; steps are clipped to the box, so the
// search lands on it exactly.
TEST(Dycors, ReachesAVertexExactly) {
  Recorded rec;
  auto f = [](const std::vector<double>& x) { return x[0] - 2.0 * x[1] + 0.5 * x[2]; };
  MinimizeOptions mo;
  mo.budget = 80;
  mo.seed = 3;
  const OptimizerSummary s = DycorsOptimizer().minimize(rec.problem({0, 0, 0}, {1, 1, 1}, f), {0.5, 0.5, 0.5}, mo);
  EXPECT_EQ(s.x, (std::vector<double>{0.0, 1.0, 0.0}));
  EXPECT_EQ(s.best.value, -2.0);
}

// The trajectory does not depend on the budget: a run of 30 rates the first 30 points of a run of
// 70 with the same seed; another seed rates other points.
TEST(Dycors, ARunIsThePrefixOfALongerOne) {
  auto rosen = [](const std::vector<double>& x) {
    return 100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2) + x[2] * x[2];
  };
  Recorded a, b, c;
  MinimizeOptions mo;
  mo.seed = 11;
  mo.budget = 30;
  DycorsOptimizer().minimize(a.problem({-2, -2, -1}, {2, 2, 1}, rosen), {0, 0, 0.5}, mo);
  mo.budget = 70;
  DycorsOptimizer().minimize(b.problem({-2, -2, -1}, {2, 2, 1}, rosen), {0, 0, 0.5}, mo);
  mo.seed = 12;
  DycorsOptimizer().minimize(c.problem({-2, -2, -1}, {2, 2, 1}, rosen), {0, 0, 0.5}, mo);
  ASSERT_EQ(a.points.size(), 30u);
  ASSERT_GE(b.points.size(), 30u);
  for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i], b.points[i]) << i;
  EXPECT_NE(a.points[1], c.points[1]);
}

// Infeasible points never win over a feasible one, and the surrogate still steers by the feasible
// values: minimize x0 + x1 where x0 + x1 < 0.5 is infeasible; the best is on the line x0 + x1 = 0.5.
TEST(Dycors, AnInfeasibleRegionIsAvoided) {
  OptimizationProblem pr;
  pr.lower = {0, 0};
  pr.upper = {1, 1};
  pr.rate = [](const std::vector<double>& x) {
    const double s = x[0] + x[1];
    return s < 0.5 ? Trial{s, 0.5 - s} : Trial{s, 0.0};
  };
  MinimizeOptions mo;
  mo.budget = 60;
  mo.seed = 5;
  const OptimizerSummary s = DycorsOptimizer().minimize(pr, {1, 1}, mo);
  ASSERT_TRUE(s.best.feasible());
  EXPECT_GE(s.best.value, 0.5);
  EXPECT_LT(s.best.value, 0.52);
}

TEST(Dycors, AMismatchedStartIsRefused) {
  OptimizationProblem pr;
  pr.lower = {0, 0};
  pr.upper = {1, 1};
  pr.rate = [](const std::vector<double>&) { return Trial{0.0, 0.0}; };
  const OptimizerSummary s = DycorsOptimizer().minimize(pr, {0.5}, MinimizeOptions{});
  EXPECT_EQ(s.termination, Termination::invalid_arguments);
  EXPECT_EQ(s.evaluations, 0);
}
