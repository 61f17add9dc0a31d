#include "synth/joints/p1p1.hpp"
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

GeometryFile make_p1p1(int variation, const JointParams& p) {
  const double th = p.theta, r = p.radius, h = 0.5 * p.ch1;
  const Vec2 d{std::cos(th), std::sin(th)}, n{-std::sin(th), std::cos(th)}, ex{1.0, 0.0};
  // Walls must outrun the window; c3 is the farthest contact (at most ch1 (tan + 1) away).
  const Vec2 c3_bound{p.ch1 * (std::tan(th) + 1.0), 0.0};
  const double far = far_length({Contact{"bound", c3_bound, r}}, th, 50.0 * std::max(p.ch1, 1.0));
  GeometryFile g;
  Joint& j = g.joint;
  j.theta = th;
  // Top of the rail: y = h - r, then the line through (0, h) - r n at angle theta; bend K.
  const Vec2 top_theta = Vec2{0.0, h} - r * n;
  const Vec2 k = meet({-far, h - r}, ex, top_theta, d);
  const double far2 = far;  // along channel 2
  const Vec2 top_far = k + far2 * d;
  const Vec2 c1{0.0, h}, c2{0.0, -h};
  nlohmann::json extra = nlohmann::json::object();

  if (variation == 1) {
    const Vec2 c3 = c1 - p.ch1 * n;
    j.contacts = {{"c1", c1, r}, {"c2", c2, r}, {"c3", c3, r}};
    const Vec2 kb = meet({-far, -h + r}, ex, c3 + r * n, d);
    j.walls = {plate({{-far, h - r}, k, top_far, kb + far2 * d, kb, {-far, -h + r}})};
  } else if (variation == 2) {
    j.contacts = {{"c1", c1, r}, {"c2", c2, r}};
    if (!(p.ch1 * std::cos(th) > 2.0 * r))
      throw InputError({"P1P1 variation 2: the rail in channel 2 would have no thickness: expected ch1 cos(theta) > 2 radius"});
    const Vec2 kb = meet({-far, -h + r}, ex, c2 + r * n, d);
    j.walls = {plate({{-far, h - r}, k, top_far, kb + far2 * d, kb, {-far, -h + r}})};
  } else if (variation == 3) {
    // Walls for the radius r (the largest when each contact has its own); each contact then sits
    // where it touches its walls with its own radius: c1 on the bent top line, c2 under the first
    // bottom line, c3 under the first bottom line and the second one.
    const std::vector<double> rs = p.radii.empty() ? std::vector<double>(3, r) : p.radii;
    if (rs.size() != 3) throw InputError({"P1P1 variation 3: expected 3 radii (c1, c2, c3), got " + std::to_string(rs.size())});
    const Vec2 c3q{p.ch1 * std::tan(th), -h};  // c3's transition point for the radius r
    const Vec2 c1r = meet({0.0, h - r + rs[0]}, ex, Vec2{0.0, h} + (rs[0] - r) * n, d);
    const Vec2 c2r{0.0, -h + r - rs[1]};
    const Vec2 c3 = meet({0.0, -h + r - rs[2]}, ex, c3q + (r - rs[2]) * n, d);
    j.contacts = {{"c1", c1r, rs[0]}, {"c2", c2r, rs[1]}, {"c3", c3, rs[2]}};
    const double off1 = p.offset >= 0.0 ? p.offset : std::max(r * std::cos(th), clearance_offset(r, th));
    const double s0 = p.start_offset >= 0.0 ? p.start_offset : clearance_offset(r, th);
    std::vector<std::string> bad;
    if (!(p.ch1 * std::cos(th) > 2.0 * r)) bad.push_back("P1P1 variation 3: no room for c2 between the top line and its path in channel 2: expected ch1 cos(theta) > 2 radius");
    // The second bottom line's plate reaches up to the lower edge of c2's band (c2 - r2 n).
    const double strip2 = dot(c2r - c3q, n) - rs[1] - r;
    if (!(strip2 > 0.0)) bad.push_back("P1P1 variation 3: no room for the second bottom line's plate: expected ch1 tan(theta) sin(theta) > 2 radius");
    // Rail: channel 1 plus the strip under the top line in channel 2. Where the first bottom line
    // ends (e1), the rail's end face runs parallel to channel 2; it clears c2's swept band (upper
    // edge: the line through c2 + r n) exactly when the offset is at least r tan(theta/2).
    const Vec2 e1{-off1, -h + r};
    if (!(dot(top_theta - e1, n) > 0.0)) bad.push_back("P1P1 variation 3: the offset leaves no rail under the top line in channel 2");
    if (!bad.empty()) throw InputError(bad);
    j.walls.push_back(plate({{-far, h - r}, k, top_far, e1 + dot(top_far - e1, d) * d, e1, {-far, -h + r}}));
    // Second bottom line: its surface through c3 + r n, from s0 along it; its plate above it, up to
    // the lower edge of c2's band.
    j.walls.push_back(strip(c3 + rs[2] * n + s0 * d, d, far2, n, strip2));
    extra = {{"offset", off1}, {"start_offset", s0}, {"eq_6_1_offset", r * std::cos(th)},
             {"clearance_offset", clearance_offset(r, th)}};
  } else {
    throw InputError({"--variation: P1P1 has variations 1, 2, 3, got " + std::to_string(variation)});
  }
  j.window = default_window(j);
  nlohmann::json params = {{"theta_deg", degrees_shown(th)}, {"ch1", p.ch1}, {"radius", r}};
  if (!p.radii.empty()) params["radii"] = p.radii;
  params.update(extra);
  g.generator = {{"type", "P1P1"}, {"variation", variation}, {"parameters", params},
                 {"source", "thesis 5.2.1, Table 5.2, 6.2.1, Eq. 6.1, 6.4, 6.5"}};
  return g;
}


JointFamily p1p1_family() {
  JointFamily f;
  f.name = "P1P1";
  f.description = "two P1 pairs: contacts on a rail along x, then on a rail at theta (thesis 5.2.1, 6.2.1)";
  f.variations = {{1, false, "interference: c2 (or c3) meets the rail (figures 5.3, 5.4)"},
                  {2, false, "undesired rotation and translation in the second pair (figures 5.5, 5.6)"},
                  {3, true, "Table 5.2 coordinates; theta < 90"}};
  f.pair1_needs = 2;
  f.pair2_needs = 2;
  f.thesis.eq_6_1 = true;
  // Levels where every combination can be built (variation 3 needs ch1 cos(theta) > 2r).
  f.doe = {3, {{"radius", {0.05, 0.10, 0.15}}, {"theta_deg", {50.0, 60.0, 70.0}}}};
  f.make = [](int variation, const JointParams& p) { return make_p1p1(variation, p); };
  set_p1_first_synthesis(f, 3, 3, false);
  f.drawing_note = "a rail with a step: c1 rides its top, c2 and c3 its two bottom lines";
  return f;
}

}  // namespace vj
