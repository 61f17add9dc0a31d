// `vjsynth export GEOMETRY --dxf FILE`: CAD-ready profiles of a geometry file.
#include <cstdio>
#include <memory>

#include "synth/cli/commands.hpp"
#include "synth/io/atomic_file.hpp"
#include "synth/output/dxf_export.hpp"
#include "synth/io/geometry_file.hpp"
#include "synth/io/input_error.hpp"

namespace vj::cli {

namespace {
struct ExportArgs {
  std::string file, dxf, units = "none";
};

int run_export(const ExportArgs& a) {
  const GeometryFile g = read_geometry_file(a.file);
  if (a.dxf.empty()) throw InputError({"--dxf: expected a file to write, got nothing"});
  check_output_file(a.dxf, "--dxf");
  export_dxf(g.joint, a.dxf, a.units == "mm");
  std::printf("wrote %s: %zu wall edges on STATIONARY_LINK, %zu pins on MOVING_LINK_PINS (units: %s)\n", a.dxf.c_str(),
              [&] { std::size_t n = 0; for (const Wall& w : g.joint.walls) n += w.edge_count(); return n; }(),
              g.joint.contacts.size(), a.units.c_str());
  return 0;
}
}  // namespace

void register_export(CLI::App& app, Action& action) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* c = app.add_subcommand("export", "Export a geometry file as CAD profiles (DXF: walls and pin circles on named layers)");
  c->add_option("GEOMETRY", args->file, "geometry file (JSON)")->required();
  c->add_option("--dxf", args->dxf, "DXF file to write")->required();
  c->add_option("--units", args->units, "the geometry's unit: mm (synthesized joints) or none (default)")
      ->check(CLI::IsMember({"mm", "none"}));
  c->callback([&action, args] { action = [args] { return run_export(*args); }; });
}

}  // namespace vj::cli
