// Clipping walls to a box (geometry/clip.hpp), against shapes whose clipped form is known.
#include <gtest/gtest.h>

#include "geometry/clip.hpp"

using namespace vj;

namespace {
double area(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) a += cross(p[k], p[(k + 1) % p.size()]);
  return 0.5 * a;
}
}  // namespace

TEST(Clip, PolygonAgainstTheBox) {
  const Box box{{0.0, 2.0}, {0.0, 1.0}};
  // A square from (-1, -1) to (1, 0.5): inside is [0, 1] x [0, 0.5], area 0.5.
  const std::vector<Vec2> sq = {{-1, -1}, {1, -1}, {1, 0.5}, {-1, 0.5}};
  const std::vector<Vec2> c = clip_polygon(sq, box);
  EXPECT_NEAR(area(c), 0.5, 1e-15);
  for (const Vec2& v : c) EXPECT_TRUE(box.x.contains(v.x) && box.y.contains(v.y));
  // Wholly inside: unchanged; wholly outside: empty; around the box: the box.
  const std::vector<Vec2> in = {{0.5, 0.25}, {1.5, 0.25}, {1.0, 0.75}};
  EXPECT_EQ(clip_polygon(in, box).size(), 3u);
  EXPECT_TRUE(clip_polygon({{5, 5}, {6, 5}, {6, 6}}, box).empty());
  EXPECT_NEAR(area(clip_polygon({{-9, -9}, {9, -9}, {9, 9}, {-9, 9}}, box)), 2.0, 1e-15);
}

TEST(Clip, PolylineLeavesAndReenters) {
  const Box box{{0.0, 2.0}, {0.0, 1.0}};
  // A zigzag that goes out above the box between x = 0.5 and 1.5.
  const std::vector<Vec2> z = {{-1, 0.5}, {0.5, 0.5}, {1.0, 3.0}, {1.5, 0.5}, {3.0, 0.5}};
  const auto pieces = clip_polyline(z, box);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_DOUBLE_EQ(pieces[0].front().x, 0.0);
  EXPECT_DOUBLE_EQ(pieces[0].back().y, 1.0);  // leaves through the top
  EXPECT_DOUBLE_EQ(pieces[1].front().y, 1.0);
  EXPECT_DOUBLE_EQ(pieces[1].back().x, 2.0);
  EXPECT_TRUE(clip_polyline({{5, 5}, {6, 6}}, box).empty());
}
