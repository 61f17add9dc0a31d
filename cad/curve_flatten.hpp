// The curves a drawing's profile is made of, flattened to chords with a certified distance: every
// point of the curve lies within the stated distance of the chords, and every point of the chords
// within it of the curve (a two-sided, Hausdorff bound), so the walls read bracket the walls drawn
// (docs/cad.md, "How close the walls read are to the walls drawn").
//  - circular arcs (ARC, CIRCLE, bulges): chords inscribed, each within its sagitta
//    r (1 - cos(phi / 2)) of the arc;
//  - elliptical arcs (ELLIPSE): chords at equal parameter steps h, within h^2 a / 8 of the curve
//    (a the longer semi-axis: |p''| <= a, and a chord of a C^2 curve stays within h^2 max|p''| / 8);
//  - B-splines of any degree, rational or not (SPLINE by its control points): split into Bezier
//    pieces by knot insertion, each halved (de Casteljau, in homogeneous coordinates) until its
//    control points lie within the distance of the chord between its ends: the curve lies in their
//    convex hull (positive weights), so within the distance of the chord, and its projection on the
//    chord covers it, so the chord lies within the distance of the curve.
// Every count of points is checked against `max_points` before a point is made.
#pragma once
#include <string>
#include <vector>

#include "geometry/vec2.hpp"

namespace vj {

// How many chords within `chord_tol` an arc of radius r and sweep s [rad] takes (capped at 1e15).
long arc_chord_count(double r, double s, double chord_tol);

// The points of an arc (center c, radius r, from angle a0 by sweep s, radians, counter-clockwise
// when s > 0) as chords within `chord_tol` of it, both ends included.
std::vector<Vec2> flatten_arc(Vec2 c, double r, double a0, double s, double chord_tol);

// The largest distance between an arc of radius r and sweep s and its n equal chords.
double arc_chord_deviation(double r, double s, long n);

// An elliptical arc p(t) = center + cos(t) major + sin(t) minor, t from t0 by sweep (> 0) [rad]
// (DXF: minor = ratio * (normal x major); the ratio is at most 1 by the format, a little more in
// files some programs write, which mean the same ellipse).
struct EllipseArc {
  Vec2 center, major, minor;
  double t0 = 0.0, sweep = 0.0;
};
long ellipse_chord_count(const EllipseArc& e, double tol);
std::vector<Vec2> flatten_ellipse(const EllipseArc& e, double tol);
double ellipse_chord_deviation(const EllipseArc& e, long n);

// A B-spline curve by its control points: degree p >= 1, knots non-decreasing with
// knots.size() == control.size() + p + 1, weights (empty: all 1) positive, over the parameter
// domain [knots[p], knots[control.size()]], which must not be empty.
struct Spline {
  int degree = 3;
  std::vector<double> knots;
  std::vector<Vec2> control;
  std::vector<double> weights;
};
constexpr int kMaxSplineDegree = 32;

// What is wrong with the spline, or "" when nothing is.
std::string spline_problem(const Spline& s);

struct FlatCurve {
  std::vector<Vec2> points;
  double deviation = 0.0;  // the certified bound reached, <= the tolerance asked
};
// The spline's points from the start of its domain to its end, within `tol`; throws
// std::length_error when that takes more than `max_points` points.
FlatCurve flatten_spline(const Spline& s, double tol, long max_points);

}  // namespace vj
