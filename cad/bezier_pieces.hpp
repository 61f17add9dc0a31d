// Rational Bezier pieces in homogeneous coordinates: a B-spline split into its Bezier pieces by
// knot insertion (Boehm), a piece halved by de Casteljau, an elliptical arc as exact rational
// quadratics. The curve flatteners (cad/curve_flatten.hpp: chords; cad/curve_arcs.hpp: arcs)
// start from these.
#pragma once
#include <utility>
#include <vector>

#include "cad/curve_flatten.hpp"
#include "geometry/vec2.hpp"

namespace vj {

struct HPoint {  // a homogeneous point (w x, w y, w), w > 0
  double x = 0.0, y = 0.0, w = 1.0;
  Vec2 point() const { return {x / w, y / w}; }
};
inline HPoint mix(const HPoint& a, const HPoint& b, double t) {  // (1 - t) a + t b
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.w + t * (b.w - a.w)};
}
using BezierPiece = std::vector<HPoint>;  // degree + 1 control points

// The spline's Bezier pieces over its domain, in order (throws std::invalid_argument for a spline
// spline_problem() refuses, std::length_error past max_pieces).
std::vector<BezierPiece> spline_bezier_pieces(const Spline& s, long max_pieces);

// The elliptical arc as rational quadratics, each a quarter of its parameter range or less:
// exact, as an affine image of a circle's (weights 1, cos(h / 2), 1 for a step h).
std::vector<BezierPiece> ellipse_bezier_pieces(const EllipseArc& e);

// The piece's two halves (de Casteljau at t = 1/2); the left's last point is the curve at 1/2.
std::pair<BezierPiece, BezierPiece> halve(const BezierPiece& b);

}  // namespace vj
