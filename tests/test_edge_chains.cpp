// Issue 26, item 4: a detailed wall's long monotone runs of straight edges answer a slice with
// one interval and one crossing each (geometry/edge_chains.hpp), and the slice is the full scan's,
// bit for bit: on random runs that rise and fall steeply, with vertical edges, running either
// way in x, on closed plates and thin walls.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/vertical_slice.hpp"
#include "geometry/wall_index.hpp"
#include "detailed_profiles.hpp"

using namespace vj;

namespace {
// A run of n edges from x0 to x1 (reversed: from x1 to x0), y a random walk with steps up to
// `rough`, every tenth step vertical.
std::vector<Vec2> random_run(std::mt19937& rng, int n, double x0, double x1, double y0, double rough, bool reversed) {
  std::uniform_real_distribution<double> step(-rough, rough);
  std::vector<Vec2> p;
  double y = y0, x = x0;
  for (int k = 0; k <= n; ++k) {
    p.push_back({x, y});
    if (k % 10 != 9) x += (x1 - x0) / n;
    y += step(rng);
  }
  if (reversed) std::reverse(p.begin(), p.end());
  return p;
}

std::vector<Wall> random_walls(std::mt19937& rng) {
  std::vector<Wall> walls;
  // A plate: a rough top run (left to right... closed counter-clockwise: its top runs right to left).
  std::vector<Vec2> top = random_run(rng, 600, -1.0, 1.0, 0.0, 0.02, true);
  top.push_back({-1.0, -2.0});
  top.push_back({1.0, -2.0});
  walls.push_back(Wall{top, true});
  // A plate above, its bottom run left to right.
  std::vector<Vec2> bottom = random_run(rng, 400, -1.2, 0.8, 0.6, 0.03, false);
  bottom.push_back({0.8, 3.0});
  bottom.push_back({-1.2, 3.0});
  walls.push_back(Wall{bottom, true});
  // A thin wall, steep.
  walls.push_back(Wall{random_run(rng, 300, -0.5, 0.5, 1.5, 0.2, false), false});
  return walls;
}
}  // namespace

TEST(EdgeChains, ASlicesBarriersAreTheFullScansBitForBit) {
  std::mt19937 rng(261);
  const std::vector<Wall> walls = random_walls(rng);
  const WallIndex ix(walls);
  ASSERT_GE(ix.chains().runs(), 3u);
  std::uniform_real_distribution<double> uu(-1.3, 1.3), ur(0.0, 1.0);
  std::vector<Barrier> a, b;
  std::size_t barriers = 0, singles = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const double u = uu(rng), r = trial % 7 == 0 ? 0.0 : std::pow(10.0, -3.0 + 3.0 * ur(rng));
    SliceOptions plain{1e-9}, indexed{1e-9, &ix};
    barriers_on_vertical_line(walls, r, u, plain, a);
    barriers_on_vertical_line(walls, r, u, indexed, b);
    ASSERT_EQ(a.size(), b.size()) << "trial " << trial << " u " << u << " r " << r;
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a[k].lo, b[k].lo) << "trial " << trial << " u " << u << " r " << r;
      ASSERT_EQ(a[k].hi, b[k].hi) << "trial " << trial << " u " << u << " r " << r;
      ASSERT_EQ(a[k].point, b[k].point) << "trial " << trial;
    }
    barriers += a.size();
    singles += a.size() == 1;
  }
  EXPECT_GT(barriers, 4000u) << "the lines meet the walls";
  EXPECT_LT(singles, 3000u) << "and often in more than one barrier";
}

// Along A.2's channel wall made wavy (19,000 points), a slice at a pin's line meets about 2,000
// edges; the run answers from a few of them, which is what makes it pay.
TEST(EdgeChains, TheRunAnswersFromTheEdgesNearTheLine) {
  const Joint j = vj::test::wavy_a2(19000);
  const WallIndex ix(j.walls);
  ASSERT_GE(ix.chains().runs(), 1u);
  std::vector<EdgeRef> all, outside;
  ix.query(-0.6, 0.1, all);
  ix.query_outside_runs(-0.6, 0.1, outside);
  EXPECT_GT(all.size(), 1500u);
  EXPECT_LT(outside.size(), 20u);
  std::vector<Barrier> a, b;
  barriers_on_vertical_line(j.walls, 0.1, -0.6, SliceOptions{1e-9}, a);
  barriers_on_vertical_line(j.walls, 0.1, -0.6, SliceOptions{1e-9, &ix}, b);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].lo, b[k].lo);
    EXPECT_EQ(a[k].hi, b[k].hi);
  }
}
