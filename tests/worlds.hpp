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

}  // namespace vj::test
