// The walls' broad phase (issue 26, item 4): a query returns every edge it must, each once; and
// every test that goes through it (the slices, the pose test, the certificates, the evaluator and
// the reachable bracket) answers exactly as the full scan over every edge does.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "geometry/angles.hpp"
#include "geometry/distance.hpp"
#include "geometry/wall_index.hpp"
#include "objectives/evaluate.hpp"
#include "objectives/link_slice.hpp"
#include "objectives/reachable.hpp"
#include "synth/joints/p2p2.hpp"
#include "detailed_profiles.hpp"

using namespace vj;

namespace {
// A.2's joint with its lower plate's channel wall made wavy (n points, tests/detailed_profiles.hpp),
// a ring of small posts (closed walls) beside it and a few thin walls.
Joint detailed_a2(int n, std::mt19937& rng) {
  Joint j = vj::test::wavy_a2(n);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 12; ++k) {  // posts, 0.05 across, around the window
    const Vec2 c{-2.5 + 5.0 * u(rng), -1.5 - 0.5 * u(rng)};
    Wall post{{}, true};
    for (int i = 0; i < 6; ++i) post.points.push_back(c + 0.05 * Vec2{std::cos(i * kPi / 3), std::sin(i * kPi / 3)});
    j.walls.push_back(post);
  }
  for (int k = 0; k < 4; ++k) {  // thin walls far above
    const Vec2 a{-3.0 + 6.0 * u(rng), 5.0 + u(rng)};
    j.walls.push_back(Wall{{a, a + Vec2{0.3, 0.1}, a + Vec2{0.5, -0.2}}, false});
  }
  return j;
}
}  // namespace

TEST(WallIndex, AQueryReturnsEveryEdgeItMustOnce) {
  std::mt19937 rng(7);
  const Joint j = detailed_a2(400, rng);
  const WallIndex ix(j.walls);
  ASSERT_TRUE(ix.built_from(j.walls));
  std::uniform_real_distribution<double> u(-4.0, 4.0), len(0.0, 0.6);
  std::vector<EdgeRef> got;
  for (int trial = 0; trial < 3000; ++trial) {
    const double lo = u(rng), hi = lo + (trial % 5 == 0 ? 0.0 : len(rng));  // points too
    for (int axis = 0; axis < 2; ++axis) {
      (axis == 0 ? ix.query_x(lo, hi, got) : ix.query_y(lo, hi, got));
      std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
      for (const EdgeRef& r : got) EXPECT_TRUE(seen.insert({r.wall, r.edge}).second) << "an edge twice";
      for (std::uint32_t w = 0; w < j.walls.size(); ++w)
        for (std::uint32_t e = 0; e < j.walls[w].edge_count(); ++e) {
          const Vec2 a = j.walls[w].edge_start(e), b = j.walls[w].edge_end(e);
          const double p = axis == 0 ? a.x : a.y, q = axis == 0 ? b.x : b.y;
          if (std::max(p, q) < lo || std::min(p, q) > hi) continue;  // apart: need not be returned
          ASSERT_TRUE(seen.count({w, e})) << "axis " << axis << " [" << lo << ", " << hi << "] missed wall " << w << " edge " << e;
        }
    }
  }
  // Walls changed (another vector, or edges added) are not what it was built from.
  Joint k = j;
  EXPECT_FALSE(ix.built_from(k.walls));
}

