// The synthesis spec (specs/README.md): what a designer asks of a joint. Units are fixed:
// lengths in mm, forces in N, moments in N mm, stresses and moduli in MPa, angles in degrees at
// this edge (radians inside). Reading validates all of it before any work (InputError: every
// problem with its JSON path, value and what was expected).
#pragma once
#include <optional>
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry/vec2.hpp"

namespace vj {

// The spec's limits (README, "Limits"): lengths [mm] and the translation angle [deg].
constexpr double kMinSpecLength = 1e-3, kMaxSpecLength = 1e5;
constexpr double kMinSpecThetaDeg = 1.0, kMaxSpecThetaDeg = 89.0;
// Synthesis's size (README, "Limits"): each load case is analysed at every rating, so with the
// evaluations they set what one synth or compare costs; past these the command's work limit
// (objectives/work_meter.hpp) would stop it anyway.
constexpr long long kMaxSpecEvaluations = 20000;
constexpr std::size_t kMaxSpecLoadCases = 64;

struct Range {
  double lo = 0.0, hi = 0.0;  // a fixed value has lo == hi
  bool fixed() const { return lo == hi; }
};

struct LoadCase {
  std::string name;
  Vec2 force;          // on the moving link, world frame [N]
  double moment = 0.0; // about the application point, counter-clockwise [N mm]
  Vec2 point;          // application point, moving frame [mm]
};

struct Material {
  double E = 0.0;                   // Young's modulus [MPa]
  double nu = 0.0;                  // Poisson's ratio [-]
  double allowable_pressure = 0.0;  // allowable Hertz contact pressure [MPa]
  double allowable_shear = 0.0;     // allowable shear stress [MPa] (pins only; 0 = not given)
};

struct OptimizerSettings {
  std::string algorithm = "auto";  // a strategy name (synth/optimize/optimizer.hpp: strategy_names())
  int max_evaluations = 300;       // objective evaluations per joint type, both chains and stages together
  double tolerance = 1e-4;         // relative tolerance on the design vector for the local stage
  unsigned seed = 1;               // the global stage's random seed
};

// A contact's shape (docs/model.md section 3): "circle" (the default) or a rounded polygon, rounded
// by the contact's radius, of a family: "capsule" (a segment of length `size` at `angle_deg` from
// x), "triangle" (equilateral, side `size`), "square" (side `size`), "crescent" (width `size`, an
// outer half circle and an inner arc of half its height: not convex), or "polygon", its
// `vertices` about the center each with x and y fixed or searched. A range that is not fixed is
// searched by synthesis with the rest of the design.
struct ContactShapeSpec {
  std::string kind = "circle";
  Range size;                                  // [mm]; not for "circle" or "polygon"
  double angle_deg = 0.0;                      // the shape turned counter-clockwise [deg]
  std::vector<std::array<Range, 2>> vertices;  // "polygon": x and y of each vertex about the center [mm]
};

struct Spec {
  std::string source;               // the file (or "spec" from Python) messages name
  std::string name;                 // output folder name
  double theta = 0.0;               // translation angle [rad]
  std::vector<std::string> types;   // joint families synthesis builds (synth/joints/registry.hpp)
  Range ch1, ch2;                   // channel widths between contact-center lines [mm]
  Range radius;                     // contact radius bounds [mm]
  double max_size = 0.0;            // largest extent of the moving link's contacts, radii included [mm]
  double clearance = 0.0;           // play per side between each contact and its walls [mm]; optional, 0: zero play
  std::optional<double> clearance2; // channel 2's, where the spec gives the channels apart [mm]
  ContactShapeSpec contact_shape;   // optional: every contact's shape, circles by default
  // Optional: a contact's own shape in place of contact_shape, by its name ("c2": contact 2 of
  // every type; each named contact exists in every type the spec asks for).
  std::vector<std::pair<std::string, ContactShapeSpec>> contact_shapes;
  // The shape of contact k (0 is c1): its own, or contact_shape.
  const ContactShapeSpec& shape_of(int k) const {
    for (const auto& [name, c] : contact_shapes)
      if (name == "c" + std::to_string(k + 1)) return c;
    return contact_shape;
  }
  // Some contact is not a circle.
  bool has_shapes() const {
    if (contact_shape.kind != "circle") return true;
    for (const auto& nc : contact_shapes)
      if (nc.second.kind != "circle") return true;
    return false;
  }
  std::vector<LoadCase> loads;
  Material pin, link;
  double thickness = 0.0;           // plate thickness = contact length [mm]
  OptimizerSettings optimizer;      // optional in the file: each field left out takes its default
  // Optional: the requests of analyses (synth/analysis/analysis.hpp) by their spec key, as written
  // ("tolerances": docs/tolerance.md); each is an object here, its contents checked by the
  // analysis against each type's design before any work (synth/search/spec_analyses.hpp).
  nlohmann::json analysis_requests = nlohmann::json::object();
  std::vector<std::string> defaults_used;  // "optimizer.seed = 1", ...: the defaults this spec took
};

// Read and checked by synth/spec_file/read_spec.hpp (parse_spec, read_spec_file), a layer above
// the joint families: this header is the spec's data alone, which the families design from.

}  // namespace vj
