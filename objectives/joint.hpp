// A variable joint as the evaluator sees it: the stationary link's walls, the moving link's
// contacts, the translation angle and the x-window to analyse (MODEL.md sections 2 to 4).
#pragma once
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "geometry/interval.hpp"
#include "geometry/shapes.hpp"

namespace vj {

struct Joint {
  double theta = 0.0;               // translation angle of the second direction [rad], in (0, pi/2)
  std::vector<Wall> walls;          // world frame
  std::vector<Contact> contacts;    // moving frame (= world at q = 0)
  std::optional<Interval> window;   // x-range of the reference point to analyse [length]
};

// Desired path of the reference point (thesis section 5.1): y_d(x) = 0 for x <= 0,
// x tan(theta) for x > 0; psi = 0 throughout.
inline double desired_y(const Joint& j, double x) { return x <= 0.0 ? 0.0 : x * std::tan(j.theta); }

// The joint's length scale: the largest |a_i| + r_i, used to make tolerances relative.
inline double joint_scale(const Joint& j) {
  double s = 0.0;
  for (const Contact& c : j.contacts) s = std::max(s, norm(c.center) + bounding_radius(c.shape));
  return s > 0.0 ? s : 1.0;
}

// The largest contact's bounding radius [length]; 0 with point contacts only.
inline double largest_radius(const Joint& j) {
  double r = 0.0;
  for (const Contact& c : j.contacts) r = std::max(r, bounding_radius(c.shape));
  return r;
}

// The default x-window when the file gives none: every contact passes the transition, with a
// margin of two radii: x in [-(S + 2R), S + 2R], S the largest |a_i|, R the largest radius.
inline Interval default_window(const Joint& j) {
  double s = 0.0, r = 0.0;
  for (const Contact& c : j.contacts) {
    s = std::max(s, norm(c.center));
    r = std::max(r, bounding_radius(c.shape));
  }
  const double half = s + 2.0 * r > 0.0 ? s + 2.0 * r : 1.0;
  return {-half, half};
}

}  // namespace vj
