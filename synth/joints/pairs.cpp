#include "synth/joints/pairs.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <cmath>

namespace vj {

namespace {

Wall rectangle(double x0, double y0, double x1, double y1) {
  return Wall{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, true};
}

nlohmann::json params_json(const char* type, const PairParams& p) {
  return {{"type", type}, {"variation", 1},
          {"parameters", {{"length", p.length}, {"height", p.height}, {"radius", p.radius}, {"clearance", p.clearance}}},
          {"source", "thesis section 4.1"}};
}

// Engaged window: every contact stays over the rectangle, x in [-(L/2 - m), 0].
Interval pair_window(const Joint& j, double length) {
  double m = 0.0;
  for (const Contact& c : j.contacts) m = std::max(m, std::fabs(c.center.x) + bounding_radius(c.shape));
  return {-(0.5 * length - m), 0.0};
}
}  // namespace

GeometryFile make_p1_pair(const PairParams& p) {
  GeometryFile g;
  g.joint.theta = kPi / 4;
  g.joint.walls = {rectangle(-0.5 * p.length, -0.5 * p.height, 0.5 * p.length, 0.5 * p.height)};
  // Contacts touch the rail: centers at +-(H/2 + r); the thesis's .845 = 1.45/2 + .12. With a
  // clearance c they stand c off it.
  const double yc = 0.5 * p.height + p.radius + p.clearance;
  g.joint.contacts = {{"c1", {0.0, yc}, p.radius}, {"c2", {0.0, -yc}, p.radius}};
  g.joint.window = pair_window(g.joint, p.length);
  g.generator = params_json("P1", p);
  return g;
}

GeometryFile make_p2_pair(const PairParams& p) {
  GeometryFile g;
  g.joint.theta = kPi / 4;
  // The slot's walls at +-(H/2 + c): a clearance c opens the slot by c a side.
  const double h = 0.5 * p.height + p.clearance, far = 10.0 * std::max(p.length, p.height);
  g.joint.walls = {rectangle(-0.5 * p.length, h, 0.5 * p.length, h + far),
                   rectangle(-0.5 * p.length, -h - far, 0.5 * p.length, -h)};
  // The thesis's centers (-.4, .6), (.4, .6), (0, -.6), scaled with the slot: .6 = (1.45/2 - .125)
  // would leave .005 of play per side; the thesis's numbers are kept as given.
  g.joint.contacts = {{"c1", {-0.4, 0.6}, p.radius}, {"c2", {0.4, 0.6}, p.radius}, {"c3", {0.0, -0.6}, p.radius}};
  g.joint.window = pair_window(g.joint, p.length);
  g.generator = params_json("P2", p);
  return g;
}

}  // namespace vj
