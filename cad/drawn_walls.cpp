#include "cad/drawn_walls.hpp"

#include <algorithm>
#include <cstdio>

#include "geometry/distance.hpp"
#include "synth/io/input_error.hpp"
#include "synth/io/length_units.hpp"

namespace vj {

DrawnWalls walls_from_dxf(const GeometryFile& g, const std::string& path, const DrawnWallsOptions& opt) {
  DxfReadOptions ro;
  ro.layer = opt.layer;
  ro.chord_tol = opt.chord_tol.value_or(1e-4 * joint_scale(g.joint));
  ro.join_tol = opt.join_tol.value_or(1e-5 * joint_scale(g.joint));
  ro.unit = g.length_unit;
  // Arcs read exactly against circles (geometry/wall_piece.hpp); a shaped contact reads chords.
  ro.arcs = std::all_of(g.joint.contacts.begin(), g.joint.contacts.end(), [](const Contact& c) { return as_circle(c.shape).has_value(); });
  DxfWalls d = read_walls_dxf(path, ro);
  DrawnWalls out;
  out.geometry = g;
  // Units: converted when both state one; a drawing that states none is read in the geometry's
  // unit, and says so.
  if (!d.length_unit.empty() && !g.length_unit.empty() && d.length_unit != g.length_unit) {
    out.factor = mm_per_unit(d.length_unit) / mm_per_unit(g.length_unit);
    scale_walls(d.walls, out.factor);
    char b[300];
    std::snprintf(b, sizeof b, "%s: walls converted from %s ($INSUNITS) to %s (the geometry's unit), times %.12g", path.c_str(),
                  d.length_unit.c_str(), g.length_unit.c_str(), out.factor);
    out.notes.push_back(b);
  } else if (d.length_unit.empty() && !g.length_unit.empty()) {
    d.warnings.push_back(path + ": states no length unit ($INSUNITS 0 or absent); its numbers are read as " + g.length_unit +
                         ", the geometry's unit");
  }
  if (out.geometry.length_unit.empty()) out.geometry.length_unit = d.length_unit;
  // A contact inside a loop that lies inside a plate (a pin in a cut-out): the plate's hole is not
  // modelled, and the pin would read as inside solid material.
  for (const auto& [inner, outer] : d.inner_loops)
    for (const Contact& c : g.joint.contacts)
      if (point_in_polygon(c.center, d.walls[inner]))
        throw InputError({path + ": contact " + c.name + " sits inside a closed loop on layer \"" + opt.layer +
                          "\" that lies inside another (a cut-out in a plate); expected the contacts outside every plate: vjsynth "
                          "does not model holes in plates (draw the channel open to the plate's edge, or the plate as the loops "
                          "around it)"});
  if (opt.strict && !d.warnings.empty()) {
    std::vector<std::string> p;
    for (const std::string& w : d.warnings) p.push_back(w + " (strict)");
    throw InputError(p);
  }
  out.geometry.joint.walls = std::move(d.walls);
  out.geometry.joint.wall_index.reset();
  out.warnings = std::move(d.warnings);
  out.notes.insert(out.notes.end(), d.notes.begin(), d.notes.end());
  out.deviation = out.factor * d.deviation;
  out.largest_gap = out.factor * d.largest_gap;
  out.chord_tol = out.factor * d.chord_tol;
  out.join_tol = out.factor * d.join_tol;
  out.entities = d.entities;
  return out;
}

nlohmann::json drawn_walls_json(const DrawnWalls& d) {
  return {{"notes", d.notes},          {"deviation", d.deviation}, {"largest_gap_joined", d.largest_gap},
          {"chord_tol", d.chord_tol}, {"join_tol", d.join_tol},   {"entities", d.entities}};
}

}  // namespace vj
