// Reachable undesired rotation (MODEL.md section 4, "Reachable rotation"): the psi-extent of the
// connected component, in (x, y, psi), of the feasible poses that contains the desired path,
// restricted to the window. The slice measure holds x fixed; a link that slides in x while it
// turns can reach more.
//
// Method: two certified bounds on a grid of columns x_i (over the window) and rows psi_j (0 is a
// row), with the y-direction exact.
//  - Lower bound, which cannot leak: nodes are the exact feasible y-intervals at (x_i, psi_j);
//    two nodes of neighbouring grid points (8-neighbourhood) are joined only by a move proved
//    feasible (a pure rotation by the exact arc test, or a straight move whose contact chords clear
//    every wall by r - tol + |a| dpsi^2 / 8: see link_slice.hpp). Every node reached from the
//    desired path is therefore truly reachable; a neck thinner than the grid is missed, which can
//    only make the bound smaller.
//  - Upper bound, which cannot miss: cells are the grid's rectangles [x_i, x_i+1] x [psi_j, psi_j+1];
//    each gets a superset of its feasible y (for each contact, the y blocked for EVERY (x, psi) in
//    the cell, which by the capsules' convexity is decided at the cell's two extreme vertical
//    lines; the contacts taken independently). A path out of the component's cells must cross a
//    face inside both cells' supersets, so a flood fill over overlapping cell-intervals contains the
//    whole component. Needs r > tol for every contact (point contacts have no capsule to bound).
// The true extent lies between the two; both converge as the grid is refined.
#pragma once
#include <optional>

#include "geometry/interval.hpp"
#include "objectives/joint.hpp"

namespace vj {

struct ReachOptions {
  double psi_limit = 0.7853981633974483;  // rotation at which the link counts as escaped [rad]
  int x_cells = 400;                      // grid columns over the window
  double dpsi = 8.726646259971648e-4;     // row height [rad] (0.05 degree)
  double tol_rel = 1e-10;                 // touching tolerance, relative to joint_scale()
  std::optional<Interval> window;         // overrides the joint's window
  long long max_nodes = 4000000;          // safety stop for either search; hitting it clears `complete`

  std::string invalid_reason() const;     // empty when valid
};

struct ReachResult {
  // Bounds on the component's largest psi (upwards, >= 0) and smallest psi (downwards, <= 0) [rad]:
  // up_lo <= true max <= up_hi and down_hi <= true min <= down_lo.
  double up_lo = 0.0, up_hi = 0.0, down_lo = 0.0, down_hi = 0.0;
  Pose up_pose, down_pose;         // reachable poses where up_lo and down_lo are attained (world)
  double translation_lo = 0.0;     // bounds on the largest |y - y_d(x)| in the component [length]
  double translation_hi = 0.0;
  bool escapes = false;            // certain: the lower-bound component reaches +-psi_limit
  bool may_escape = false;         // the upper bound reaches it (undetermined when !escapes)
  bool upper_available = true;     // false with point contacts: up_hi, down_hi are the limit then
  bool complete = true;            // false when max_nodes stopped a search
  Interval window;
  long long nodes = 0, cells = 0;  // work done by the two searches
  double seconds = 0.0;
};

ReachResult reachable_rotation(const Joint& j, const ReachOptions& opt = {});

// The two measures side by side. The slice component lies inside the reachable one and the slice
// continuation is itself certified, so the reachable lower bound is the larger of the grid's and
// the slice measure's.
struct RotationMeasures {
  double slice = 0.0;              // max undesired rotation, slice measure [rad]
  double reachable = 0.0;          // proved reachable: max(|psi|) of the lower bounds [rad]
  double reachable_upper = 0.0;    // certified upper bound [rad] (the limit when unavailable)
  Pose reachable_pose;             // where `reachable` is attained
  bool escapes = false, may_escape = false;
  double translation = 0.0, translation_upper = 0.0;  // reachable translation bounds [length]
};
struct Evaluation;
RotationMeasures combine_measures(const Joint& j, const Evaluation& slice, const ReachResult& reach);

}  // namespace vj
