// Ellipses and splines as circular arcs (and segments) within a certified distance, so that the
// evaluator reads them as it reads a fillet, exactly and at about a segment's cost (issue 26,
// item 3; docs/cad.md, "Curves as arcs"). Each Bezier piece of the curve (cad/bezier_pieces.hpp)
// becomes the arc through its two ends and its middle when a proof holds, else the chord between
// its ends when that one's does, else its two halves, in turn. The arc's proof, for a piece B(t)
// = D(t) / w(t) + c (c the arc's center, R its radius, D and w polynomial in Bernstein form):
//  - every control point lies on the side of the line through c square to the arc's middle
//    direction that the arc is on, so B's polar angle about c is one continuous branch there;
//  - cross(D, D') (the sign of that angle's rate, in Bernstein form of degree 2n - 1) has
//    coefficients all of the arc's turning sign, so B runs monotonically from the arc's start
//    angle to its end angle, and every point of each has a point of the other at its own polar
//    angle;
//  - |D|^2 - R^2 w^2 (degree 2n) has coefficients within g in size, so | |B - c| - R | =
//    |f| / (|B - c| + R) <= g / (R min(w)^2): the two-sided (Hausdorff) distance, plus a bound
//    on the rounding of the coefficients' sums.
// The chord's proof is the flattener's: the control points within tol of it.
#pragma once
#include <vector>

#include "cad/bezier_pieces.hpp"
#include "cad/curve_flatten.hpp"
#include "geometry/distance.hpp"
#include "geometry/vec2.hpp"

namespace vj {

struct ArcCurve {
  std::vector<Vec2> points;    // the pieces' ends, the curve's start first
  std::vector<double> bulges;  // piece k (points k to k + 1): tan(sweep / 4), 0 a segment, |bulge| < 1
  double deviation = 0.0;      // the certified two-sided distance reached, <= the tolerance asked
};

// The spline from the start of its domain to its end, within tol; throws std::invalid_argument
// for a spline spline_problem() refuses, std::length_error past max_points points.
ArcCurve spline_as_arcs(const Spline& s, double tol, long max_points);
// The elliptical arc, within tol (its rational quadratics are exact; the arcs fitted to them are
// certified as above).
ArcCurve ellipse_as_arcs(const EllipseArc& e, double tol, long max_points);

// The proof above for one piece against one arc (turn: +1 when the arc runs counter-clockwise
// from the piece's start to its end, -1 clockwise): the certified bound, or -1 where a step of the
// proof does not hold. The fit's own step, exposed for its tests.
double piece_arc_deviation(const BezierPiece& b, const Arc& arc, int turn);

}  // namespace vj
