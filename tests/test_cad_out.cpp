// CAD out that a designer uses (issue 26, item 5): the moving link's body outline and the
// dimensions of pins and channels, checked against closed forms.
#include <gtest/gtest.h>

#include "worlds.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "cad/joint_dimensions.hpp"
#include "cad/link_outline.hpp"
#include "geometry/angles.hpp"
#include "synth/joints/registry.hpp"

using namespace vj;

namespace {
// Perimeter and area of a closed bulge polyline: straight edges by the shoelace formula, each arc
// (sweep s = 4 atan(bulge), chord c, radius c / (2 sin(s / 2))) adds its length and the area of
// its circular segment, (R^2 / 2)(s - sin s), outside the chord for a counter-clockwise outline.
struct Measure {
  double perimeter = 0.0, area = 0.0;
};
Measure measure(const std::vector<BulgeVertex>& v) {
  Measure m;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec2 a = v[k].p, b = v[(k + 1) % v.size()].p;
    m.area += 0.5 * cross(a, b);
    const double c = norm(b - a);
    if (v[k].bulge == 0.0) {
      m.perimeter += c;
      continue;
    }
    const double s = 4.0 * std::atan(v[k].bulge), r = c / (2.0 * std::sin(0.5 * s));
    m.perimeter += r * s;
    m.area += 0.5 * r * r * (s - std::sin(s));
  }
  return m;
}
}  // namespace

TEST(CadOut, RoundedHullIsTheHullGrownByTheMarginInClosedForm) {
  const double g = 0.7, pi = M_PI;
  // One point: a circle of radius g.
  Measure m = measure(rounded_hull({{1.0, 2.0}}, g));
  EXPECT_NEAR(m.perimeter, 2.0 * pi * g, 1e-12);
  EXPECT_NEAR(m.area, pi * g * g, 1e-12);
  // Two points L apart (and a repeat): a slot, 2 L + 2 pi g around, 2 L g + pi g^2 inside.
  const double L = 3.0;
  m = measure(rounded_hull({{0.0, 0.0}, {L * 0.6, L * 0.8}, {0.0, 0.0}}, g));
  EXPECT_NEAR(m.perimeter, 2.0 * L + 2.0 * pi * g, 1e-12);
  EXPECT_NEAR(m.area, 2.0 * L * g + pi * g * g, 1e-12);
  // A square of side s with a point inside and one on an edge (neither a corner of the hull).
  const double s = 2.0;
  const std::vector<BulgeVertex> sq = rounded_hull({{0, 0}, {s, 0}, {s, s}, {0, s}, {1, 1}, {s, 1}}, g);
  EXPECT_EQ(sq.size(), 8u);
  m = measure(sq);
  EXPECT_NEAR(m.perimeter, 4.0 * s + 2.0 * pi * g, 1e-12);
  EXPECT_NEAR(m.area, s * s + 4.0 * s * g + pi * g * g, 1e-12);
}

TEST(CadOut, RoundedHullOfRandomPinsObeysSteinersFormula) {
  // For a convex polygon of perimeter P and area A grown by g: P + 2 pi g around, A + P g + pi g^2
  // inside; and every pin lies inside the hull (left of every edge).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Vec2> pins(2 + trial % 9);
    for (Vec2& p : pins) p = {u(rng), u(rng)};
    const std::vector<Vec2> h = convex_hull(pins);
    ASSERT_GE(h.size(), 2u);
    double P = 0.0, A = 0.0;
    for (std::size_t k = 0; k < h.size(); ++k) {
      P += norm(h[(k + 1) % h.size()] - h[k]);
      A += 0.5 * cross(h[k], h[(k + 1) % h.size()]);
      if (h.size() < 3) continue;
      for (const Vec2& p : pins) EXPECT_GE(cross(h[(k + 1) % h.size()] - h[k], p - h[k]), -1e-12);
    }
    const double g = 0.1 + 0.05 * (trial % 7);
    const Measure m = measure(rounded_hull(pins, g));
    EXPECT_NEAR(m.perimeter, P + 2.0 * M_PI * g, 1e-9) << trial;
    EXPECT_NEAR(m.area, A + P * g + M_PI * g * g, 1e-9) << trial;
  }
}

TEST(CadOut, DimensionsAreThePinDiametersAndEachChannelsWidthOnce) {
  // P2P2 at theta 60, ch1 12, ch2 15, radius 1.2 (mm): the first pair's pins sit ch1 apart across
  // x, each on one wall of its channel, so that channel is ch1 + 2 r wide; the second pair's are ch2
  // apart along x across walls at theta, a channel ch2 sin(theta) + 2 r wide.
  const JointParams p = test::mm_p2p2();
  const GeometryFile g = make_joint("P2P2", 1, p);
  const std::vector<JointDimension> d = joint_dimensions(g.joint, 100.0);
  std::vector<double> diameters, widths;
  for (const JointDimension& k : d) {
    EXPECT_NEAR(norm(k.b - k.a), k.value, 1e-12);
    (k.kind == JointDimension::Kind::pin_diameter ? diameters : widths).push_back(k.value);
  }
  ASSERT_EQ(diameters.size(), 4u);
  for (double v : diameters) EXPECT_NEAR(v, 2.4, 1e-12);
  std::sort(widths.begin(), widths.end());
  ASSERT_EQ(widths.size(), 2u);
  EXPECT_NEAR(widths[0], 12.0 + 2.4, 1e-9);
  EXPECT_NEAR(widths[1], 15.0 * std::sin(60.0 * kDegToRad) + 2.4, 1e-9);
  // No wall within reach: diameters only.
  EXPECT_EQ(joint_dimensions(g.joint, 0.5).size(), 4u);
}
