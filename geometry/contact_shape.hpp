// The shape of a contact of the moving link (after Box2D's shapes: plain structs, and a few
// functions per shape that are all the rest of vjsynth knows of it). The evaluator, the
// certificates, the CGAL slices, sizing and the drawings reach a shape only through these:
//  - its size about its center: bounding_radius (every point of the shape lies within it: what a
//    certificate of clearance must keep) and inscribed_radius (the disk it contains: what a
//    proof of collision, or a superset of the free poses, may use);
//  - its extent on a vertical line against the walls: rooms_on_vertical_line (the exact slice);
//  - its grown obstacle for CGAL: shape_polygon;
//  - its outline for SVG and DXF: shape_outline;
//  - its contact stiffness for sizing: hertz_radius (radius of curvature), shear_area.
// Today one shape, the circle (thesis chapter 6; radius 0 is chapter 5's point contact). A new
// shape is a struct in the variant and one case in each function (docs/architecture.md).
#pragma once
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "geometry/interval.hpp"
#include "geometry/vec2.hpp"

namespace vj {

struct Wall;
struct SliceOptions;

// A circular pin of radius `radius` [length] about the contact's center. Implicit from a radius:
// a radius is a circle.
struct Circle {
  double radius = 0.0;
  Circle() = default;
  Circle(double r) : radius(r) {}  // NOLINT(google-explicit-constructor)
};

using ContactShape = std::variant<Circle>;

// "circle": the `shape` field of a geometry file's contact.
std::string shape_kind(const ContactShape& s);

// Every point of the shape within this distance of the center, at any rotation [length].
double bounding_radius(const ContactShape& s);
// The shape with every length multiplied by k > 0 (a change of length unit).
ContactShape scaled_shape(const ContactShape& s, double k);
// The shape grown by d (d > 0: every point within d of it) or shrunk by -d (d < 0: the points
// at least -d inside it), when that leaves a shape, that is while -d <= inscribed_radius(s); else
// nullopt. What a wall known only within d needs (synth/io/drawn_bracket.hpp).
std::optional<ContactShape> offset_shape(const ContactShape& s, double d);
// The disk of this radius about the center lies inside the shape, at any rotation [length].
double inscribed_radius(const ContactShape& s);

// How far the shape reaches from its center in direction `dir` (unit) at rotation psi: its support
// function. A contact touches a flat wall of outward normal n when its center is
// support_distance(s, psi, -n) from it [length].
double support_distance(const ContactShape& s, double psi, Vec2 dir);

// Where on the vertical line X = u the shape's center may be, at rotation psi, clear of the
// walls: the rooms (closed intervals of center Y) bottom to top. Exact for the circle.
void rooms_on_vertical_line(const std::vector<Wall>& walls, const ContactShape& s, double psi, double u,
                            const SliceOptions& opt, std::vector<Interval>& out);

// The polygon standing in for the shape (centered at the origin, rotated by psi) in the CGAL
// slices: inside the shape (inscribed) or containing it (circumscribed), `vertices` corners.
// Empty for a shape with no area (a point contact).
enum class DiskFit {
  Inscribed,      // polygon vertices on the shape: grown walls inside the true ones
  Circumscribed,  // polygon edges outside the shape: grown walls contain the true ones
};
std::vector<Vec2> shape_polygon(const ContactShape& s, double psi, int vertices, DiskFit fit);

// What a drawing or a CAD file draws for the shape about its center: a circle of `radius` (a
// shape that is not a circle adds its closed outline here, and the SVG and DXF writers a case).
struct ShapeOutline {
  double radius = 0.0;  // [length]
};
ShapeOutline shape_outline(const ContactShape& s);

// Sizing (Hertz line contact, synth/mechanics/sizing.hpp): the radius of curvature where the shape
// meets a flat wall [length].
double hertz_radius(const ContactShape& s);

// The circle's radius when the shape is a circle (what synthesis designs: circular pins), else -1.
double circle_radius(const ContactShape& s);

}  // namespace vj
