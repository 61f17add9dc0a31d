// The stationary link from a DXF (CAD in, issue 13): a profile drawn in a designer's CAD tool,
// read through dxflib, so that `vjsynth eval contacts.json --walls-dxf profile.dxf` checks it.
//  - on one layer: LWPOLYLINEs (closed: a plate; open: a thin wall; bulges are arcs), LINEs,
//    ARCs, CIRCLEs, ELLIPSEs and SPLINEs (by control points, any degree, rational or not), joined
//    end to end (ends within the join tolerance) into walls, a closed loop making a plate;
//  - curves within `chord_tol` of the curve, a certified two-sided distance, as arcs
//    (DxfReadOptions::arcs; cad/curve_arcs.hpp) or chords (cad/curve_flatten.hpp), reported with
//    the largest gap joined as DxfWalls::deviation;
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
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cad/curve_flatten.hpp"

#include "geometry/shapes.hpp"

namespace vj {

struct DxfWalls {
  std::vector<Wall> walls;
  std::string length_unit;    // "" when the file states none
  int entities = 0;           // entities read on the layer (after INSERTs are drawn)
  // What the drawing holds that was not read exactly: entities on the layer of types not read
  // (in model space and in the blocks INSERTs draw), splines given by fit points only, and chains
  // that do not close (read as thin walls). `eval` prints each as a warning; `--strict` makes them
  // errors (exit 2).
  std::vector<std::string> warnings;
  // What was read as it is, said: loops inside other loops (holes in plates), read as solid.
  std::vector<std::string> notes;
  // (inner, outer): closed walls whose first point lies inside another closed wall (indices into
  // `walls`). `eval` refuses a contact inside one: a plate's hole is not modelled.
  std::vector<std::pair<std::size_t, std::size_t>> inner_loops;
  // How close the walls read are to the walls drawn, in the drawing's unit: every point of one
  // within `deviation` of the other (the curves' certified chord distance, cad/curve_flatten.hpp,
  // and the largest gap joined), so an evaluation with every contact grown and then shrunk by it
  // brackets the drawing's own answer (docs/cad.md).
  double deviation = 0.0;
  double largest_gap = 0.0;   // the largest distance between two ends joined
  double chord_tol = 0.0;     // the tolerances used, in the drawing's unit
  double join_tol = 0.0;
};

struct DxfReadOptions {
  std::string layer = "STATIONARY_LINK";
  double chord_tol = 1e-4;            // largest distance of a curve from its chords, in `unit`
  std::optional<double> join_tol;     // ends closer than this are joined, in `unit`; none: 1e-9 of the drawing's extent
  std::string unit;                   // the tolerances' unit (the geometry's); "": the drawing's own
  // Circular arcs (ARC, CIRCLE, bulges) kept as arcs, read exactly (geometry/wall_piece.hpp), and
  // ellipses and splines made certified arcs within chord_tol (cad/curve_arcs.hpp), where their
  // placement keeps circles circles; false: every curve flattened to chords within chord_tol (for
  // contacts that are not circles, which the evaluator reads against straight edges only).
  bool arcs = false;
};

DxfWalls read_walls_dxf(const std::string& path, const DxfReadOptions& opt);
// The same with chord_tol in the drawing's unit and the default join tolerance.
DxfWalls read_walls_dxf(const std::string& path, const std::string& layer, double chord_tol);

constexpr double kMaxArcAngleDeg = 1e6;  // |start|, |end| of an ARC [deg] (and an ELLIPSE's parameters [rad])

}  // namespace vj
