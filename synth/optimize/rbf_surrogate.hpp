// A cubic radial basis function interpolant with a linear tail (Powell's form, the surrogate of
// Regis and Shoemaker's DYCORS): s(x) = sum_i lambda_i |x - x_i|^3 + c0 + c^T x, through every
// point given. The cubic kernel is conditionally positive definite of order 2, so with the linear
// tail the interpolation system has one solution whenever the points are not all on a hyperplane.
#pragma once
#include <vector>

namespace vj {

class RbfSurrogate {
 public:
  // Fits the interpolant through (points[i], values[i]). Returns false when the system is singular
  // (the points do not span the space: too few or on a hyperplane); the surrogate is then unusable.
  bool fit(const std::vector<std::vector<double>>& points, const std::vector<double>& values);
  double operator()(const std::vector<double>& x) const;

 private:
  std::vector<std::vector<double>> centers_;
  std::vector<double> lambda_;  // one weight per center
  std::vector<double> tail_;    // c0, then c (one per coordinate)
};

}  // namespace vj
