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
// Two shapes: the circle (thesis chapter 6; radius 0 is chapter 5's point contact) and the rounded
// polygon (thesis section 8.2's non-circular contacts: a capsule, a rounded triangle, a crescent).
// A new shape is a struct in the variant and one case in each function (docs/architecture.md).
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

// A simple polygon (convex or not) grown by a rounding radius: every point within `radius` of the
// polygon (its edges and, with 3 or more vertices, its inside). `polygon` holds the vertices
// relative to the contact's center in the moving frame at pose 0 [length]; `radius` >= 0
// [length]. One vertex is a circle about that vertex, two a capsule (a "shoe"). Checked by
// rounded_polygon_problem before use.
struct RoundedPolygon {
  std::vector<Vec2> polygon;
  double radius = 0.0;
};
constexpr int kMaxPolygonVertices = 64;  // more is bad input (the slice costs about n circles)

using ContactShape = std::variant<Circle, RoundedPolygon>;

// Why a rounded polygon is no shape, in words ("" when it is one): no vertex or more than
// kMaxPolygonVertices, a coordinate or radius not finite, a negative radius, two consecutive
// vertices the same, three or more vertices with no area (all on a line), or edges that cross or
// touch other than at their shared vertex (not simple).
std::string rounded_polygon_problem(const RoundedPolygon& p);

// "circle" or "rounded_polygon": the `shape` field of a geometry file's contact.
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

// What a drawing or a CAD file draws for the shape about its center at pose 0: a circle of
// `radius` (a circle), or the closed outline of a rounded polygon, its arcs as chords no farther
// than 1e-3 of the shape's size from them (the outline of polygon (+) disk: for a convex polygon
// the edges moved out by the radius joined by arcs; for any polygon, the boundary of the union of
// its inside, its edges' capsules and its vertices' disks).
struct ShapeOutline {
  double radius = 0.0;         // [length]; for a rounded polygon its rounding radius
  std::vector<Vec2> outline;   // empty for a circle; else a closed polygon about the center [length]
};
ShapeOutline shape_outline(const ContactShape& s);

// Sizing (Hertz line contact, synth/mechanics/sizing.hpp): the radius of curvature where the shape
// meets a flat wall [length].
double hertz_radius(const ContactShape& s);

// The circle's radius when the shape is a circle (what synthesis designs: circular pins), else -1.
double circle_radius(const ContactShape& s);

// Disks inside the shape (center offset from the contact's center in the moving frame at pose 0,
// radius): the circle itself; a rounded polygon's disks of its rounding radius at its vertices and
// along its edges, at most `spacing` apart (none when the radius is 0). A pose at which the shape
// is clear is one at which every disk is: what a proof of collision or a superset of the free
// poses may use in the shape's place (objectives/blocked.cpp, the reachable search's cells).
struct InnerDisk {
  Vec2 offset;
  double radius = 0.0;
};
std::vector<InnerDisk> inner_disks(const ContactShape& s, double spacing);
// The shape as one disk when it is one: a circle ((0, 0), its radius) or a one-vertex rounded
// polygon (its vertex, its rounding); nullopt otherwise. The evaluator answers such a shape with
// the circle's own exact tests, so a one-vertex polygon at (0, 0) gives the circle's answers to
// the last digit.
std::optional<InnerDisk> as_circle(const ContactShape& s);

// The pieces of the shape's outline for certificates of motion: segments (p, q) about the center
// at pose 0 whose points grown by `radius` hold the shape's boundary (a circle: the point (0, 0);
// a rounded polygon: its edges, or its one vertex). A motion that keeps every piece's capsule clear
// of the walls from a feasible pose keeps the shape clear (a wall cannot enter the inside of a
// polygon without crossing its outline).
struct OutlinePiece {
  Vec2 p, q;
};
std::vector<OutlinePiece> outline_pieces(const ContactShape& s);
double piece_radius(const ContactShape& s);  // the radius the pieces are grown by [length]

// A rounded polygon family's polygon about the center, every length in the joint's unit: "capsule"
// (a segment of length `size` at `angle_deg` from x), "triangle" (equilateral, side `size`, a
// vertex at angle_deg + 90), "square" (side `size`, turned by angle_deg), "crescent" (width
// `size`: an outer half circle and an inner arc of half its height, 8 vertices, opening toward -y
// before the turn; not convex). Empty for "circle" or any other kind.
std::vector<Vec2> shape_family_polygon(const std::string& kind, double size, double angle_deg);

// What a slice or pose test of the shape costs against one wall edge, in a circle's tests: 1 for
// a disk, 3 per polygon edge otherwise (a parallelogram crossing and two capsules), so that the
// work meter (objectives/work_meter.hpp) bounds a command's time whatever its shapes.
long long shape_work_factor(const ContactShape& s);

}  // namespace vj
