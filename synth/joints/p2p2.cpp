#include "synth/joints/p2p2.hpp"

#include "synth/joints/joint_params.hpp"

#include <algorithm>
#include <cmath>

namespace vj {

GeometryFile make_p2p2(const P2P2Params& p) {
  GeometryFile g;
  Joint& j = g.joint;
  j.theta = p.theta;
  const double s = std::sin(p.theta), c = std::cos(p.theta), r = p.radius;
  const double k = 0.5 * p.ch1 * c / s;
  const Vec2 d{c, s};  // direction of channel 2
  j.contacts = {{"c1", {-0.5 * p.ch2 - k, -0.5 * p.ch1}, r},
                {"c2", {-0.5 * p.ch2 + k, 0.5 * p.ch1}, r},
                {"c3", {0.5 * p.ch2 + k, 0.5 * p.ch1}, r},
                {"c4", {0.5 * p.ch2 - k, -0.5 * p.ch1}, r}};

  // Far enough to outrun the path over the default window, even at steep angles.
  const double far = far_length(j.contacts, p.theta, 50.0 * std::max({p.ch1, p.ch2, 1.0}));
  // Upper-left plate: top wall y = ch1/2 + r meets the left wall (left center line moved out
  // by r along (-sin, cos)) at the convex corner W.
  const double y_top = 0.5 * p.ch1 + r;
  const Vec2 left_on{-0.5 * p.ch2 - r * s, r * c};
  const Vec2 w = left_on + ((y_top - left_on.y) / s) * d;
  const Vec2 w_far = w + (far / s) * d;
  j.walls.push_back(Wall{{{-far, y_top}, w, w_far, {-far, w_far.y}}, true});
  // Lower-right plate: bottom wall y = -ch1/2 - r meets the right wall at the concave corner V.
  const double y_bot = -0.5 * p.ch1 - r;
  const Vec2 right_on{0.5 * p.ch2 + r * s, -r * c};
  const Vec2 v = right_on + ((y_bot - right_on.y) / s) * d;
  const Vec2 v_far = v + (far / s) * d;
  j.walls.push_back(Wall{{{-far, y_bot}, v, v_far, {v_far.x + far, v_far.y}, {v_far.x + far, y_bot - far},
                          {-far, y_bot - far}}, true});
  j.window = default_window(j);
  g.generator = {{"type", "P2P2"}, {"variation", 1},
                 {"parameters", {{"ch1", p.ch1}, {"ch2", p.ch2}, {"theta_deg", p.theta * 180.0 / 3.14159265358979323846},
                                 {"radius", p.radius}}},
                 {"source", "thesis Table 5.4 (A.2's form), section 6.2.3, Appendix A.2"}};
  return g;
}

}  // namespace vj
