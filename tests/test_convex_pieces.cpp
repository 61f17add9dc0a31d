// Simple polygons cut into convex pieces (geometry/convex_pieces): each piece convex and
// counter-clockwise, the pieces' areas summing to the polygon's, every vertex used, on the
// crescent and on 500 random star-shaped polygons; a convex polygon stays one piece.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/angles.hpp"
#include "geometry/contact_shape.hpp"
#include "geometry/convex_pieces.hpp"
#include "random_shapes.hpp"

using namespace vj;

namespace {

double twice_area(const std::vector<Vec2>& poly, const std::vector<int>& piece) {
  double a = 0.0;
  for (std::size_t k = 0; k < piece.size(); ++k) a += cross(poly[piece[k]], poly[piece[(k + 1) % piece.size()]]);
  return a;
}

void expect_a_cut(const std::vector<Vec2>& poly) {
  const std::vector<std::vector<int>> pieces = convex_pieces(poly);
  ASSERT_FALSE(pieces.empty());
  double whole = 0.0;
  for (std::size_t k = 0; k < poly.size(); ++k) whole += cross(poly[k], poly[(k + 1) % poly.size()]);
  double sum = 0.0;
  std::vector<int> used(poly.size(), 0);
  for (const std::vector<int>& p : pieces) {
    ASSERT_GE(p.size(), 3u);
    for (std::size_t k = 0; k < p.size(); ++k) {
      used[static_cast<std::size_t>(p[k])] = 1;
      EXPECT_GE(cross(poly[p[(k + 1) % p.size()]] - poly[p[k]], poly[p[(k + 2) % p.size()]] - poly[p[(k + 1) % p.size()]]), 0.0);
    }
    const double a = twice_area(poly, p);
    EXPECT_GT(a, 0.0);
    sum += a;
  }
  EXPECT_NEAR(sum, std::fabs(whole), 1e-12 * std::fabs(whole));
  for (int u : used) EXPECT_EQ(u, 1);
}

}  // namespace

TEST(ConvexPieces, TheCrescentAndRandomStarsAreCutIntoConvexPiecesThatFillThem) {
  const std::vector<Vec2> crescent = shape_family_polygon("crescent", 2.0, 30.0);
  expect_a_cut(crescent);
  EXPECT_GE(convex_pieces(crescent).size(), 2u);
  const std::vector<Vec2> square = shape_family_polygon("square", 1.0, 10.0);
  EXPECT_EQ(convex_pieces(square).size(), 1u);
  std::mt19937 rng(5);
  int cut = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const int n = 4 + static_cast<int>(rng() % 12);
    RoundedPolygon rp{vj::test::random_star(rng, n, 0.2, 1.2), 0.0};
    if (!rounded_polygon_problem(rp).empty()) continue;
    if (trial % 2) std::reverse(rp.polygon.begin(), rp.polygon.end());  // clockwise too
    expect_a_cut(rp.polygon);
    cut += convex_pieces(rp.polygon).size() > 1;
  }
  EXPECT_GT(cut, 200);
}
