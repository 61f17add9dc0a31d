// A wall with some of its straight faces moved along their normals and turned, as a workshop's
// deviations or a designer's play move them (docs/tolerance.md): each moved face stays a straight
// line; each vertex it shares goes to the intersection of its two faces' new lines; where two
// neighbouring faces are parallel (a straight face drawn as two edges) the vertex becomes a small
// step, one point on each line; an open wall's end slides square to its face.
#pragma once
#include <vector>

#include "geometry/shapes.hpp"

namespace vj {

struct FaceMove {
  std::size_t edge = 0;  // the edge from points[edge]
  double offset = 0.0;   // along the face's outward normal (out of the material: more material) [length]
  double turn = 0.0;     // counter-clockwise about `pivot`, after the offset [rad]
  Vec2 pivot;            // a point of the drawn face [length]
};

// The unit normal of edge e pointing out of the material: for a plate, away from its inside; for
// a thin wall, to its left. Zero for a zero-length edge.
Vec2 outward_normal(const Wall& w, std::size_t e);

// w with the faces moved; edges not named stay as drawn. Moves of one edge add up.
Wall moved_faces(const Wall& w, const std::vector<FaceMove>& moves);

}  // namespace vj
