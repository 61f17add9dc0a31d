// The exact evaluator against the thesis's brute-force grid (an independent method): every
// valid grid pose lies in the feasible set, so the grid never exceeds the exact maximum (when
// the feasible set near the path is one component), and it falls short by at most its
// resolution.
#include <gtest/gtest.h>

#include "objectives/evaluate.hpp"
#include "objectives/grid_method.hpp"
#include "synth/joints/p2p2.hpp"
#include "synth/joints/pairs.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

namespace {
struct Case {
  const char* name;
  Joint joint;
  GridOptions grid;
  double resolution_deg;  // how far below the exact answer the grid may fall
};

void expect_agree(const Case& c) {
  EvalOptions eo;
  eo.window = c.grid.x;
  const Evaluation exact = evaluate_exact(c.joint, eo);
  const Evaluation grid = evaluate_grid(c.joint, c.grid);
  EXPECT_LE(grid.max_rotation, exact.max_rotation + 1e-7) << c.name;
  EXPECT_GE(grid.max_rotation, exact.max_rotation - c.resolution_deg * kDeg) << c.name;
}

GridOptions grid(Interval x, Interval y, Interval psi_deg, int nx, int ny, int npsi, bool rel = true) {
  GridOptions g;
  g.x = x;
  g.y = y;
  g.y_relative = rel;
  g.psi = {psi_deg.lo * kDeg, psi_deg.hi * kDeg};
  g.nx = nx; g.ny = ny; g.npsi = npsi;
  return g;
}
}  // namespace

TEST(ExactVsGrid, TwoContactsInSlot) {
  // psi_max = asin(0.1) = 5.739 deg; psi step .05 deg, y step .002 (y = 0 is on the grid).
  expect_agree({"slot", two_contacts_in_slot(2.0, 0.2, 0.1), grid({-1, 0}, {-0.2, 0.2}, {-8, 8}, 10, 200, 320), 0.06});
}

TEST(ExactVsGrid, P2Pair) {
  expect_agree({"P2", make_p2_pair().joint, grid({-0.4, 0}, {-0.01, 0.01}, {-3, 3}, 20, 200, 600), 0.05});
}

TEST(ExactVsGrid, P2P2AtSeveralRadiiAndAngles) {
  for (auto [th, r] : {std::pair{76.0, 0.1}, {60.0, 0.1}, {70.0, 0.05}}) {
    JointParams p = a2_params();
    p.theta = th * kDeg;
    p.radius = r;
    // x step .0006, psi step .05 deg; the profile's slope near its peak is about 150 deg per
    // unit of x, so the grid may miss up to about .05 + .09 deg.
    expect_agree({"P2P2", make_p2p2(p).joint, grid({-0.07, 0.02}, {-0.06, 0.06}, {-4, 4}, 150, 150, 160), 0.15});
  }
}
