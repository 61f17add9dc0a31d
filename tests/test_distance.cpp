// Closed-form distances against brute-force sampling (seeded).
#include <gtest/gtest.h>

#include <random>

#include "geometry/distance.hpp"

using namespace vj;

namespace {
double sampled_segment_distance(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1, int n = 400) {
  double best = 1e300;
  for (int i = 0; i <= n; ++i) {
    const Vec2 p = p0 + (double(i) / n) * (p1 - p0);
    best = std::min(best, point_segment_distance(p, q0, q1).distance);
  }
  return best;
}
}  // namespace

TEST(Distance, PointSegmentCases) {
  EXPECT_DOUBLE_EQ(point_segment_distance({0, 1}, {-1, 0}, {1, 0}).distance, 1.0);
  EXPECT_DOUBLE_EQ(point_segment_distance({3, 4}, {0, 0}, {0, 0}).distance, 5.0);  // degenerate
  const auto r = point_segment_distance({2, 1}, {-1, 0}, {1, 0});
  EXPECT_DOUBLE_EQ(r.t, 1.0);
  EXPECT_NEAR(r.distance, std::sqrt(2.0), 1e-15);
}

TEST(Distance, SegmentSegmentMatchesSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Vec2 p0{u(rng), u(rng)}, p1{u(rng), u(rng)}, q0{u(rng), u(rng)}, q1{u(rng), u(rng)};
    const double exact = segment_segment_distance(p0, p1, q0, q1).distance;
    const double sampled = sampled_segment_distance(p0, p1, q0, q1);
    EXPECT_LE(exact, sampled + 1e-12);
    EXPECT_NEAR(exact, sampled, 1e-2);
  }
  EXPECT_EQ(segment_segment_distance({-1, 0}, {1, 0}, {0, -1}, {0, 1}).distance, 0.0);  // crossing
  EXPECT_DOUBLE_EQ(segment_segment_distance({0, 0}, {1, 0}, {0, 2}, {1, 2}).distance, 2.0);  // parallel
}

TEST(Distance, ArcSegmentMatchesSampling) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0), ang(0.0, 6.283185307179586), sw(0.0, 3.5);
  for (int k = 0; k < 300; ++k) {
    Arc arc{{u(rng), u(rng)}, 0.2 + std::fabs(u(rng)), ang(rng), sw(rng)};
    const Vec2 a{u(rng), u(rng)}, b{u(rng), u(rng)};
    double sampled = 1e300;
    for (int i = 0; i <= 2000; ++i)
      sampled = std::min(sampled, point_segment_distance(arc.point_at(arc.start + arc.sweep * i / 2000.0), a, b).distance);
    const double exact = arc_segment_distance(arc, a, b);
    EXPECT_LE(exact, sampled + 1e-12) << k;
    EXPECT_NEAR(exact, sampled, 2e-3) << k;
  }
}

TEST(Distance, PointInPolygon) {
  const Wall sq{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true};
  EXPECT_TRUE(point_in_polygon({0.5, 0.5}, sq));
  EXPECT_FALSE(point_in_polygon({1.5, 0.5}, sq));
  const auto d = point_wall_distance({0.5, 0.25}, sq);
  EXPECT_TRUE(d.inside);
  EXPECT_DOUBLE_EQ(d.distance, 0.25);
}
