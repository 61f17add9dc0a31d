#include "synth/optimize/rbf_surrogate.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace vj {

namespace {

double cubed_distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s * std::sqrt(s);
}

}  // namespace

bool RbfSurrogate::fit(const std::vector<std::vector<double>>& points, const std::vector<double>& values) {
  centers_.clear();
  lambda_.clear();
  tail_.clear();
  const int n = static_cast<int>(points.size());
  if (n == 0 || values.size() != points.size()) return false;
  const int d = static_cast<int>(points[0].size());
  const int m = n + d + 1;
  // [Phi P; P^T 0] [lambda; c] = [f; 0]: interpolation, and the weights orthogonal to the tail.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) a(i, j) = cubed_distance(points[i], points[j]);
    a(i, n) = a(n, i) = 1.0;
    for (int k = 0; k < d; ++k) a(i, n + 1 + k) = a(n + 1 + k, i) = points[i][k];
    rhs(i) = values[i];
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  if (!lu.isInvertible()) return false;
  const Eigen::VectorXd sol = lu.solve(rhs);
  if (!sol.allFinite()) return false;
  centers_ = points;
  lambda_.assign(sol.data(), sol.data() + n);
  tail_.assign(sol.data() + n, sol.data() + m);
  return true;
}

double RbfSurrogate::operator()(const std::vector<double>& x) const {
  double s = tail_.empty() ? 0.0 : tail_[0];
  for (std::size_t k = 0; k + 1 < tail_.size(); ++k) s += tail_[k + 1] * x[k];
  for (std::size_t i = 0; i < centers_.size(); ++i) s += lambda_[i] * cubed_distance(x, centers_[i]);
  return s;
}

}  // namespace vj
