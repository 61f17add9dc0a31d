// Invariances of the evaluator: scaling every length by k leaves the rotation unchanged and
// scales the translation by k; the order of walls and contacts does not matter.
#include <gtest/gtest.h>

#include <algorithm>

#include "objectives/evaluate.hpp"
#include "synth/joints/p2p2.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

namespace {
Joint scaled(Joint j, double k) {
  for (Wall& w : j.walls)
    for (Vec2& p : w.points) p = k * p;
  for (Contact& c : j.contacts) {
    c.center = k * c.center;
    c.shape = Circle{circle_radius(c.shape) * k};
  }
  if (j.window) j.window = Interval{k * j.window->lo, k * j.window->hi};
  return j;
}
}  // namespace

TEST(Invariance, ScalingLengths) {
  const Joint j = make_p2p2(a2_params()).joint;
  const Evaluation base = evaluate_exact(j);
  for (double k : {0.25, 3.0, 40.0}) {
    const Evaluation ev = evaluate_exact(scaled(j, k));
    EXPECT_NEAR(ev.max_rotation, base.max_rotation, 1e-8) << k;
    EXPECT_NEAR(ev.max_translation, k * base.max_translation, 1e-6 * k) << k;
    EXPECT_NEAR(ev.argmax_x, k * base.argmax_x, 1e-6 * k) << k;
  }
}

TEST(Invariance, OrderOfWallsAndContacts) {
  const Joint j = make_p2p2(a2_params()).joint;
  const Evaluation base = evaluate_exact(j);
  Joint r = j;
  std::reverse(r.walls.begin(), r.walls.end());
  std::reverse(r.contacts.begin(), r.contacts.end());
  std::rotate(r.contacts.begin(), r.contacts.begin() + 1, r.contacts.end());
  const Evaluation ev = evaluate_exact(r);
  EXPECT_NEAR(ev.max_rotation, base.max_rotation, 1e-9);
  EXPECT_NEAR(ev.max_translation, base.max_translation, 1e-9);
}

// Issue 10: cutting every wall edge of the A.2 joint into 1000 collinear pieces is the same joint.
// Read from its file, the walls are merged back (geometry/collinear.hpp), and the evaluation,
// the reachable bracket included, gives the same answer to 1e-9 rad; turns and spikes are kept.
#include "geometry/collinear.hpp"
#include "objectives/reachable.hpp"
#include "synth/io/geometry_file.hpp"

TEST(Invariance, CollinearPiecesAreMergedWhenRead) {
  GeometryFile g = make_p2p2(a2_params());
  const Evaluation plain = evaluate_exact(g.joint);
  const ReachResult plain_reach = reachable_rotation(g.joint, plain);
  GeometryFile cut = g;
  cut.joint = cut_into_collinear_pieces(g.joint, 1000);
  std::size_t before = 0;
  for (const Wall& w : cut.joint.walls) before += w.points.size();
  EXPECT_GT(before, 5000u);
  const GeometryFile read = parse_geometry(geometry_to_json(cut).dump(), "cut.json");
  std::size_t after = 0, original = 0;
  for (const Wall& w : read.joint.walls) after += w.points.size();
  for (const Wall& w : g.joint.walls) original += w.points.size();
  EXPECT_EQ(after, original);
  const Evaluation ev = evaluate_exact(read.joint);
  EXPECT_NEAR(ev.max_rotation, plain.max_rotation, 1e-9);
  const ReachResult rr = reachable_rotation(read.joint, ev);
  EXPECT_NEAR(rr.rotation(), plain_reach.rotation(), 1e-9);
  EXPECT_NEAR(rr.rotation_upper(), plain_reach.rotation_upper(), 1e-9);
}

TEST(Invariance, MergeKeepsTurnsAndSpikes) {
  const Wall turn{{{0, 0}, {1, 0}, {2, 0}, {2, 1}}, false};
  EXPECT_EQ(merge_collinear(turn).points.size(), 3u);  // (1, 0) goes, the corner stays
  const Wall spike{{{0, 0}, {2, 0}, {1, 0}}, false};
  EXPECT_EQ(merge_collinear(spike).points.size(), 3u);  // a reversal is not straight through
  const Wall square{{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}, true};
  EXPECT_EQ(merge_collinear(square).points.size(), 4u);
  const Wall square2{{{1, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 0}}, true};  // the straight vertex first
  EXPECT_EQ(merge_collinear(square2).points.size(), 4u);
}
