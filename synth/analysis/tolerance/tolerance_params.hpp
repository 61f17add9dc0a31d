// The dimensions of a joint that manufacturing varies (issue 22, item 2), named, and the joint
// made with given deviations of them. Four kinds:
//   <contact>.x, <contact>.y    a pin's center in the moving frame            [length]
//   <contact>.radius            a pin's radius (half its drawn diameter)      [length]
//   wall<i>.face<k>.offset      a working face of the stationary link moved along its normal,
//                               positive into the free space (more material)  [length]
//   wall<i>.face<k>.angle       the same face turned about the middle of its working stretch,
//                               counter-clockwise                             [rad]
// A working face is an edge of the walls that some contact comes within its radius plus a tenth
// of the joint's size of, along the desired path over the window: the faces the pins run on and
// the ones beside them. The other edges (the plates' far outlines) stay as drawn.
// Indices are the geometry file's, from 0: wall i is walls[i], face k the edge from points[k].
#pragma once
#include <string>
#include <vector>

#include "objectives/joint.hpp"

namespace vj {

enum class ToleranceKind { position, radius, offset, angle };

// "position", "radius", "offset", "angle": the kind's name in the `bands` object.
std::string kind_name(ToleranceKind k);

struct WorkingFace {
  std::size_t wall = 0, face = 0;
  Vec2 pivot;           // the middle of the face's working stretch, world frame [length]
  double length = 0.0;  // that stretch's length [length]: the leg ISO 2768 classes the angle by
};

struct ToleranceParameter {
  std::string name;
  ToleranceKind kind = ToleranceKind::position;
  std::size_t contact = 0;  // position, radius
  int axis = 0;             // position: 0 x, 1 y
  WorkingFace face;         // offset, angle
  double nominal = 0.0;     // the value as drawn: a coordinate, radius, 0 (offset) or the face's direction [length or rad]
  double size = 0.0;        // the dimension a general-tolerance class is looked up by [length]
  double band = 0.0;        // plus/minus this [length, or rad for an angle]; 0: held exact
  std::string band_from;    // where the band came from: "class m", "bands.position", "parameters"
};

// The faces of j within reach of its contacts (above), in wall then edge order.
std::vector<WorkingFace> working_faces(const Joint& j);

// Every parameter of j, bands 0: per contact x, y and (circles) radius, then per working face
// offset and angle.
std::vector<ToleranceParameter> tolerance_parameters(const Joint& j);

// j made with parameter p[i] off by deviation[i] (same units as the band). Faces are moved or
// turned as lines and each vertex they share put on the new lines' intersection; where two
// neighbouring faces are parallel (a straight face split in two) the vertex becomes a small step,
// one point on each line.
Joint perturbed_joint(const Joint& j, const std::vector<ToleranceParameter>& p, const std::vector<double>& deviation);

}  // namespace vj
