// The stationary link from a DXF (CAD in, issue 13): a profile drawn in a designer's CAD tool,
// read through dxflib, so that `vjsynth eval contacts.json --walls-dxf profile.dxf` checks it.
//  - on one layer: LWPOLYLINEs (closed: a plate; open: a thin wall; bulges are arcs), LINEs and
//    ARCs, joined end to end (ends within 1e-9 of the drawing's size) into walls, a closed loop
//    making a plate;
//  - arcs (ARCs and bulges) flattened to chords within `chord_tol` of the arc (the chords lie
//    inside the arc's circle: the walls read are the drawn ones to within chord_tol);
//  - the unit from $INSUNITS (1 in, 4 mm, 5 cm, 6 m; 0 or absent: none);
//  - model space only: block definitions (BLOCKS) are drawn where INSERTs place them (full
//    transform, MINSERT arrays, nesting up to 16), paper-space entities are not read;
//  - ARCs, LWPOLYLINEs and POLYLINEs in their object coordinate system: extrusion (0, 0, -1), a
//    mirrored drawing, is applied; any other extrusion off the z axis is refused.
// The walls then go through the geometry file's checks (limits, repeated points, collinear
// vertices merged). InputError, naming the file, for anything else.
// Bounded before any work: the file is read within kMaxDxfFileBytes and scanned group by group
// (cad/dxf_pairs.hpp: counts, numbers, truncation); every point an arc would make counts against
// kMaxWallPoints before it is made; an ARC's angles are within +-1e6 degrees (its sweep is
// reduced with fmod, no loop); --chord-tol is within (0, 1e9]; chaining hashes the pieces' ends.
#pragma once
#include <string>
#include <vector>

#include "geometry/shapes.hpp"

namespace vj {

struct DxfWalls {
  std::vector<Wall> walls;
  std::string length_unit;    // "" when the file states none
  int entities = 0;           // LWPOLYLINEs, LINEs and ARCs read on the layer
  // What the drawing holds that was not read exactly: entities on the layer of types not read
  // (CIRCLE, SPLINE, INSERT, ...), and chains that do not close (read as thin walls). `eval`
  // prints each as a warning; `--strict` makes them errors (exit 2).
  std::vector<std::string> warnings;
};

DxfWalls read_walls_dxf(const std::string& path, const std::string& layer, double chord_tol);

constexpr double kMaxArcAngleDeg = 1e6;  // |start|, |end| of an ARC [deg]

// How many chords within `chord_tol` an arc of radius r and sweep s [rad] takes (capped at 1e15).
long arc_chord_count(double r, double s, double chord_tol);

// The points of an arc (center c, radius r, from angle a0 by sweep s, radians, counter-clockwise
// when s > 0) as chords within `chord_tol` of it, both ends included.
std::vector<Vec2> flatten_arc(Vec2 c, double r, double a0, double s, double chord_tol);

}  // namespace vj
