#include "cad/curve_arcs.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <stdexcept>

#include "geometry/wall_piece.hpp"

namespace vj {

namespace {

// The geometry file's largest radius (synth/io/geometry_file.hpp: kMaxCoordinate): a flatter
// piece is left to its chord or its halves.
constexpr double kMaxArcRadius = 1e9;

double binomial(int n, int k) {
  double b = 1.0;
  for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
  return b;
}

}  // namespace

double piece_arc_deviation(const BezierPiece& b, const Arc& arc, int turn) {
  const int n = static_cast<int>(b.size()) - 1;
  const Vec2 c = arc.center;
  const double R = arc.radius;
  std::vector<Vec2> D(b.size());
  double w_min = kInf;
  for (std::size_t i = 0; i < b.size(); ++i) {
    D[i] = {b[i].x - c.x * b[i].w, b[i].y - c.y * b[i].w};  // w (Q_i - c), Q_i the control point
    w_min = std::min(w_min, b[i].w);
  }
  if (!(w_min > 0.0) || !(R > 0.0)) return -1.0;
  // One branch of the polar angle: every control point beside the arc's middle direction.
  const Vec2 mid = (1.0 / R) * (arc.point_at(arc.start + 0.5 * arc.sweep) - c);
  for (const Vec2& d : D)
    if (!(dot(d, mid) > 0.0)) return -1.0;
  // Monotone in angle, turning the arc's way: cross(D, D') = n sum_k h_k B_k^{2n-1}.
  for (int k = 0; k <= 2 * n - 1; ++k) {
    double h = 0.0;
    for (int i = std::max(0, k - (n - 1)); i <= std::min(n, k); ++i) {
      const int j = k - i;
      h += binomial(n, i) * binomial(n - 1, j) * cross(D[static_cast<std::size_t>(i)], D[static_cast<std::size_t>(j + 1)] - D[static_cast<std::size_t>(j)]);
    }
    if (!(turn * h > 0.0)) return -1.0;
  }
  // |D|^2 - R^2 w^2 = sum_k g_k B_k^{2n}, the products' coefficients divided by C(2n, k).
  double g_max = 0.0, magnitude = 0.0;
  for (int k = 0; k <= 2 * n; ++k) {
    double g = 0.0, m = 0.0;
    for (int i = std::max(0, k - n); i <= std::min(n, k); ++i) {
      const std::size_t a = static_cast<std::size_t>(i), e = static_cast<std::size_t>(k - i);
      const double f = binomial(n, i) * binomial(n, k - i);
      const double r2w2 = R * R * b[a].w * b[e].w;
      g += f * (dot(D[a], D[e]) - r2w2);
      m += f * (norm(D[a]) * norm(D[e]) + r2w2);
    }
    const double ck = binomial(2 * n, k);
    g_max = std::max(g_max, std::fabs(g) / ck);
    magnitude = std::max(magnitude, m / ck);
  }
  // Each coefficient is a sum of at most 2n + 2 products of a few roundings each.
  const double rounding = 16.0 * (2 * n + 2) * DBL_EPSILON * magnitude;
  return (g_max + rounding) / (R * w_min * w_min);
}

namespace {

void add_piece(Vec2 end, double bulge, double deviation, long max_points, ArcCurve& out) {
  if (static_cast<long>(out.points.size()) >= max_points) throw std::length_error("more points than allowed");
  out.points.push_back(end);
  out.bulges.push_back(bulge);
  out.deviation = std::max(out.deviation, deviation);
}

// The direction a piece leaves its first point along (at_start) or arrives at its last one along:
// toward the nearest distinct control point (a rational piece with positive weights is tangent
// to its control polygon at both ends); zero when every control point is the end.
Vec2 end_tangent(const BezierPiece& b, bool at_start) {
  const Vec2 end = (at_start ? b.front() : b.back()).point();
  for (std::size_t k = 1; k < b.size(); ++k) {
    const Vec2 q = (at_start ? b[k] : b[b.size() - 1 - k]).point();
    if (!(q.x == end.x && q.y == end.y)) return at_start ? q - end : end - q;
  }
  return {0.0, 0.0};
}

// Tries the arc from a to e with this bulge: appended, and true, when its proof holds within tol.
bool try_arc(const BezierPiece& b, Vec2 a, Vec2 e, double bulge, double tol, long max_points, ArcCurve& out) {
  if (!(std::isfinite(bulge) && std::fabs(bulge) < kMaxBulge && std::fabs(bulge) > 1e-9)) return false;
  const Arc arc = piece_arc(WallPiece{a, e, bulge});
  const double d = arc.radius <= kMaxArcRadius ? piece_arc_deviation(b, arc, bulge > 0.0 ? 1 : -1) : -1.0;
  if (!(d >= 0.0 && d <= tol)) return false;
  add_piece(e, bulge, d, max_points, out);
  return true;
}

// Appends the piece as arcs and segments after its first point (cad/curve_arcs.hpp). starts /
// ends: the piece holds the curve's own first / last point, where a drawing's curve usually meets
// a line tangentially; the arc there keeps the curve's tangent, so that it stays on the curve's
// side of that line (the arc through the ends and the middle leaves it at a small angle, and may
// cross the line by up to tol: a pin that runs along the line with no play then meets it).
void piece_as_arcs(const BezierPiece& b, double tol, long max_points, int depth, bool starts, bool ends, ArcCurve& out) {
  const Vec2 a = b.front().point(), e = b.back().point();
  const auto halves = halve(b);
  const Vec2 m = halves.first.back().point();
  const bool distinct = b.size() > 2 && !(a.x == e.x && a.y == e.y);
  // The arc leaving a along t, or arriving at e along t: bulge tan(alpha / 2), alpha the signed
  // angle between t and the chord (the sweep is 2 alpha).
  for (const bool at_start : {true, false}) {
    if (!distinct || !(at_start ? starts : ends)) continue;
    const Vec2 t = end_tangent(b, at_start), chord = e - a;
    if (t.x == 0.0 && t.y == 0.0) continue;
    const double alpha = at_start ? std::atan2(cross(t, chord), dot(t, chord)) : std::atan2(cross(chord, t), dot(chord, t));
    if (try_arc(b, a, e, std::tan(0.5 * alpha), tol, max_points, out)) return;
  }
  // The arc through the ends and the middle: its bulge is cot(AME / 2), AME the angle at the
  // middle, positive where A, M, E turn counter-clockwise. Not at the curve's ends: there a chord
  // (on the curve's side of its tangent line, the curve being convex there) or halves instead.
  const double turn = cross(m - a, e - m);
  if (distinct && turn != 0.0 && !starts && !ends) {
    const double angle = std::atan2(std::fabs(cross(a - m, e - m)), dot(a - m, e - m));
    if (try_arc(b, a, e, (turn > 0.0 ? 1.0 : -1.0) / std::tan(0.5 * angle), tol, max_points, out)) return;
  }
  // The chord, where the control points lie within tol of it.
  double d = 0.0;
  for (std::size_t i = 1; i + 1 < b.size(); ++i) d = std::max(d, point_segment_distance(b[i].point(), a, e).distance);
  if (d <= tol) {
    add_piece(e, 0.0, d, max_points, out);
    return;
  }
  // 60 halvings make a piece 1e-18 of the domain: a tolerance not reached by then is below what
  // doubles resolve at that size.
  if (depth >= 60) throw std::length_error("the tolerance is below what the curve's size resolves");
  piece_as_arcs(halves.first, tol, max_points, depth + 1, starts, false, out);
  piece_as_arcs(halves.second, tol, max_points, depth + 1, false, ends, out);
}

ArcCurve pieces_as_arcs(const std::vector<BezierPiece>& pieces, double tol, long max_points) {
  ArcCurve out;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (out.points.empty()) out.points.push_back(pieces[k].front().point());
    piece_as_arcs(pieces[k], tol, max_points, 0, k == 0, k + 1 == pieces.size(), out);
  }
  return out;
}

}  // namespace

ArcCurve spline_as_arcs(const Spline& s, double tol, long max_points) {
  return pieces_as_arcs(spline_bezier_pieces(s, max_points), tol, max_points);
}

ArcCurve ellipse_as_arcs(const EllipseArc& e, double tol, long max_points) {
  return pieces_as_arcs(ellipse_bezier_pieces(e), tol, max_points);
}

}  // namespace vj
