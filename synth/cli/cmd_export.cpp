// `vjsynth export GEOMETRY --dxf FILE`: CAD-ready profiles of a geometry file.
#include <algorithm>
#include <cstdio>
#include <memory>

#include "synth/cli/commands.hpp"
#include "synth/io/atomic_file.hpp"
#include "cad/dxf_write.hpp"
#include "cad/joint_dimensions.hpp"
#include "synth/io/geometry_file.hpp"
#include "synth/io/input_error.hpp"
#include "synth/io/length_units.hpp"

namespace vj::cli {

namespace {
struct ExportArgs {
  std::string file, dxf, units = "file", poses;
  bool force = false;
};

int run_export(const ExportArgs& a) {
  GeometryFile g = read_geometry_file(a.file);
  if (a.dxf.empty()) throw InputError({"--dxf: expected a file to write, got nothing"});
  check_output_file(a.dxf, "--dxf", WritePolicy{a.force});
  // The file's own unit unless --units says otherwise: for a file that states none, the unit its
  // numbers are in ("none": unitless); for one that states a unit, the unit to convert to.
  const std::string unit = a.units == "file" ? g.length_unit : a.units == "none" ? "" : a.units;
  if (a.units == "none" && !g.length_unit.empty())
    throw InputError({"--units: " + a.file + " states its lengths in " + g.length_unit +
                      ", got --units none; expected a unit to convert to (mm, cm, m, in) or no --units"});
  std::vector<Pose> poses;  // on the desired path, psi = 0, --poses in the geometry file's unit
  if (!a.poses.empty())
    for (double x : parse_number_list(a.poses, "--poses")) poses.push_back(Pose{x, desired_y(g.joint, x), 0.0});
  const double k = !g.length_unit.empty() && unit != g.length_unit ? mm_per_unit(g.length_unit) / mm_per_unit(unit) : 1.0;
  if (k != 1.0) {
    g.joint = scaled_joint(g.joint, k);
    for (Pose& q : poses) q = Pose{k * q.x, k * q.y, q.psi};
    std::printf("lengths converted from %s to %s, times %.12g\n", g.length_unit.c_str(), unit.c_str(), k);
  }
  export_dxf(g.joint, a.dxf, unit, poses, WritePolicy{a.force});
  const Box box = cad_box(g.joint);
  const std::size_t dims = joint_dimensions(g.joint, std::max(box.x.width(), box.y.width())).size();
  const bool arcs = any_arcs(g.joint.walls);  // a wall with arcs is written whole (cad/dxf_write.cpp)
  std::printf("wrote %s: %zu walls as polylines on STATIONARY_LINK, clipped to x in [%.4g, %.4g], y in [%.4g, %.4g]%s; %zu pins "
              "on MOVING_LINK_PINS; the link's body outline on MOVING_LINK; %zu dimensions on DIMENSIONS%s (units: %s)\n",
              a.dxf.c_str(), g.joint.walls.size(), box.x.lo, box.x.hi, box.y.lo, box.y.hi,
              arcs ? " (those with arcs whole, their arcs as bulges)" : "", g.joint.contacts.size(), dims,
              poses.empty() ? "" : ("; both at " + std::to_string(poses.size()) + " poses on MOVING_LINK_POSES").c_str(),
              unit.empty() ? "none" : unit.c_str());
  return 0;
}
}  // namespace

void register_export(CLI::App& app, Action& action) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* c = app.add_subcommand("export", "Export a geometry file as CAD profiles (DXF: walls and pin circles on named layers)");
  c->add_option("GEOMETRY", args->file, "geometry file (JSON)")->required();
  c->add_option("--dxf", args->dxf, "DXF file to write")->required();
  c->add_option("--poses", args->poses, "also draw the link at these reference-point x along the desired path, comma-separated, "
                                        "on layer MOVING_LINK_POSES");
  c->add_option("--units", args->units, "the DXF's length unit: for a file that states none, the unit its numbers are in (mm, cm, m, in or "
                                        "none); for a file that states one, the unit to convert to (default: the file's own; synthesized "
                                        "joints are in mm)")
      ->check(CLI::IsMember({"file", "mm", "cm", "m", "in", "none"}));
  add_force_flag(c, args->force);
  c->callback([&action, args] { action = [args] { return run_export(*args); }; });
}

}  // namespace vj::cli
