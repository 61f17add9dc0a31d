// Parameters shared by the joint generators, and small construction helpers.
// Lengths in the joint's unit; angles in radians. A negative offset means "the default"
// (each generator documents its default and where it comes from).
#pragma once
#include <cmath>
#include <algorithm>
#include <string>
#include <optional>
#include <vector>

#include "geometry/shapes.hpp"

#include "geometry/vec2.hpp"

namespace vj {

struct JointParams {
  double theta = 1.3089969389957472;  // translation angle [rad] (75 degrees, the thesis's text)
  double ch1 = 1.0;                   // channel 1 width between contact-center lines [length]
  double ch2 = 1.0;                   // channel 2 width between contact-center lines [length]
  double radius = 0.0;                // contact radius [length]; 0 = point contacts (chapter 5)
  double offset = -1.0;               // stationary-link offset at the first pair's end [length] (Eq. 6.1)
  double start_offset = -1.0;         // where the second pair's wall starts, along it [length]
  std::vector<double> radii;          // P2P2 only: a radius per contact (c1..c4); empty: all = radius
  // Play per side between each contact and its walls [length] (issue 22): the walls are placed as
  // for contacts of radius + clearance, the contacts keep their radius. 0: zero play (the thesis's).
  double clearance = 0.0;
  // Play per side in channel 2 alone, where it differs [length]: the faces along the second
  // direction moved back by clearance2 - clearance after the walls are placed (geometry/face_moves).
  // None: clearance in both channels.
  std::optional<double> clearance2;
  bool has_play() const { return clearance != 0.0 || (clearance2 && *clearance2 != 0.0); }
  // The contacts' shapes when they are not circles (issue 24): polygons about their centers, each
  // rounded by its contact's radius; the walls are placed so each shape touches the faces its
  // circle would (synth/joints/contact_shapes.hpp). Empty: circles; one polygon: every contact's;
  // else one per contact (an empty one: that contact a circle).
  std::vector<std::vector<Vec2>> contact_polygons;
};

// How far a generator's walls must run so that, over the default window, the link never leaves
// them: the window reaches S + 2R from the transition (S the largest |a|, R the largest radius),
// which along channel 2 is (S + 2R) / cos(theta); twice that, plus every contact's reach, plus
// `base`.
inline double far_length(const std::vector<Contact>& contacts, double theta, double base) {
  double s = 0.0, r = 0.0;
  for (const Contact& c : contacts) {
    s = std::max(s, norm(c.center));
    r = std::max(r, bounding_radius(c.shape));
  }
  const double reach = s + 2.0 * r;
  return base + 2.0 * reach / std::cos(theta) + 2.0 * reach + s;
}

// Intersection of the lines p + s d and q + t e (not parallel).
inline Vec2 meet(Vec2 p, Vec2 d, Vec2 q, Vec2 e) {
  const double s = cross(q - p, e) / cross(d, e);
  return p + s * d;
}

// The smallest end offset that keeps a contact of radius r clear of a wall end it leaves at
// angle theta: r tan(theta / 2) (derived in docs/joints.md; compare Eq. 6.1's r cos(theta)).
inline double clearance_offset(double r, double theta) { return r * std::tan(0.5 * theta); }

}  // namespace vj
