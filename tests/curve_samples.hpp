// Independent samples of the curves a drawing is made of, for the tests of the readers that
// approximate them (tests/test_dxf_curves.cpp: chords; tests/test_curve_arcs.cpp: arcs).
#pragma once
#include <algorithm>
#include <random>
#include <vector>

#include "cad/curve_flatten.hpp"
#include "geometry/vec2.hpp"

namespace vj {

// The spline's point at u by the Cox-de Boor recursion over the basis functions (rational: the
// weighted sum over the weighted basis).
inline Vec2 cox_de_boor(const Spline& s, double u) {
  const int p = s.degree;
  const std::vector<double>& U = s.knots;
  const std::size_t n = s.control.size();
  // The span of u (the last one at the domain's end).
  std::size_t k = static_cast<std::size_t>(p);
  while (k + 1 < n && U[k + 1] <= u) ++k;
  std::vector<double> N(static_cast<std::size_t>(p) + 1, 0.0);  // N[j] = N_{k-p+j, p}(u), built up by degree
  std::vector<double> basis(U.size(), 0.0);
  basis[k] = 1.0;
  for (int d = 1; d <= p; ++d)
    for (std::size_t i = k - static_cast<std::size_t>(d); i <= k; ++i) {
      const double a = U[i + static_cast<std::size_t>(d)] - U[i], b = U[i + static_cast<std::size_t>(d) + 1] - U[i + 1];
      const double left = a > 0.0 ? (u - U[i]) / a * basis[i] : 0.0;
      const double right = b > 0.0 ? (U[i + static_cast<std::size_t>(d) + 1] - u) / b * basis[i + 1] : 0.0;
      basis[i] = left + right;
    }
  double x = 0.0, y = 0.0, w = 0.0;
  for (std::size_t i = k - static_cast<std::size_t>(p); i <= k; ++i) {
    const double wi = s.weights.empty() ? 1.0 : s.weights[i];
    x += basis[i] * wi * s.control[i].x;
    y += basis[i] * wi * s.control[i].y;
    w += basis[i] * wi;
  }
  return {x / w, y / w};
}

// Dense parameters over the spline's domain, every interior knot among them (where the curve
// may have a corner), and the curve's points there by Cox-de Boor.
inline std::vector<Vec2> dense_spline_samples(const Spline& s, int count) {
  const double lo = s.knots[static_cast<std::size_t>(s.degree)], hi = s.knots[s.control.size()];
  std::vector<double> params;
  for (int k = 0; k <= count; ++k) params.push_back(lo + (hi - lo) * k / count);
  for (double k : s.knots)
    if (k > lo && k < hi) params.push_back(k);
  std::sort(params.begin(), params.end());
  std::vector<Vec2> dense;
  for (double t : params) dense.push_back(cox_de_boor(s, t));
  return dense;
}

// Random splines: degrees 1 to 5, clamped and unclamped (uniform) knots, a repeated interior
// knot now and then, rational every third.
inline Spline random_spline(std::mt19937& rng, int trial) {
  std::uniform_real_distribution<double> u(-3.0, 3.0), wt(0.3, 3.0);
  Spline s;
  s.degree = 1 + trial % 5;
  const std::size_t n = static_cast<std::size_t>(s.degree) + 1 + static_cast<std::size_t>(trial % 6);
  for (std::size_t i = 0; i < n; ++i) s.control.push_back({u(rng), u(rng)});
  const bool clamped = trial % 2 == 0;
  const std::size_t m = n + static_cast<std::size_t>(s.degree) + 1;
  for (std::size_t i = 0; i < m; ++i) {
    double k = static_cast<double>(i);
    if (clamped) k = std::clamp(static_cast<double>(i) - s.degree, 0.0, static_cast<double>(n - static_cast<std::size_t>(s.degree)));
    s.knots.push_back(k);
  }
  if (trial % 7 == 3 && s.degree >= 2 && m > 2 * static_cast<std::size_t>(s.degree) + 2) {
    const std::size_t mid = m / 2;
    s.knots[mid] = s.knots[mid - 1];
  }
  if (trial % 3 == 1)
    for (std::size_t i = 0; i < n; ++i) s.weights.push_back(wt(rng));
  return s;
}

}  // namespace vj
