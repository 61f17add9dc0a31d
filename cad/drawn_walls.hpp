// A geometry's stationary link replaced by a designer's drawing: what `vjsynth eval --walls-dxf`
// and Python's Geometry.with_walls_from_dxf share. The drawing is read within the tolerances
// (lengths of the geometry, defaults relative to the joint's size), its walls converted to the
// geometry's unit when both state one, a contact inside a cut-out refused, and --strict's rule
// applied: every warning an error. InputError, naming the file, for anything wrong, before any
// evaluation.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cad/dxf_read.hpp"
#include "synth/io/geometry_file.hpp"

namespace vj {

struct DrawnWallsOptions {
  std::string layer = "STATIONARY_LINK";
  std::optional<double> chord_tol;  // in the geometry's unit; none: 1e-4 of the joint's size
  std::optional<double> join_tol;   // in the geometry's unit; none: 1e-5 of the joint's size
  bool strict = false;              // every warning about the drawing an error
};

struct DrawnWalls {
  GeometryFile geometry;             // the geometry with the drawing's walls, in its unit
  std::vector<std::string> warnings; // what the drawing held that was not read exactly
  std::vector<std::string> notes;    // what was read as it is, said (and the unit conversion)
  double factor = 1.0;               // drawing lengths times this = the geometry's
  double deviation = 0.0;            // walls read within this of the walls drawn [the geometry's unit]
  double largest_gap = 0.0, chord_tol = 0.0, join_tol = 0.0;  // [the geometry's unit]
  int entities = 0;
};

DrawnWalls walls_from_dxf(const GeometryFile& g, const std::string& dxf_path, const DrawnWallsOptions& opt);

// How the drawing was read, as `eval --json`'s walls_dxf and Python's report give it: notes,
// deviation, largest_gap_joined, chord_tol, join_tol (lengths in the geometry's unit), entities.
nlohmann::json drawn_walls_json(const DrawnWalls& d);

}  // namespace vj
