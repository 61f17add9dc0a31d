#include "synth/joints/p2p2.hpp"
#include "synth/io/number_text.hpp"

#include "geometry/angles.hpp"
#include "synth/io/input_error.hpp"
#include "synth/joints/joint_params.hpp"
#include "synth/joints/thesis_constraints.hpp"

#include <algorithm>
#include <cmath>

namespace vj {

GeometryFile make_p2p2(const JointParams& p) {
  GeometryFile g;
  Joint& j = g.joint;
  j.theta = p.theta;
  const double s = std::sin(p.theta), c = std::cos(p.theta), r = p.radius;
  const Vec2 d{c, s};  // direction of channel 2
  const Vec2 in_left{s, -c}, in_right{-s, c};  // into the channel from its left and right walls
  // Wall surfaces: the center lines for radius r (ch1, ch2 apart) moved out by r.
  const double y_top = 0.5 * p.ch1 + r, y_bot = -0.5 * p.ch1 - r;
  const Vec2 left_on{-0.5 * p.ch2 - r * s, r * c}, right_on{0.5 * p.ch2 + r * s, -r * c};
  // Each contact touches its two walls: its center is where the lines r_i inside them cross.
  // With every r_i = r these are A.2's centers; a contact of its own radius keeps zero play too.
  if (!p.radii.empty() && p.radii.size() != 4)
    throw InputError({"P2P2: expected 4 radii (c1..c4), got " + std::to_string(p.radii.size())});
  std::vector<double> radii = p.radii.empty() ? std::vector<double>(4, r) : p.radii;
  auto at = [&](double y_line, Vec2 wall_on, Vec2 inward, double ri) {
    return meet({0.0, y_line}, {1.0, 0.0}, wall_on + ri * inward, d);
  };
  j.contacts = {{"c1", at(y_bot + radii[0], left_on, in_left, radii[0]), radii[0]},
                {"c2", at(y_top - radii[1], left_on, in_left, radii[1]), radii[1]},
                {"c3", at(y_top - radii[2], right_on, in_right, radii[2]), radii[2]},
                {"c4", at(y_bot + radii[3], right_on, in_right, radii[3]), radii[3]}};

  // Far enough to outrun the path over the default window, even at steep angles.
  const double far = far_length(j.contacts, p.theta, 50.0 * std::max({p.ch1, p.ch2, 1.0}));
  // Upper-left plate: the top wall meets the left wall at the convex corner W.
  const Vec2 w = left_on + ((y_top - left_on.y) / s) * d;
  const Vec2 w_far = w + (far / s) * d;
  j.walls.push_back(Wall{{{-far, y_top}, w, w_far, {-far, w_far.y}}, true});
  // Lower-right plate: the bottom wall meets the right wall at the concave corner V.
  const Vec2 v = right_on + ((y_bot - right_on.y) / s) * d;
  const Vec2 v_far = v + (far / s) * d;
  j.walls.push_back(Wall{{{-far, y_bot}, v, v_far, {v_far.x + far, v_far.y}, {v_far.x + far, y_bot - far},
                          {-far, y_bot - far}}, true});
  j.window = default_window(j);
  g.generator = {{"type", "P2P2"}, {"variation", 1},
                 {"parameters", {{"ch1", p.ch1}, {"ch2", p.ch2}, {"theta_deg", degrees_shown(p.theta)},
                                 {"radius", p.radius}, {"radii", radii}}},
                 {"source", "thesis Table 5.4 (A.2's form), section 6.2.3, Appendix A.2"}};
  return g;
}

JointFamily p2p2_family() {
  JointFamily f;
  f.name = "P2P2";
  f.description = "two P2 pairs: contacts in a slot along x, then in a slot at theta (thesis 5.2.3, 6.2.3)";
  f.variations = {{1, true, "Table 5.4 coordinates; Eq. 5.1; theta < 90"}};
  f.pair1_needs = 3;
  f.pair2_needs = 3;
  f.thesis.eq_5_1 = true;
  f.doe = {1, {{"radius", {0.05, 0.10, 0.15}}, {"theta_deg", {60.0, 70.0, 80.0}}, {"ratio", {0.75, 1.0, 1.25}}}};
  f.make = [](int, const JointParams& p) { return make_p2p2(p); };
  f.synthesis_variation = 1;
  f.synthesis_contacts = 4;
  // ch1 mid-range; ch2 at Eq. 5.1's bound with margin (ch2 = 1.25 ch1 cot(theta)); a radius per
  // contact from the start (the walls placed for the largest), nominal at the spec's minimum.
  f.design = [](const Spec& s) {
    std::vector<DesignVariable> v;
    // The nominal channels: ch1 at the middle of its range and ch2 = 1.25 ch1 / tan(theta), a
    // ratio inside Eq. 5.1's and channel 2's interval (sin(2 theta)/2, tan(theta)) for theta above
    // 26.6 deg. Where ch2's range clips that, ch1 moves instead so the ratio stays inside: the
    // search starts from a design meeting both where the box has one (feasibility first; with
    // ch2 clipped at 19.8 mm at 30 deg, 20 evaluations found no design meeting Eq. 5.1).
    const double lo = 0.5 * std::sin(2.0 * s.theta), hi = std::tan(s.theta);
    const double ratio = 0.8 * hi > lo ? 0.8 * hi : 0.5 * (lo + hi);
    double ch1 = 0.5 * (s.ch1.lo + s.ch1.hi);
    const double ch2 = std::clamp(ch1 / ratio, s.ch2.lo, s.ch2.hi);
    if (!(ch1 / ch2 > lo && ch1 / ch2 < hi)) ch1 = std::clamp(ratio * ch2, s.ch1.lo, s.ch1.hi);
    add_if_free(v, DesignKind::ch1, s.ch1, ch1);
    add_if_free(v, DesignKind::ch2, s.ch2, ch2);
    if (!s.radius.fixed())
      for (int c = 0; c < 4; ++c) v.push_back({DesignKind::contact_radius, c, s.radius.lo, s.radius.hi, s.radius.lo});
    return v;
  };
  f.params = [](const Spec& s, const std::vector<DesignVariable>& v, const std::vector<double>& x) {
    return design_point(s, v, x, 4).params;
  };
  f.constraints = [](const Spec&, const JointParams& p) {
    return std::vector<ConstraintCheck>{eq_5_1_check(p), channel_2_check(p)};
  };
  // Over the spec's box ch1/ch2 takes exactly [ch1.lo / ch2.hi, ch1.hi / ch2.lo] (the two ranges are
  // independent), and the two conditions ask for sin(2 theta) / 2 < ch1/ch2 < tan(theta): no design
  // exists when the ranges miss that interval. Closed form, so the proof is exact. The advice moves
  // one bound so that the ranges reach the interval's middle, not just its edge: at the edge only a
  // sliver of designs exists, which a search of a few hundred evaluations may not find.
  f.no_design = [](const Spec& s) -> std::optional<NoDesign> {
    const double lo = s.ch1.lo / s.ch2.hi, hi = s.ch1.hi / s.ch2.lo;
    auto above = [](double th) { return 0.5 * std::sin(2.0 * th); };
    auto below = [](double th) { return std::tan(th); };
    const double mid = 0.5 * (above(s.theta) + below(s.theta));
    auto num = [](double v) { return format_number(v); };
    auto words = [&](const std::string& field, double to, const std::string& unit, double now) {
      return field + " " + num(to) + unit + " (now " + num(now) + "): ch1/ch2 then reaches " + num(mid) +
             ", halfway between the channel-2 condition's " + num(above(s.theta)) + " and Eq. 5.1's " + num(below(s.theta));
    };
    NoDesign n;
    if (lo >= below(s.theta)) {
      n.reason = "Eq. 5.1 needs ch1/ch2 < tan(theta) = " + num(below(s.theta)) + "; the channels' ranges give ch1/ch2 >= " + num(lo);
      const double ch2 = round_up3(s.ch1.lo / mid), ch1 = round_down3(s.ch2.hi * mid);
      if (ch2 <= kMaxSpecLength) n.advice.push_back({"channels.ch2.max", s.ch2.hi, ch2, words("channels.ch2.max", ch2, " mm", s.ch2.hi), true});
      if (ch1 >= kMinSpecLength) n.advice.push_back({"channels.ch1.min", s.ch1.lo, ch1, words("channels.ch1.min", ch1, " mm", s.ch1.lo), true});
      // The angle at which lo is the interval's middle (the middle grows with theta from atan(lo) on).
      double a = std::atan(lo), b = kMaxSpecThetaDeg * kDegToRad;
      if (0.5 * (above(b) + below(b)) > lo) {
        for (int k = 0; k < 100; ++k) {
          const double m = 0.5 * (a + b);
          (0.5 * (above(m) + below(m)) > lo ? b : a) = m;
        }
        const double th = round_up3(b * kRadToDeg);
        if (th <= kMaxSpecThetaDeg)
          n.advice.push_back({"theta_deg", s.theta * kRadToDeg, th,
                              "theta_deg " + num(th) + " (now " + num(s.theta * kRadToDeg) + "): the channels' least ch1/ch2, " + num(lo) +
                                  ", is then halfway between the two conditions' bounds",
                              true});
      }
      return n;
    }
    if (hi <= above(s.theta)) {
      n.reason = "channel 2 needs ch1/ch2 > sin(2 theta)/2 = " + num(above(s.theta)) + "; the channels' ranges give ch1/ch2 <= " + num(hi);
      const double ch2 = round_down3(s.ch1.hi / mid), ch1 = round_up3(s.ch2.lo * mid);
      if (ch2 >= kMinSpecLength) n.advice.push_back({"channels.ch2.min", s.ch2.lo, ch2, words("channels.ch2.min", ch2, " mm", s.ch2.lo), true});
      if (ch1 <= kMaxSpecLength) n.advice.push_back({"channels.ch1.max", s.ch1.hi, ch1, words("channels.ch1.max", ch1, " mm", s.ch1.hi), true});
      return n;
    }
    // The contacts' extent: c1 and c2 sit across channel 1, their centers ch1 apart, so the extent
    // (the largest distance between two contacts plus their two reaches, each at least the radius)
    // is at least ch1 + 2 r over the whole box: past max_size, no design. The advice moves one bound
    // to make room for that least extent.
    const double least = s.ch1.lo + 2.0 * s.radius.lo;
    if (least > s.max_size) {
      n.reason = "the contacts' extent is at least ch1 + 2 radius = " + num(least) + " mm (c1 and c2 across channel 1, the channels' and radii's " +
                 "least), and max_size is " + num(s.max_size) + " mm";
      const double size = round_up3(least);
      if (size <= kMaxSpecLength) n.advice.push_back({"max_size", s.max_size, size, "max_size " + num(size) + " mm (now " + num(s.max_size) + ")", true});
      const double ch1 = round_down3(s.max_size - 2.0 * s.radius.lo);
      if (ch1 >= kMinSpecLength)
        n.advice.push_back({"channels.ch1.min", s.ch1.lo, ch1, "channels.ch1.min " + num(ch1) + " mm (now " + num(s.ch1.lo) + ")", true});
      return n;
    }
    return std::nullopt;
  };
  f.recommendation_note = "P2P2 is bound by Eq. 5.1 and its channel-2 condition, so shallow angles need a wide channel 2";
  f.drawing_note = "two plates; the upper-left one's convex corner is where the link turns";
  return f;
}

}  // namespace vj
