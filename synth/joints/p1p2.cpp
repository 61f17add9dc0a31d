#include "synth/joints/p1p2.hpp"

#include <algorithm>
#include <cmath>

#include "synth/input_error.hpp"
#include "synth/joints/plates.hpp"

namespace vj {

namespace {
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
}

GeometryFile make_p1p2(int variation, const JointParams& p) {
  if (variation != 1 && variation != 2)
    throw InputError({"--variation: P1P2 has variations 1 and 2, got " + std::to_string(variation)});
  const double th = p.theta, r = p.radius, h = 0.5 * p.ch1, w2 = p.ch2;
  const Vec2 d{std::cos(th), std::sin(th)}, n{-std::sin(th), std::cos(th)};
  const double span = (w2 * std::cos(th) - 2.0 * r) / std::sin(th);  // L, see the header
  if (!(span > 0.0))
    throw InputError({"P1P2: no room for the P2 contacts under the left wall's start: expected ch2 cos(theta) > 2 radius"});
  GeometryFile g;
  Joint& j = g.joint;
  j.theta = th;
  const Vec2 c1{0.0, h}, c2{0.0, -h};
  const Vec2 c3 = c2 + (2.0 * h / std::sin(th)) * d;  // on the right line, at height h
  const Vec2 c4 = c3 + span * d, c5 = c3 + (0.5 * span) * d + w2 * n;
  j.contacts = {{"c1", c1, r}, {"c2", c2, r}, {"c3", c3, r}, {"c4", c4, r}, {"c5", c5, r}};
  const double far = far_length(j.contacts, th, 50.0 * std::max({p.ch1, p.ch2, 1.0}));

  const double off = p.offset >= 0.0 ? p.offset : std::max(r * std::cos(th), clearance_offset(r, th));
  const double s0 = p.start_offset >= 0.0 ? p.start_offset : clearance_offset(r, th);
  const double x_end = -off;
  if (variation == 2) {
    // The bottom's transition point lined up with the top's along channel 2: the rail's end face
    // runs from the bottom's end parallel to channel 2; it clears c2's swept band (upper edge: the
    // line through c2 + r n) exactly when the offset is at least r tan(theta/2).
    const Vec2 e1{x_end, -h + r};
    const Vec2 t1 = meet({0.0, h - r}, {1.0, 0.0}, e1, d);
    j.walls.push_back(plate({{-far, -h + r}, e1, t1, {-far, h - r}}));
  } else {
    const double run = (2.0 * h - 2.0 * r) / std::tan(th);  // end face parallel to channel 2
    j.walls.push_back(plate({{-far, -h + r}, {x_end + run, -h + r}, {x_end, h - r}, {-far, h - r}}));
  }
  // Right wall of the slot: surface through c2 - r n, from c2's foot on, plate toward -n.
  j.walls.push_back(strip(c2 - r * n, d, far, -1.0 * n, far));
  // Left wall: surface through c5 + r n, from s0 along it, plate toward +n.
  j.walls.push_back(strip(c5 + r * n + s0 * d, d, far, n, far));
  j.window = default_window(j);
  g.generator = {{"type", "P1P2"}, {"variation", variation},
                 {"parameters", {{"theta_deg", th * kRadToDeg}, {"ch1", p.ch1}, {"ch2", p.ch2}, {"radius", r},
                                 {"offset", off}, {"start_offset", s0}, {"p2_span", span}}},
                 {"source", "thesis 5.2.2, 6.2.2; layout derived (Table 5.3 is corrupt in the extraction)"}};
  return g;
}

GeometryFile make_p2p1(int variation, const JointParams& p) {
  GeometryFile g = make_p1p2(variation, p);
  const double th = p.theta;
  // New axes: x' along -d (down channel 2), y' along (-sin, cos) mirrored: see the header.
  const Vec2 ex{-std::cos(th), -std::sin(th)}, ey{-std::sin(th), std::cos(th)};
  auto map = [&](Vec2 v) { return Vec2{dot(v, ex), dot(v, ey)}; };
  for (Wall& w : g.joint.walls) {
    for (Vec2& v : w.points) v = map(v);
    std::reverse(w.points.begin(), w.points.end());  // a mirror flips orientation; keep it tidy
  }
  for (Contact& c : g.joint.contacts) c.center = map(c.center);
  g.joint.window = default_window(g.joint);
  g.generator["type"] = "P2P1";
  g.generator["source"] = "P1P2 run backwards (thesis 5.2.2: 'simply the reverse of each other')";
  return g;
}

}  // namespace vj
