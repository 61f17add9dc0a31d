#include "synth/joints/library.hpp"

#include "synth/io/input_error.hpp"
#include "synth/joints/p1p1.hpp"
#include "synth/joints/p1p2.hpp"
#include "synth/joints/p2p2.hpp"

namespace vj {

const std::vector<JointVariant>& joint_variants() {
  static const std::vector<JointVariant> v = {
      {"P1P1", 1, false, "interference: c2 (or c3) meets the rail (figures 5.3, 5.4)", 2, 2},
      {"P1P1", 2, false, "undesired rotation and translation in the second pair (figures 5.5, 5.6)", 2, 2},
      {"P1P1", 3, true, "Table 5.2 coordinates; theta < 90", 2, 2},
      {"P1P2", 1, false, "interference: c2 meets the stationary link (figure 5.8)", 2, 3},
      {"P1P2", 2, true, "Table 5.3 coordinates; theta < 90", 2, 3},
      {"P2P1", 1, false, "P1P2 variation 1 reversed", 3, 2},
      {"P2P1", 2, true, "P1P2 variation 2 reversed", 3, 2},
      {"P2P2", 1, true, "Table 5.4 coordinates; Eq. 5.1; theta < 90", 3, 3},
  };
  return v;
}

GeometryFile make_joint(const std::string& type, int variation, const JointParams& p) {
  if (type == "P1P1") return make_p1p1(variation, p);
  if (type == "P1P2") return make_p1p2(variation, p);
  if (type == "P2P1") return make_p2p1(variation, p);
  if (type == "P2P2") {
    if (variation != 1) throw InputError({"--variation: P2P2 has one variation, expected 1, got " + std::to_string(variation)});
    P2P2Params q;
    q.ch1 = p.ch1;
    q.ch2 = p.ch2;
    q.theta = p.theta;
    q.radius = p.radius;
    q.radii = p.radii;
    return make_p2p2(q);
  }
  throw InputError({"TYPE: expected one of P1, P2, P1P1, P1P2, P2P1, P2P2, got \"" + type + "\""});
}

}  // namespace vj
