#include "synth/joints/p1p2.hpp"
#include "synth/io/number_text.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <cmath>

#include "synth/io/input_error.hpp"
#include "synth/joints/plates.hpp"
#include "synth/joints/p1_first.hpp"

namespace vj {

namespace {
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
  // Walls for the radius r (the largest when each contact has its own, so the span L above is
  // conservative); each contact sits where it touches its walls with its own radius.
  const std::vector<double> rs = p.radii.empty() ? std::vector<double>(5, r) : p.radii;
  if (rs.size() != 5) throw InputError({"P1P2: expected 5 radii (c1 .. c5), got " + std::to_string(rs.size())});
  const Vec2 c2ref{0.0, -h};
  const Vec2 right_surface = c2ref - r * n;  // the slot's right wall, through c2's foot, along d
  const Vec2 c1{0.0, h - r + rs[0]}, c2{0.0, -h + r - rs[1]};
  // c3 rides on the rail's top (y = h - r) in channel 1 and on the right wall in channel 2.
  const Vec2 c3 = meet({0.0, h - r + rs[2]}, {1.0, 0.0}, right_surface + rs[2] * n, d);
  const double s3 = dot(c3 - right_surface, d);
  const Vec2 c4 = right_surface + rs[3] * n + (s3 + span) * d;
  const Vec2 left_surface = right_surface + (w2 + 2.0 * r) * n;
  const Vec2 c5 = left_surface - rs[4] * n + (s3 + 0.5 * span) * d;
  j.contacts = {{"c1", c1, rs[0]}, {"c2", c2, rs[1]}, {"c3", c3, rs[2]}, {"c4", c4, rs[3]}, {"c5", c5, rs[4]}};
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
  // Right wall of the slot: from c2's foot on, plate toward -n.
  j.walls.push_back(strip(right_surface, d, far, -1.0 * n, far));
  // Left wall: from c5's foot plus s0 along it, plate toward +n.
  j.walls.push_back(strip(c5 + rs[4] * n + s0 * d, d, far, n, far));
  j.window = default_window(j);
  g.generator = {{"type", "P1P2"}, {"variation", variation},
                 {"parameters", {{"theta_deg", degrees_shown(th)}, {"ch1", p.ch1}, {"ch2", p.ch2}, {"radius", r},
                                 {"offset", off}, {"start_offset", s0}, {"p2_span", span}, {"radii", rs}}},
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


JointFamily p1p2_family() {
  JointFamily f;
  f.name = "P1P2";
  f.description = "a P1 pair on a rail along x, then a P2 pair in a slot at theta (thesis 5.2.2, 6.2.2)";
  f.variations = {{1, false, "interference: c2 meets the stationary link (figure 5.8)"},
                  {2, true, "Table 5.3 coordinates; theta < 90"}};
  f.pair1_needs = 2;
  f.pair2_needs = 3;
  f.thesis.eq_6_1 = true;
  f.make = [](int variation, const JointParams& p) { return make_p1p2(variation, p); };
  set_p1_first_synthesis(f, 2, 5, true);
  f.drawing_note = "a rail, then a slot between two strips at theta";
  return f;
}

JointFamily p2p1_family() {
  JointFamily f;
  f.name = "P2P1";
  f.description = "a P2 pair in a slot, then a P1 pair on a rail: P1P2 run backwards (thesis 5.2.2)";
  f.variations = {{1, false, "P1P2 variation 1 reversed"}, {2, true, "P1P2 variation 2 reversed"}};
  f.pair1_needs = 3;
  f.pair2_needs = 2;
  f.thesis.eq_6_1 = false;  // studied on P1P2, whose walls these are, run backwards
  f.make = [](int variation, const JointParams& p) { return make_p2p1(variation, p); };
  f.drawing_note = "a slot, then a rail: P1P2 run backwards";
  return f;
}

}  // namespace vj
