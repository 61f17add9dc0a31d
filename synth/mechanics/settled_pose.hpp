// Where the moving link comes to rest under a load at a point of its path (docs/model.md
// section 7). Where the link is held (its slice at x is the desired pose alone), it bears the load
// there. Where it is free to move at fixed x (it turns, or shifts, before any contact bears), it
// moves until the contacts stop it: quasi-statically, to the pose of its slice's component that
// the load drives it to, the one where the load's work is largest,
//     W(y, psi) = g_y y + g_psi psi,
// g_y the load's force across the path (the actuator takes the part along it) resolved onto the
// slice's y, g_psi its moment about the reference point. There the contacts' normals balance the
// load (that point's normal cone holds (g_y, g_psi)), and the equilibrium is solved at it.
//
// Before, such a pose was skipped. A design loose enough to turn at every pose but one had its
// loads checked at that one pose: on specs/default.json the best P1P1 designs the search found
// (2.65 deg) turned 0.23 deg in channel 1 and had 24 of 25 poses skipped, and their feasible set
// was a set of thin bands (issue 27).
//
// The component's two ends are found by the evaluator's certified continuation in psi
// (objectives/rotation_extent.hpp, to 1e-9 rad), and it is sampled evenly between them, each
// sample continued from the one before. W's largest sample is refined by a golden section between
// its neighbours, each trial taking the slice's interval nearest the neighbours'. A model's
// approximation, not a certificate: a component whose shape changes between samples (a room
// opening between two of them) can be followed into the wrong room, and a W with two peaks within
// one sample's step is resolved to one. A settled pose within 1e-5 rad (and 1e-5 of the joint's
// size) of the desired one is a second-order hold's creep, and the desired pose is kept
// (settled_pose.cpp).
#pragma once
#include <string>
#include <vector>

#include "geometry/interval.hpp"
#include "objectives/joint.hpp"

namespace vj {

struct SettledPose {
  Pose pose;                 // where the link rests [length, rad]
  bool moved = false;        // false: the link is held at the desired pose
  bool unbounded = false;    // the load drives the link past the rotation limit or off along y
  std::string why;           // when unbounded: one sentence
};

// The link's free component at x of its path, followed in psi from the desired pose.
struct FreeComponent {
  double x = 0.0;
  double tol = 0.0;              // the slice's touching tolerance [length]
  bool desired_feasible = true;  // the desired pose is a pose of the slice
  bool held = true;              // the component is the desired pose alone (to the tolerance)
  bool reaches_up = false;       // it reaches psi = +psi_limit
  bool reaches_down = false;     // it reaches psi = -psi_limit
  struct Sample {
    double psi = 0.0;            // [rad]
    std::vector<Interval> rooms; // the component's y-intervals at psi [length]
    double lo = 0.0, hi = 0.0;   // their lowest and highest y [length]
  };
  std::vector<Sample> samples;   // increasing psi, both ends included
};

// The component at x. tol: the slice's touching tolerance [length]; expected_turn: about how far
// the link turns there (a profile's psi_plus or -psi_minus nearby) [rad], 0 when not known: the
// continuation's first step (it only sets the pace; the ends are found either way).
FreeComponent free_component(const Joint& j, double x, double tol, double psi_limit, double expected_turn = 0.0);

// Where the load (force in the world frame, moment counter-clockwise, acting at `point` of the
// moving frame) takes the link from its desired pose at x, within component c.
SettledPose settled_pose(const Joint& j, const FreeComponent& c, Vec2 force, double moment, Vec2 point);

}  // namespace vj
