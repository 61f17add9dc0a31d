// CAD-ready profiles, through dxflib, in the geometry's own unit, which $INSUNITS states
// (`length_unit`: "mm", "cm", "m", "in"; "" writes 0, unitless). Layers, each with its colour
// (ACI 7 adapts to the CAD program's background):
//  - STATIONARY_LINK (7): each plate (closed wall) as a closed LWPOLYLINE, each thin wall as open
//    ones, clipped to cad_box() (the walls run far past the joint, so the evaluator never sees their
//    ends; CAD gets them around the joint only);
//  - MOVING_LINK_PINS (1, red): the pins as CIRCLEs at pose q = 0 (a point contact as a POINT);
//  - MOVING_LINK (4, cyan): the link's body, the pins' convex hull grown round by twice the
//    largest radius (cad/link_outline.hpp), a closed LWPOLYLINE whose corners are arcs (bulges);
//  - DIMENSIONS (3, green): each pin's diameter and each channel's width (cad/joint_dimensions.hpp)
//    as DIMENSION entities, each with the block that draws it, text a fiftieth of the drawing;
//  - MOVING_LINK_POSES (8), only when poses are given: the pins and the body at each of them (for
//    checking clearances along the path in CAD).
// The same joint gives the same bytes; export_dxf writes them with write_file_atomic.
#pragma once
#include <string>
#include <vector>

#include "geometry/clip.hpp"
#include "objectives/joint.hpp"
#include "synth/io/atomic_file.hpp"

namespace vj {

std::string dxf_text(const Joint& j, const std::string& length_unit, const std::vector<Pose>& poses = {});
void export_dxf(const Joint& j, const std::string& path, const std::string& length_unit, const std::vector<Pose>& poses = {},
                WritePolicy policy = {});

// The region CAD gets: every pin, at the poses x = window.lo, 0 and window.hi on the desired path
// (the path is straight between them), grown by a margin of a quarter of that region's larger
// side, and at least two of the largest radii.
Box cad_box(const Joint& j);

// What a DXF file holds, read back through dxflib (for tests and checks).
struct DxfContent {
  struct Line { std::string layer; Vec2 a, b; };
  struct Circle { std::string layer; Vec2 center; double radius; };
  struct Polyline { std::string layer; std::vector<Vec2> points; bool closed = false; };
  std::vector<std::string> layers;
  std::vector<Line> lines;
  std::vector<Circle> circles;
  std::vector<Polyline> polylines;
};
DxfContent read_dxf(const std::string& path);

}  // namespace vj
