// `vjsynth init [-o FILE]`: a starting spec to edit, each field explained by a comment key (a key
// starting with '_' is a comment to the spec reader). It is the default spec's joint, with the
// optimizer block left out so that its documented defaults apply.
#include <memory>

#include <nlohmann/json.hpp>

#include "synth/cli/commands.hpp"
#include "synth/io/atomic_file.hpp"
#include "synth/spec/spec.hpp"

namespace vj::cli {

namespace {

nlohmann::ordered_json starting_spec() {
  using J = nlohmann::ordered_json;
  const OptimizerSettings d;
  return J{
      {"_about", "a vjsynth spec (specs/README.md): edit the values, keep the units; keys starting with _ are comments"},
      {"name", "my_joint"},
      {"_name", "the output folder: out/<name>/"},
      {"units", {{"length", "mm"}, {"force", "N"}, {"stress", "MPa"}}},
      {"theta_deg", 60},
      {"_theta_deg", "the angle between the two directions of translation, 1 to 89 degrees"},
      {"types", {"P1P1", "P1P2", "P2P2"}},
      {"channels", {{"ch1", {{"min", 10}, {"max", 16}}}, {"ch2", {{"min", 8}, {"max", 24}}},
                    {"_about", "channel widths between contact-center lines [mm]: a number fixes one, min/max lets synthesis choose"}}},
      {"radius", {{"min", 0.5}, {"max", 2.5}}},
      {"_radius", "contact (pin) radius bounds [mm]; the loads set the smallest usable"},
      {"max_size", 60},
      {"_max_size", "largest extent of the moving link's contacts, radii included [mm]"},
      {"clearance", 0},
      {"_clearance", "optional: play per side between each pin and its walls [mm]; the walls are placed as for radius + clearance (0: zero play)"},
      {"contact_shape", {{"kind", "circle"}}},
      {"_contact_shape", "optional: the pins' shape, every pin alike: circle, or capsule, triangle, square or crescent with a size [mm] (a number, or "
                         "min/max for synthesis to choose) and angle_deg, or polygon with vertices [[x, y], ...] about the pin's center, each "
                         "coordinate a number or min/max; each rounded by the radius (docs/joints.md). contact_shapes: {\"c1\": {...}} gives "
                         "contacts their own (specs/README.md)"},
      {"loads", J::array({J{{"name", "push across"}, {"force", {0, -400}}, {"moment", 0}, {"point", {0, 0}}},
                          J{{"name", "twist"}, {"force", {0, 150}}, {"moment", 1500}, {"point", {2, 0}}}})},
      {"_loads", "load cases on the moving link: force [N] in the world frame, moment [N mm], point [mm] in the moving frame"},
      {"materials", {{"pin", {{"E", 210000}, {"nu", 0.3}, {"allowable_pressure", 1500}, {"allowable_shear", 250}}},
                     {"link", {{"E", 200000}, {"nu", 0.29}, {"allowable_pressure", 1200}}},
                     {"_about", "E [MPa], Poisson's ratio, allowable Hertz pressure and pin shear [MPa]"}}},
      {"thickness", 6},
      {"_thickness", "plate thickness, the contacts' length [mm]"},
      {"_optimizer", "optional; left out, it is {\"algorithm\": \"" + d.algorithm + "\", \"max_evaluations\": " +
                         std::to_string(d.max_evaluations) + ", \"tolerance\": 0.0001, \"seed\": " + std::to_string(d.seed) + "}"}};
}

}  // namespace

void register_init(CLI::App& app, Action& action) {
  auto out = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  CLI::App* c = app.add_subcommand("init", "Write a starting spec to edit, every field explained");
  c->add_option("-o,--output", *out, "spec file to write (default: stdout); an existing file is kept unless --force");
  add_force_flag(c, *force);
  c->callback([&action, out, force] {
    action = [out, force] {
      const WritePolicy policy{*force, true};  // a spec is the user's own: never replaced without --force
      check_output_file(*out, "-o", policy);
      write_output(*out, starting_spec().dump(2) + "\n", policy);
      return 0;
    };
  });
}

}  // namespace vj::cli
