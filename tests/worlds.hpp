// Shared test worlds: small joints whose answers are known in closed form.
#pragma once
#include <cmath>

#include "geometry/angles.hpp"
#include "objectives/joint.hpp"
#include "synth/joints/joint_params.hpp"

namespace vj::test {

using vj::kPi;
constexpr double kDeg = kDegToRad;

// A P2P2's parameters at the default spec's scale [mm]: theta 60 deg, ch1 12, ch2 15, radius 1.2.
inline JointParams mm_p2p2() {
  JointParams p;
  p.theta = 60.0 * kDeg;
  p.radius = 1.2;
  p.ch1 = 12.0;
  p.ch2 = 15.0;
  return p;
}

// A straight slot between two solid plates at y = +-h (long along x), theta irrelevant.
inline Joint slot(double h, double length = 40.0) {
  Joint j;
  j.theta = kPi / 4;
  const double L = 0.5 * length, far = 10.0;
  j.walls = {Wall{{{-L, h}, {L, h}, {L, h + far}, {-L, h + far}}, true},
             Wall{{{-L, -h - far}, {L, -h - far}, {L, -h}, {-L, -h}}, true}};
  j.window = Interval{-1.0, 0.0};
  return j;
}

// Two contacts of radius r at (+-d/2, 0) in the slot |y| <= h: psi_max = asin(2 (h - r) / d).
inline Joint two_contacts_in_slot(double d, double h, double r) {
  Joint j = slot(h);
  j.contacts = {{"left", {-0.5 * d, 0.0}, r}, {"right", {0.5 * d, 0.0}, r}};
  return j;
}

// The same walls with every edge cut into `pieces` collinear pieces (issue 10's test of input size:
// the geometry does not change, so neither may the answer).
inline Joint cut_into_collinear_pieces(Joint j, int pieces) {
  for (Wall& w : j.walls) {
    Wall cut{{}, w.closed};
    for (std::size_t e = 0; e < w.edge_count(); ++e)
      for (int k = 0; k < pieces; ++k)
        cut.points.push_back(w.edge_start(e) + (static_cast<double>(k) / pieces) * (w.edge_end(e) - w.edge_start(e)));
    if (!w.closed) cut.points.push_back(w.points.back());
    w = cut;
  }
  return j;
}

// Two contacts A = (0, 0) and B = (1, 0) of radius r in a slot with little play (surfaces at
// y = +-(r + slot_play)),
// with a vertical slit in the ceiling at x = xs, 2(r + play) wide, whose top surface is at
// y = H + r. At fixed x, B can only swing on its arc about A, which leaves the slit's axis at
// second order, so the slice measure's psi_plus sees only what the mouth's play allows. Sliding in x as it
// turns, B rises straight up the slit while A stays in the slot: sin(psi) = H (to within the
// slot's play), the reachable rotation is asin(H); with A up the slit and B in the slot, -asin(H).
// (With no play at all the second motion keeps B exactly on a line while the link turns: a set of
// measure zero that no finite-margin certificate can follow, so the lower bound would miss it;
// the upper bound still holds it. docs/evaluator.md, "Reachable rotation".)
inline Joint slit_joint(double r, double play, double slot_play, double H, double xs) {
  Joint j;
  j.theta = kPi / 4;
  const double L = 20.0, w = r + play, f = r + slot_play;
  j.walls = {Wall{{{-L, -f - 5.0}, {L, -f - 5.0}, {L, -f}, {-L, -f}}, true},            // floor
             Wall{{{-L, f}, {xs - w, f}, {xs - w, f + 5.0}, {-L, f + 5.0}}, true},      // ceiling left of the slit
             Wall{{{xs + w, f}, {L, f}, {L, f + 5.0}, {xs + w, f + 5.0}}, true},        // ceiling right of it
             Wall{{{xs - w, H + r}, {xs + w, H + r}, {xs + w, f + 5.0}, {xs - w, f + 5.0}}, true}};  // slit top
  j.contacts = {{"A", {0.0, 0.0}, r}, {"B", {1.0, 0.0}, r}};
  j.window = Interval{xs - 2.0, xs + 0.5};  // x < 0 throughout; B and then A pass under the slit
  return j;
}
}  // namespace vj::test
