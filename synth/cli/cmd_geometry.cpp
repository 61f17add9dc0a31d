// `vjsynth geometry TYPE [parameters] -o FILE`: write a generated joint as a geometry file.
#include <algorithm>
#include "geometry/angles.hpp"
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "synth/io/atomic_file.hpp"
#include "synth/cli/commands.hpp"
#include "synth/io/input_error.hpp"
#include "synth/joints/contact_shapes.hpp"
#include "synth/joints/registry.hpp"
#include "synth/joints/pairs.hpp"

namespace vj::cli {

namespace {

struct GeometryArgs {
  std::string type, output;
  int variation = 1;
  double ch1 = 1.0, ch2 = 1.0, theta_deg = 76.0, length = 1.92, height = 1.45, clearance = 0.0;
  std::optional<double> clearance2;
  std::optional<double> radius, offset, start_offset;  // absent: the generator's default
  std::vector<std::string> shapes;  // --shape SPEC (every contact) or NAME=SPEC
  bool force = false;
};

int run_geometry(const GeometryArgs& a) {
  check_output_file(a.output, "-o", WritePolicy{a.force});
  std::string type = a.type;
  std::transform(type.begin(), type.end(), type.begin(), [](unsigned char ch) { return std::toupper(ch); });
  std::vector<std::string> problems;
  auto positive = [&problems](const char* name, double v) {
    if (!(v > 0.0 && v <= kMaxGeneratorLength))
      problems.push_back(std::string(name) + ": expected a number > 0 and at most 1e6, got " + std::to_string(v));
  };
  GeometryFile g;
  if (type == "P1" || type == "P2") {
    PairParams p;
    p.length = a.length;
    p.height = a.height;
    p.radius = a.radius.value_or(0.12);  // the thesis's .12 when not given
    p.clearance = a.clearance;
    if (a.clearance2) problems.push_back("--clearance2: the chapter 4 pairs have one channel; expected --clearance only");
    if (!(p.clearance >= 0.0 && p.clearance <= kMaxGeneratorLength))
      problems.push_back("--clearance: expected a play per side >= 0 and at most 1e6, got " + std::to_string(p.clearance));
    positive("--length", p.length);
    positive("--height", p.height);
    if (!(p.radius >= 0.0 && p.radius <= kMaxGeneratorLength))
      problems.push_back("--radius: expected a number >= 0 and at most 1e6, got " + std::to_string(p.radius));
    if (a.variation != 1) problems.push_back("--variation: " + type + " has one variation, expected 1, got " + std::to_string(a.variation));
    if (!problems.empty()) throw InputError(problems);
    g = type == "P1" ? make_p1_pair(p) : make_p2_pair(p);
    check_generated(g);
  } else {
    if (!find_family(type)) {  // the pairs are the CLI's too, so they are named here
      std::string names = "P1, P2";
      for (const JointFamily* f : joint_families()) names += ", " + f->name;
      throw InputError({"TYPE: expected one of " + names + ", got \"" + a.type + "\""});
    }
    JointParams p;
    p.ch1 = a.ch1;
    p.ch2 = a.ch2;
    p.theta = a.theta_deg * kDegToRad;
    p.radius = a.radius.value_or(0.1);  // A.2's .1 when not given
    p.clearance = a.clearance;
    p.clearance2 = a.clearance2;
    for (auto [name, v] : {std::pair{"--offset", a.offset}, std::pair{"--start-offset", a.start_offset}})
      if (v && !(*v >= 0.0)) problems.push_back(std::string(name) + ": expected a number >= 0, got " + std::to_string(*v));
    if (!problems.empty()) throw InputError(problems);
    p.offset = a.offset.value_or(-1.0);  // JointParams' own "the default"
    p.start_offset = a.start_offset.value_or(-1.0);
    g = make_shaped_joint(type, a.variation, p, a.shapes, FieldStyle::cli);
  }
  const std::string text = geometry_to_json(g).dump(2) + "\n";
  write_output(a.output, text, WritePolicy{a.force});
  return 0;
}
}  // namespace

void register_geometry(CLI::App& app, Action& action) {
  auto args = std::make_shared<GeometryArgs>();
  std::string names;
  for (const JointFamily* f : joint_families()) names += ", " + f->name;
  CLI::App* c = app.add_subcommand("geometry", "Write a generated joint (P1, P2" + names + ") as a geometry file");
  c->add_option("TYPE", args->type, "joint type: P1, P2 (thesis chapter 4 pairs)" + names)->required();
  c->add_option("--variation", args->variation, "variation number (default 1)");
  c->add_option("--ch1", args->ch1, "channel 1 width between contact-center lines (default 1)");
  c->add_option("--ch2", args->ch2, "channel 2 width (P2P2: along x; P1P2: across the slot) (default 1)");
  c->add_option("--theta", args->theta_deg, "translation angle [deg] (default 76, A.2's)");
  c->add_option("--radius", args->radius, "contact radius (default: .12 for pairs, .1 for joints)");
  c->add_option("--offset", args->offset, "P1P1 v3, P1P2: where the first pair's wall ends before the transition (default: max(r cos theta, r tan theta/2))");
  c->add_option("--start-offset", args->start_offset, "P1P1 v3, P1P2: where the second pair's wall starts, along it (default r tan theta/2)");
  c->add_option("--clearance", args->clearance, "play per side between each contact and its walls: the walls placed as for radius + clearance (default 0, zero play)");
  c->add_option("--clearance2", args->clearance2, "channel 2's play per side where it differs from channel 1's (--clearance): its faces, those along the second direction, moved back by the difference");
  c->add_option("--shape", args->shapes,
                 "a contact shape (repeatable): SPEC for every contact, or NAME=SPEC for one; SPEC is circle, capsule:length=L[,angle=DEG], "
                 "triangle:size=S[,angle=DEG], square:size=S[,angle=DEG] or polygon:X1,Y1;X2,Y2;... about the center, rounded by --radius; the "
                 "walls are placed so each shape touches the faces its circle would (docs/joints.md)");
  c->add_option("--length", args->length, "P1/P2: rectangle length (default 1.92)");
  c->add_option("--height", args->height, "P1/P2: rectangle height (default 1.45)");
  c->add_option("-o,--output", args->output, "output file (default: stdout)");
  add_force_flag(c, args->force);
  c->callback([&action, args] { action = [args] { return run_geometry(*args); }; });
}

}  // namespace vj::cli
