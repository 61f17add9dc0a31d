#include "cad/curve_flatten.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/angles.hpp"
#include "geometry/distance.hpp"

namespace vj {

long arc_chord_count(double r, double s, double chord_tol) {
  // A chord of angle phi stays within r (1 - cos(phi / 2)) of its arc.
  const double phi = chord_tol < r ? 2.0 * std::acos(1.0 - chord_tol / r) : kPi / 2;
  const double n = std::ceil(std::fabs(s) / std::min(phi, kPi / 2));
  return n >= 1e15 ? 1000000000000000L : std::max(1L, static_cast<long>(n));
}

double arc_chord_deviation(double r, double s, long n) { return r * (1.0 - std::cos(0.5 * std::fabs(s) / static_cast<double>(n))); }

std::vector<Vec2> flatten_arc(Vec2 c, double r, double a0, double s, double chord_tol) {
  const long n = arc_chord_count(r, s, chord_tol);
  if (n > 100000000L) throw std::length_error("an arc of more than 1e8 chords");  // callers count points first
  std::vector<Vec2> pts;
  pts.reserve(static_cast<std::size_t>(n) + 1);
  for (long k = 0; k <= n; ++k) {
    const double a = a0 + s * k / n;
    pts.push_back(c + r * Vec2{std::cos(a), std::sin(a)});
  }
  return pts;
}

long ellipse_chord_count(const EllipseArc& e, double tol) {
  // |p(t) - chord(t)| <= h^2 max|p''| / 8 with |p''(t)| = |p(t) - center| <= the longer axis.
  const double a = std::max(norm(e.major), norm(e.minor)), h = std::sqrt(8.0 * tol / std::max(a, 1e-300));
  const double n = std::ceil(std::fabs(e.sweep) / std::min(h, kPi / 4));
  return n >= 1e15 ? 1000000000000000L : std::max(1L, static_cast<long>(n));
}

double ellipse_chord_deviation(const EllipseArc& e, long n) {
  const double h = std::fabs(e.sweep) / static_cast<double>(n);
  return h * h * std::max(norm(e.major), norm(e.minor)) / 8.0;
}

std::vector<Vec2> flatten_ellipse(const EllipseArc& e, double tol) {
  const long n = ellipse_chord_count(e, tol);
  if (n > 100000000L) throw std::length_error("an ellipse of more than 1e8 chords");  // callers count points first
  std::vector<Vec2> pts;
  pts.reserve(static_cast<std::size_t>(n) + 1);
  for (long k = 0; k <= n; ++k) {
    const double t = e.t0 + e.sweep * k / n;
    pts.push_back(e.center + std::cos(t) * e.major + std::sin(t) * e.minor);
  }
  return pts;
}

std::string spline_problem(const Spline& s) {
  const std::size_t n = s.control.size(), p = static_cast<std::size_t>(std::max(s.degree, 0));
  if (s.degree < 1 || s.degree > kMaxSplineDegree)
    return "degree " + std::to_string(s.degree) + "; expected 1 to " + std::to_string(kMaxSplineDegree);
  if (n < p + 1) return std::to_string(n) + " control points for degree " + std::to_string(p) + "; expected at least " + std::to_string(p + 1);
  if (s.knots.size() != n + p + 1)
    return std::to_string(s.knots.size()) + " knots for " + std::to_string(n) + " control points of degree " + std::to_string(p) +
           "; expected " + std::to_string(n + p + 1);
  for (std::size_t k = 0; k < s.knots.size(); ++k) {
    if (!std::isfinite(s.knots[k])) return "knot " + std::to_string(k) + " is not a finite number";
    if (k > 0 && s.knots[k] < s.knots[k - 1]) return "knot " + std::to_string(k) + " is smaller than the one before; expected non-decreasing knots";
  }
  if (!(s.knots[p] < s.knots[n])) return "an empty parameter domain (knots " + std::to_string(p) + " and " + std::to_string(n) + " are equal)";
  // Inside the domain a knot repeated more than p times breaks the curve in two.
  for (std::size_t k = p + 1, run = 1; k < n; ++k) {
    run = s.knots[k] == s.knots[k - 1] ? run + 1 : 1;
    if (run > p && s.knots[k] > s.knots[p] && s.knots[k] < s.knots[n])
      return "knot value " + std::to_string(s.knots[k]) + " repeated " + std::to_string(run) + " times inside the domain; expected at most the degree (" +
             std::to_string(p) + "): the curve would break there";
  }
  if (!s.weights.empty() && s.weights.size() != n)
    return std::to_string(s.weights.size()) + " weights for " + std::to_string(n) + " control points";
  for (double w : s.weights)
    if (!(w > 0.0 && std::isfinite(w))) return "a weight of " + std::to_string(w) + "; expected weights > 0";
  return "";
}

namespace {
struct H {  // a homogeneous point (w x, w y, w)
  double x = 0.0, y = 0.0, w = 1.0;
  Vec2 point() const { return {x / w, y / w}; }
};
H mix(const H& a, const H& b, double t) {  // (1 - t) a + t b
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.w + t * (b.w - a.w)};
}

// Boehm's knot insertion: u once, into span k (knots[k] <= u <= knots[k + 1], knots[k] < knots[k + 1]),
// u already there s times among knots[k - p + 1 .. k].
void insert_knot(std::vector<double>& U, std::vector<H>& P, int p, std::size_t k, int s, double u) {
  std::vector<H> Q(P.size() + 1);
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

// Appends the Bezier piece's points after its first, halving it until its control points lie
// within tol of the chord between its ends.
void flatten_bezier(const std::vector<H>& b, double tol, long max_points, int depth, FlatCurve& out) {
  const Vec2 a = b.front().point(), e = b.back().point();
  double d = 0.0;
  for (std::size_t i = 1; i + 1 < b.size(); ++i) d = std::max(d, point_segment_distance(b[i].point(), a, e).distance);
  if (d <= tol) {
    out.deviation = std::max(out.deviation, d);
    if (static_cast<long>(out.points.size()) >= max_points) throw std::length_error("more points than allowed");
    out.points.push_back(e);
    return;
  }
  // 60 halvings make a piece 1e-18 of the domain: a tolerance not reached by then is below what
  // doubles resolve at that size.
  if (depth >= 60) throw std::length_error("the tolerance is below what the curve's size resolves");
  // de Casteljau at 1/2: the left piece's control points are the first of each level, the right
  // piece's the last, in reverse.
  std::vector<H> level = b, left, right;
  left.push_back(level.front());
  right.push_back(level.back());
  while (level.size() > 1) {
    for (std::size_t i = 0; i + 1 < level.size(); ++i) level[i] = mix(level[i], level[i + 1], 0.5);
    level.pop_back();
    left.push_back(level.front());
    right.push_back(level.back());
  }
  std::reverse(right.begin(), right.end());
  flatten_bezier(left, tol, max_points, depth + 1, out);
  flatten_bezier(right, tol, max_points, depth + 1, out);
}
}  // namespace

FlatCurve flatten_spline(const Spline& s, double tol, long max_points) {
  const std::string problem = spline_problem(s);
  if (!problem.empty()) throw std::invalid_argument(problem);
  const int p = s.degree;
  std::vector<double> U = s.knots;
  std::vector<H> P;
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
  if (static_cast<long>(values.size()) * p > max_points) throw std::length_error("more points than allowed");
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
  FlatCurve out;
  bool first = true;
  for (std::size_t k = static_cast<std::size_t>(p); k + 1 < U.size() && k < P.size(); ++k) {
    if (!(U[k] < U[k + 1]) || U[k] < lo || U[k + 1] > hi) continue;
    const std::vector<H> piece(P.begin() + static_cast<long>(k) - p, P.begin() + static_cast<long>(k) + 1);
    if (first) out.points.push_back(piece.front().point()), first = false;
    flatten_bezier(piece, tol, max_points, 0, out);
  }
  return out;
}

}  // namespace vj
