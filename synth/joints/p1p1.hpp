// P1P1 variable joints (thesis section 5.2.1, Table 5.2, figures 5.3 to 5.7; circular contacts
// section 6.2.1, Eq. 6.1, 6.4, 6.5, figures 6.1, 6.2). Channel 1 is a rail between the
// contact-center lines y = +-ch1/2; contacts ride outside it (c1 on top, c2 underneath).
// Walls are the center lines moved by r toward the material, built as solid plates.
//
// Variation 1 (fig. 5.3, 5.4): c1 = (0, ch1/2), c2 = (0, -ch1/2) and c3 = c1 + ch1 (sin, -cos),
//   perpendicular to the second direction at the same rail width; one solid rail whose top bends at
//   c1's transition point and whose bottom bends where it meets c3's line. Invalid: c3 sits inside
//   the rail in channel 1 and c2 runs into it after the transition (interference). Table 5.1 lists 2
//   contacts for this variation; the text and figure 5.3 describe three, which is what is built.
// Variation 2 (fig. 5.5, 5.6): c1, c2 only; the rail's top and bottom both bend at x = 0 and the
//   rail goes on at angle theta. Invalid: c1-c2 is not perpendicular to the second rail, so the link
//   turns and slides there (under-constrained).
// Variation 3 (fig. 5.7, Table 5.2): c1 = (0, ch1/2), c2 = (0, -ch1/2), c3 = (ch1 tan, -ch1/2).
//   c1 rides on the top line, which bends at its transition point; c2 under the first bottom line,
//   which ends `offset` short of the transition (Eq. 6.1); c3 under a second bottom line at angle
//   theta through c3's transition point, starting `start_offset` along it. c1-c3 is perpendicular
//   to the second line, at distance ch1 / cos(theta) (Eq. 6.4 read as w1/w2 = cos(theta)); the step
//   between the bottom lines' transition points is ch1 tan = w2 sin(theta) (Eq. 6.5). In channel 2
//   the material left of c2's path is a strip under the top line, and the material of the second
//   bottom line a strip above it: c2 runs between them. ch2 is not used (Eq. 6.4 fixes it).
//   Default offsets: max(Eq. 6.1's r cos(theta), r tan(theta/2)) and r tan(theta/2), the smallest
//   that keep c2 and c3 clear of the wall ends (docs/joints.md).
#pragma once
#include "synth/joints/family.hpp"

namespace vj {

GeometryFile make_p1p1(int variation, const JointParams& p);


// The family: variations 1 to 3; synthesis builds variation 3.
JointFamily p1p1_family();

}  // namespace vj
