#include "cad/curve_flatten.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cad/bezier_pieces.hpp"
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
// Appends the Bezier piece's points after its first, halving it until its control points lie
// within tol of the chord between its ends.
void flatten_bezier(const BezierPiece& b, double tol, long max_points, int depth, FlatCurve& out) {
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
  const auto [left, right] = halve(b);
  flatten_bezier(left, tol, max_points, depth + 1, out);
  flatten_bezier(right, tol, max_points, depth + 1, out);
}
}  // namespace

FlatCurve flatten_spline(const Spline& s, double tol, long max_points) {
  FlatCurve out;
  for (const BezierPiece& piece : spline_bezier_pieces(s, max_points)) {
    if (out.points.empty()) out.points.push_back(piece.front().point());
    flatten_bezier(piece, tol, max_points, 0, out);
  }
  return out;
}

}  // namespace vj
