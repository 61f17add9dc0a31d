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
    c.radius *= k;
  }
  if (j.window) j.window = Interval{k * j.window->lo, k * j.window->hi};
  return j;
}
}  // namespace

TEST(Invariance, ScalingLengths) {
  const Joint j = make_p2p2(P2P2Params{}).joint;
  const Evaluation base = evaluate_exact(j);
  for (double k : {0.25, 3.0, 40.0}) {
    const Evaluation ev = evaluate_exact(scaled(j, k));
    EXPECT_NEAR(ev.max_rotation, base.max_rotation, 1e-8) << k;
    EXPECT_NEAR(ev.max_translation, k * base.max_translation, 1e-6 * k) << k;
    EXPECT_NEAR(ev.argmax_x, k * base.argmax_x, 1e-6 * k) << k;
  }
}

TEST(Invariance, OrderOfWallsAndContacts) {
  const Joint j = make_p2p2(P2P2Params{}).joint;
  const Evaluation base = evaluate_exact(j);
  Joint r = j;
  std::reverse(r.walls.begin(), r.walls.end());
  std::reverse(r.contacts.begin(), r.contacts.end());
  std::rotate(r.contacts.begin(), r.contacts.begin() + 1, r.contacts.end());
  const Evaluation ev = evaluate_exact(r);
  EXPECT_NEAR(ev.max_rotation, base.max_rotation, 1e-9);
  EXPECT_NEAR(ev.max_translation, base.max_translation, 1e-9);
}
