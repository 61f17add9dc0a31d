// Random star-shaped polygons about the origin, for the shape tests: n vertices at sorted random
// angles, each at a random distance in [lo, hi]. Simple while the origin lies inside; callers check
// with rounded_polygon_problem and draw again.
#pragma once
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "geometry/angles.hpp"
#include "geometry/vec2.hpp"

namespace vj::test {

inline std::vector<Vec2> random_star(std::mt19937& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<double> ang;
  for (int k = 0; k < n; ++k) ang.push_back(2.0 * kPi * U(rng));
  std::sort(ang.begin(), ang.end());
  std::vector<Vec2> pts;
  for (int k = 0; k < n; ++k) {
    const double rad = lo + (hi - lo) * U(rng);
    pts.push_back({rad * std::cos(ang[k]), rad * std::sin(ang[k])});
  }
  return pts;
}

}  // namespace vj::test
