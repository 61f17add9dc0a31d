// Angle constants, one place for the whole project: radians inside, degrees at the edges.
#pragma once
#include <cmath>

namespace vj {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;
// The rotation at which the moving link counts as free, or escaped: 45 degrees (docs/model.md).
constexpr double kDefaultPsiLimit = kPi / 4;

// An angle [rad] brought into [0, 2 pi), with fmod (no loop over a value read from a file).
inline double wrap_0_2pi(double a) {
  a = std::fmod(a, 2.0 * kPi);
  return a < 0 ? a + 2.0 * kPi : a;
}

}  // namespace vj
