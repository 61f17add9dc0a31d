// The prismatic higher pairs of thesis chapter 4 (after Slaboch), as vjsynth joints.
// Thesis section 4.1: a rectangle 1.92 x 1.45 and circles of radius .12; P1 circles at
// (0, +-.845), P2 circles at (-.4, .6), (.4, .6), (0, -.6). The thesis lets the rectangle move;
// only relative motion matters (section 4.1), so here the circles are the moving link's contacts
// and the rectangle is the stationary link:
//  - P1: a rail, the closed rectangle [-L/2, L/2] x [-H/2, H/2], contacts outside it;
//  - P2: a slot of height H between two closed plates, contacts inside it.
// A pair is not a variable joint: its window lies in x <= 0, where the desired path is y = 0,
// and theta (45 degrees, recorded) plays no part.
#pragma once
#include "synth/io/geometry_file.hpp"

namespace vj {

struct PairParams {
  double length = 1.92;  // rectangle length along x [length]
  double height = 1.45;  // rectangle height (P1: rail thickness; P2: slot height) [length]
  double radius = 0.12;  // contact radius [length]
  double clearance = 0.0;  // play per side added between the contacts and the walls [length] (issue 22)
};

GeometryFile make_p1_pair(const PairParams& p = {});
GeometryFile make_p2_pair(const PairParams& p = {});

}  // namespace vj
