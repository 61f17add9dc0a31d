// Solid plates for the generators: every wall a generator makes is a closed polygon (a plate),
// so that a contact touching it has one side to be on (see geometry/shapes.hpp).
#pragma once
#include <initializer_list>

#include "geometry/shapes.hpp"

namespace vj {

// Consecutive repeated corners (a zero offset can make two coincide) are dropped.
inline Wall plate(std::initializer_list<Vec2> outline) {
  Wall w{{}, true};
  for (Vec2 p : outline)
    if (w.points.empty() || norm(p - w.points.back()) > 1e-12) w.points.push_back(p);
  if (w.points.size() > 1 && norm(w.points.front() - w.points.back()) <= 1e-12) w.points.pop_back();
  return w;
}

// The strip from `start` along unit direction d for `length`, `thickness` toward unit normal m.
inline Wall strip(Vec2 start, Vec2 d, double length, Vec2 m, double thickness) {
  return plate({start, start + length * d, start + length * d + thickness * m, start + thickness * m});
}

}  // namespace vj
