#include "synth/io/length_units.hpp"

namespace vj {

double mm_per_unit(const std::string& unit) {
  if (unit == "mm") return 1.0;
  if (unit == "cm") return 10.0;
  if (unit == "m") return 1000.0;
  if (unit == "in") return 25.4;
  return 0.0;
}

void scale_walls(std::vector<Wall>& walls, double k) {
  for (Wall& w : walls)
    for (Vec2& p : w.points) p = k * p;
}

Joint scaled_joint(Joint j, double k) {
  scale_walls(j.walls, k);
  for (Contact& c : j.contacts) {
    c.center = k * c.center;
    c.shape = scaled_shape(c.shape, k);
  }
  if (j.window) j.window = Interval{k * j.window->lo, k * j.window->hi};
  return j;
}

}  // namespace vj
