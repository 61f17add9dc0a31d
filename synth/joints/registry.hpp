// The registry of joint families: every type vjsynth knows, in the order tables list them.
// The built-in families are registered in registry.cpp, one line each; a test or a plug-in adds
// its own with register_family (docs/architecture.md: "how to add a joint type").
#pragma once
#include <string>
#include <vector>

#include "synth/io/field_style.hpp"
#include "synth/joints/family.hpp"

namespace vj {

// Every family, in registration order. The pointers stay valid for the program's life.
std::vector<const JointFamily*> joint_families();
// The families synthesis builds (those with a design vector), in order.
std::vector<const JointFamily*> synthesizable_families();
// Their names joined for messages: "P1P1, P1P2, P2P2".
std::string synthesizable_names();

// The family called `name`, or nullptr.
const JointFamily* find_family(const std::string& name);
// The family called `name`; otherwise InputError "`field`: expected one of ..., got "name"".
const JointFamily& joint_family(const std::string& name, const std::string& field = "TYPE");

// Adds a family (a name not yet taken, a generator, at least one variation; a design vector
// needs params and constraints). Throws std::invalid_argument otherwise. Thread-safe.
const JointFamily& register_family(JointFamily family);

// One (family, variation) pair of the library, with the thesis's verdict on it.
struct JointVariant {
  std::string type;
  int variation = 1;
  bool thesis_valid = false;
  std::string thesis_reason;
  int pair1_needs = 0, pair2_needs = 0;
};
// Every variation of every family, in table order.
std::vector<JointVariant> joint_variants();

// What is wrong with a request for (type, variation, p), each problem naming the field as the
// caller's edge spells it (TYPE, --variation, --ch1, --theta for the CLI; type, variation, ch1,
// theta_deg for Python): an unknown type or variation, a width <= 0, theta outside (0, 90)
// degrees, a radius or radii < 0, and any length (widths, radii, offsets) beyond 1e6 in size (the
// generator itself refuses a radii list of the wrong length).
std::vector<std::string> joint_request_problems(const std::string& type, int variation, const JointParams& p,
                                                FieldStyle style);

// The generator of (type, variation); InputError for an unknown type or variation.
GeometryFile make_joint(const std::string& type, int variation, const JointParams& p);

// The largest length a generator takes (widths, radii, offsets): the plates reach about 60 times
// the channel widths, which then stay within the geometry file's +-1e9.
constexpr double kMaxGeneratorLength = 1e6;
// What the edges call (`vjsynth geometry`, Python Geometry.from_family): joint_request_problems,
// the generator, and check_generated, so that a joint they make always reads back.
GeometryFile make_checked_joint(const std::string& type, int variation, const JointParams& p, FieldStyle style);
// InputError when g does not pass the geometry file's own checks (coordinates, radii, counts).
void check_generated(const GeometryFile& g);

}  // namespace vj
