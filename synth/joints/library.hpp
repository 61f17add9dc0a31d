// The joint-type library: every type and variation the thesis names, by name, with what the
// thesis says of it (Tables 5.1, 5.5, 6.1), so that classification can compare.
#pragma once
#include <string>
#include <vector>

#include "synth/io/geometry_file.hpp"
#include "synth/joints/joint_params.hpp"

namespace vj {

struct JointVariant {
  std::string type;       // "P1P1", "P1P2", "P2P1", "P2P2"
  int variation = 1;
  bool thesis_valid = false;  // Tables 5.1, 5.5 (point) and 6.1 (circular): the same verdicts
  std::string thesis_reason;  // why the thesis finds it invalid, or its constraints
  int pair1_needs = 0, pair2_needs = 0;  // contacts a P1 (2) or P2 (3) pair needs
};

const std::vector<JointVariant>& joint_variants();

// The generator for (type, variation); throws InputError for an unknown one.
GeometryFile make_joint(const std::string& type, int variation, const JointParams& p);

}  // namespace vj
