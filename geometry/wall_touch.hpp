// Where a contact touches one wall edge, point by point (after Box2D's manifolds: plain points,
// one function per shape pair, degenerate cases explicit). The equilibrium and the sizing need the
// points, not only the distance: a flat face pressed on a flat wall bears its load over its length
// and can bear a moment (two points, one at each end of where face and wall overlap), a rounded
// corner bears it at one point (docs/model.md section 7).
#pragma once
#include <vector>

#include "geometry/contact_shape.hpp"
#include "geometry/vec2.hpp"

namespace vj {

struct WallTouch {
  Vec2 center;      // world: the center of the disk whose rim touches the wall (a circle's center,
                    // a polygon vertex, or a point on a polygon edge) [length]
  Vec2 normal;      // unit, from the wall toward the contact (world)
  double reach = 0; // that disk's radius: the point on the wall is center - reach * normal [length]
  int edge_a = -1;  // the polygon edges the point lies on: a vertex lies on both its edges, a
  int edge_b = -1;  // point inside an edge on that edge alone, a circle on none (-1)
};

// Appends the points where the shape, its center at `center` and turned by psi, comes within `tol`
// [length] of the wall edge (a, b). A circle touches at one point; a rounded polygon at each vertex
// within its rounding plus tol of the edge, and where an end of the edge comes within it of a
// polygon edge's inside (a wall's corner on a flat face). Points closer than tol to one already
// there with the same normal are not repeated.
void touch_wall_edge(const ContactShape& s, Vec2 center, double psi, Vec2 a, Vec2 b, double tol, std::vector<WallTouch>& out);

// The touches of one contact that lie on a flat face of its polygon pressed flat on a wall: edge e
// of the polygon holds two or more of them more than tol apart, each with the normal of e. Each such
// face once, with its touches and the length they span (what its pressure is spread over).
struct FaceTouch {
  int edge = -1;
  std::vector<int> touches;  // indices into the touches given
  double length = 0.0;       // [length]
};
std::vector<FaceTouch> flat_faces(const std::vector<WallTouch>& touches, double tol);

// The area of the shape's section [length^2], never more than it is: a circle's pi r^2; a convex
// rounded polygon's A + P r + pi r^2 (A its polygon's area, P its perimeter, a capsule's twice its
// length); a polygon that is not convex the Brunn-Minkowski bound (sqrt(A) + sqrt(pi) r)^2, which
// its grown area is at least. What a pin's shear stress is taken over.
double section_area(const ContactShape& s);
// The least rounding radius that gives the shape's polygon at least `area` of section, by the same
// formulas [length].
double rounding_for_area(const ContactShape& s, double area);

}  // namespace vj
