#include "cad/bezier_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/angles.hpp"

namespace vj {

namespace {
// Boehm's knot insertion: u once, into span k (knots[k] <= u <= knots[k + 1], knots[k] < knots[k + 1]),
// u already there s times among knots[k - p + 1 .. k].
void insert_knot(std::vector<double>& U, std::vector<HPoint>& P, int p, std::size_t k, int s, double u) {
  std::vector<HPoint> Q(P.size() + 1);
  const long kk = static_cast<long>(k);
  for (long i = 0; i <= kk - p; ++i) Q[static_cast<std::size_t>(i)] = P[static_cast<std::size_t>(i)];
  for (long i = kk - s; i < static_cast<long>(P.size()); ++i) Q[static_cast<std::size_t>(i + 1)] = P[static_cast<std::size_t>(i)];
  for (long i = kk - p + 1; i <= kk - s; ++i) {
    const std::size_t j = static_cast<std::size_t>(i);
    const double a = (u - U[j]) / (U[j + static_cast<std::size_t>(p)] - U[j]);
    Q[j] = mix(P[j - 1], P[j], a);
  }
  U.insert(U.begin() + kk + 1, u);
  P = std::move(Q);
}
}  // namespace

std::vector<BezierPiece> spline_bezier_pieces(const Spline& s, long max_pieces) {
  const std::string problem = spline_problem(s);
  if (!problem.empty()) throw std::invalid_argument(problem);
  const int p = s.degree;
  std::vector<double> U = s.knots;
  std::vector<HPoint> P;
  for (std::size_t i = 0; i < s.control.size(); ++i) {
    const double w = s.weights.empty() ? 1.0 : s.weights[i];
    P.push_back({w * s.control[i].x, w * s.control[i].y, w});
  }
  const double lo = s.knots[static_cast<std::size_t>(p)], hi = s.knots[s.control.size()];
  // Every distinct knot of the domain [lo, hi] raised to multiplicity p: then the curve on each
  // span between them is a Bezier piece whose control points are P[k - p .. k].
  std::vector<double> values;
  for (double u : s.knots)
    if (u >= lo && u <= hi && (values.empty() || u != values.back())) values.push_back(u);
  if (static_cast<long>(values.size()) * p > max_pieces) throw std::length_error("more points than allowed");
  for (double u : values) {
    for (;;) {
      int mult = 0;
      for (double v : U) mult += v == u;
      if (mult >= p) break;
      // The span: the last k with U[k] < u, or for u = lo the first span of the domain.
      std::size_t k = static_cast<std::size_t>(p);
      if (u > lo) {
        while (k + 1 < U.size() && U[k + 1] < u) ++k;
      } else {
        while (k + 1 < U.size() && U[k + 1] <= u) ++k;
      }
      int in_span = 0;  // copies of u among U[k - p + 1 .. k]
      for (std::size_t i = k + 1 - static_cast<std::size_t>(p); i <= k; ++i) in_span += U[i] == u;
      insert_knot(U, P, p, k, in_span, u);
    }
  }
  std::vector<BezierPiece> out;
  for (std::size_t k = static_cast<std::size_t>(p); k + 1 < U.size() && k < P.size(); ++k) {
    if (!(U[k] < U[k + 1]) || U[k] < lo || U[k + 1] > hi) continue;
    out.emplace_back(P.begin() + static_cast<long>(k) - p, P.begin() + static_cast<long>(k) + 1);
  }
  return out;
}

std::vector<BezierPiece> ellipse_bezier_pieces(const EllipseArc& e) {
  const int n = std::max(1, static_cast<int>(std::ceil(std::fabs(e.sweep) / (kPi / 2) - 1e-12)));
  const double h = e.sweep / n, w = std::cos(0.5 * h);
  auto at = [&](double t, double scale) { return e.center + scale * (std::cos(t) * e.major + std::sin(t) * e.minor); };
  std::vector<BezierPiece> out;
  for (int k = 0; k < n; ++k) {
    const double t0 = e.t0 + k * h, t1 = e.t0 + (k + 1) * h;
    const Vec2 p0 = at(t0, 1.0), p2 = at(t1, 1.0);
    // The tangents' meeting point: the center plus the middle direction over cos(h / 2).
    const Vec2 p1 = e.center + (1.0 / w) * (std::cos(t0 + 0.5 * h) * e.major + std::sin(t0 + 0.5 * h) * e.minor);
    out.push_back({{p0.x, p0.y, 1.0}, {w * p1.x, w * p1.y, w}, {p2.x, p2.y, 1.0}});
  }
  return out;
}

std::pair<BezierPiece, BezierPiece> halve(const BezierPiece& b) {
  // de Casteljau at 1/2: the left piece's control points are the first of each level, the right
  // piece's the last, in reverse.
  BezierPiece level = b, left, right;
  left.push_back(level.front());
  right.push_back(level.back());
  while (level.size() > 1) {
    for (std::size_t i = 0; i + 1 < level.size(); ++i) level[i] = mix(level[i], level[i + 1], 0.5);
    level.pop_back();
    left.push_back(level.front());
    right.push_back(level.back());
  }
  std::reverse(right.begin(), right.end());
  return {std::move(left), std::move(right)};
}

}  // namespace vj
