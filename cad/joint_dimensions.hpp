// The dimensions a shop drawing of the joint needs, measured on the joint as the evaluator sees
// it (pose q = 0, world frame, the geometry's length unit):
//  - each pin's diameter (circular pins of radius > 0);
//  - the width of each channel a pin runs in, once per channel: from the foot of the pin's center
//    on the nearest wall edge that has one inside it, square to that edge through the center, to
//    the first wall beyond, when that wall is parallel (a channel). A pin touching both walls
//    (P1) gives 2 r; a P2 pair's pins each touch one wall of a wider channel, whose width this
//    is. Nearer edges that do not face a parallel wall (a corner, the other channel) are passed
//    over; none within `reach`, no width.
// The CAD export writes them as DIMENSION entities with their drawn geometry (cad/dxf_write).
#pragma once
#include <string>
#include <vector>

#include "objectives/joint.hpp"

namespace vj {

struct JointDimension {
  enum class Kind { pin_diameter, channel_width };
  Kind kind = Kind::pin_diameter;
  std::string contact;  // the pin it belongs to
  Vec2 a, b;            // the two measured points (world frame at q = 0) [length]
  double value = 0.0;   // |b - a| [length]
};

std::vector<JointDimension> joint_dimensions(const Joint& j, double reach);

}  // namespace vj