TEST(WallIndex, EveryTestThroughItAnswersAsTheFullScan) {
  // Pins of radius 0.08 in A.2's channels (0.02 of play a side), poses near the desired path, so
  // that both answers occur.
  std::mt19937 rng(9);
  Joint plain = detailed_a2(300, rng);
  for (Contact& c : plain.contacts) c.shape = Circle{0.08};
  const Joint indexed = with_wall_index(plain);
  ASSERT_TRUE(indexed.wall_index && indexed.wall_index->built_from(indexed.walls));
  std::uniform_real_distribution<double> ux(-1.2, 1.2), uy(-0.03, 0.03), up(-0.03, 0.03), step(-0.02, 0.02);
  std::vector<Interval> a, b;
  int feasible = 0, clear = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const double x = ux(rng);
    const Pose q{x, desired_y(plain, x) + uy(rng), up(rng)};
    const Pose q2{q.x + step(rng), q.y + step(rng), q.psi + step(rng)};
    const double tol = trial % 3 == 0 ? 0.0 : 1e-9;
    ASSERT_EQ(pose_feasible(plain, q, tol), pose_feasible(indexed, q, tol)) << trial;
    ASSERT_EQ(rotation_clear(plain, q.x, q.y, q.psi, q2.psi, tol), rotation_clear(indexed, q.x, q.y, q.psi, q2.psi, tol)) << trial;
    ASSERT_EQ(pose_move_clear(plain, q, q2, tol), pose_move_clear(indexed, q, q2, tol)) << trial;
    ASSERT_EQ(slide_clear(plain, q.x, q.y, q.psi, q2.y, q2.psi, tol), slide_clear(indexed, q.x, q.y, q.psi, q2.y, q2.psi, tol)) << trial;
    feasible_link_y(plain, q.x, q.psi, SliceOptions{tol}, a);
    feasible_link_y(indexed, q.x, q.psi, SliceOptions{tol}, b);
    ASSERT_EQ(a.size(), b.size()) << trial;
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a[k].lo, b[k].lo) << trial;
      ASSERT_EQ(a[k].hi, b[k].hi) << trial;
    }
    feasible += pose_feasible(plain, q, tol);
    clear += rotation_clear(plain, q.x, q.y, q.psi, q2.psi, tol);
  }
  // Both answers occur, so the comparison means something.
  EXPECT_GT(feasible, 100);
  EXPECT_LT(feasible, 3900);
  EXPECT_GT(clear, 50);
  // Poses anywhere, many with pins deep inside a plate or a post, where only the inside test
  // (closed_walls_holding) can say so.
  std::uniform_real_distribution<double> wx(-3.0, 3.0), wy(-2.5, 6.0);
  int deep = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Pose q{wx(rng), wy(rng), up(rng)};
    const Pose q2{q.x + step(rng), q.y + step(rng), q.psi + step(rng)};
    ASSERT_EQ(pose_feasible(plain, q, 1e-9), pose_feasible(indexed, q, 1e-9)) << trial;
    ASSERT_EQ(pose_move_clear(plain, q, q2, 1e-9), pose_move_clear(indexed, q, q2, 1e-9)) << trial;
    ASSERT_EQ(rotation_clear(plain, q.x, q.y, q.psi, q2.psi, 1e-9), rotation_clear(indexed, q.x, q.y, q.psi, q2.psi, 1e-9)) << trial;
    bool near_edge = false;
    for (const Contact& c : plain.contacts)
      for (const Wall& w : plain.walls) near_edge |= point_wall_distance(contact_world(c, q), w).distance < 0.08;
    deep += !near_edge && !pose_feasible(plain, q, 1e-9);
  }
  EXPECT_GT(deep, 100) << "poses refused by the inside test alone";
}

TEST(WallIndex, TheEvaluatorAndTheBracketAreTheSameWithIt) {
  std::mt19937 rng(13);
  const Joint j = detailed_a2(200, rng);
  EvalOptions with, without;
  without.wall_index = false;
  const Evaluation a = evaluate_exact(j, with), b = evaluate_exact(j, without);
  EXPECT_EQ(a.max_rotation, b.max_rotation);
  EXPECT_EQ(a.argmax_x, b.argmax_x);
  EXPECT_EQ(a.max_translation, b.max_translation);
  EXPECT_EQ(a.blocked, b.blocked);
  EXPECT_EQ(a.work, b.work);
  ASSERT_EQ(a.profile.size(), b.profile.size());
  for (std::size_t k = 0; k < a.profile.size(); ++k) {
    EXPECT_EQ(a.profile[k].psi_plus, b.profile[k].psi_plus);
    EXPECT_EQ(a.profile[k].psi_minus, b.profile[k].psi_minus);
  }
  EXPECT_GT(a.max_rotation, 0.0);
  EXPECT_FALSE(a.blocked);
  ReachOptions ro, ro_plain;
  ro_plain.wall_index = false;
  const ReachResult r = reachable_rotation(j, a, ro), s = reachable_rotation(j, a, ro_plain);
  EXPECT_EQ(r.up_lo, s.up_lo);
  EXPECT_EQ(r.up_hi, s.up_hi);
  EXPECT_EQ(r.down_lo, s.down_lo);
  EXPECT_EQ(r.down_hi, s.down_hi);
  EXPECT_EQ(r.cells, s.cells);
}
