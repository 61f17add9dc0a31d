// Generated joints with contacts that are not circles (issue 24, item 3 in part): a generator
// builds the joint for circles that hold each shape (its bounding radius), then every wall face a
// contact touched is moved towards it until the shape touches it, so each shape keeps the circle's
// zero play across every face it rides on (its support in the face's normal: docs/joints.md,
// "Contacts that are not circles"). Whether the desired path stays clear elsewhere (at the
// transition, where a long shape meets the second channel's corner) is the evaluator's to say.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "geometry/contact_shape.hpp"
#include "synth/io/geometry_file.hpp"
#include "synth/joints/joint_params.hpp"
#include "synth/joints/registry.hpp"

namespace vj {

// A shape for a contact, as the CLI and Python name it: "circle"; "capsule:length=L[,angle=DEG]"
// (a segment of length L through the center, at angle DEG from x, default 0); "triangle:size=S
// [,angle=DEG]" (an equilateral triangle of side S about the center, one vertex at angle DEG + 90);
// "square:size=S[,angle=DEG]"; "crescent:size=S[,angle=DEG]" (width S, geometry/contact_shape.hpp);
// "polygon:X1,Y1;X2,Y2;..." (vertices about the center). Lengths in
// the joint's unit, angles in degrees. The rounding is the contact's radius. Returns the polygon
// (empty for a circle); `problem` says what is wrong, in words, otherwise.
std::vector<Vec2> shape_polygon_request(const std::string& text, std::string& problem);

// The joint `circles` (made for circles that hold every shape, with the play `plays` per side:
// channel 1's and channel 2's) with contact k given the shape polygons[k] rounded by roundings[k]
// (an empty polygon: the circle of that radius), and each face that a contact's circle touched
// (its center at the circle's radius plus a play from it) moved towards the contacts by the least
// of their circle's radius less their shape's reach towards it, so the play stays.
GeometryFile with_contact_shapes(const GeometryFile& circles, const std::vector<std::vector<Vec2>>& polygons,
                                 const std::vector<double>& roundings, std::vector<double> plays = {0.0});

// make_checked_joint with a shape per contact: each text is SPEC (every contact) or NAME=SPEC (one
// contact), in shape_polygon_request's words, rounded by p.radius. A bad text or a name the joint
// lacks is an InputError naming the option (--shape for the CLI, shapes[k] for Python), before
// anything is returned. No texts: the joint as make_checked_joint makes it.
GeometryFile make_shaped_joint(const std::string& type, int variation, JointParams p, const std::vector<std::string>& shapes,
                               FieldStyle style);

}  // namespace vj
