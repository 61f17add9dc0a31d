// The slice measure of contacts that are not circles against a grid of single poses (issue 24,
// item 2): random rounded polygons, convex or not, as A.2's four pins. At the x where the exact
// evaluator finds the largest rotation, a grid of (y, psi) poses, each tested alone by
// pose_feasible (touching allowed, no overlap) and zoomed in on the best it finds, reaches that
// rotation within 1e-7 rad and never passes it by more than rounding (1e-10 rad): the exact answer
// is the component's top, with no feasible pose of the component above it. Measured: within 6e-11.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "geometry/angles.hpp"
#include "objectives/evaluate.hpp"
#include "objectives/link_slice.hpp"
#include "objectives/touching.hpp"
#include "geometry/contact_shape.hpp"
#include "random_shapes.hpp"
#include "synth/joints/contact_shapes.hpp"

using namespace vj;

namespace {

// A star-shaped polygon about the origin (so simple; convex or not) of 1 to 5 vertices within
// `size` (simple: checked), as --shape's words.
std::string random_polygon(std::mt19937& rng, double size) {
  for (;;) {
    const int n = 1 + static_cast<int>(rng() % 5);
    const RoundedPolygon rp{n == 1 ? vj::test::random_star(rng, 1, 0.0, 0.3 * size) : vj::test::random_star(rng, n, 0.3 * size, size), 0.0};
    if (!rounded_polygon_problem(rp).empty()) continue;  // the origin outside: it may cross itself
    std::string text = "polygon:";
    char v[64];
    for (int k = 0; k < n; ++k) {
      std::snprintf(v, sizeof v, "%s%.17g,%.17g", k ? ";" : "", rp.polygon[k].x, rp.polygon[k].y);
      text += v;
    }
    return text;
  }
}

// The largest s psi (s = +-1) of a feasible pose at x with y within `band` of y0, by single-pose
// tests alone: a grid finds the highest feasible pose; then a climb refines it. Near its top the
// component is a sliver (2e-5 wide in y 1e-3 rad below it, in one case measured), which no grid
// follows: the climb takes the sliver's y-interval at its psi by bisection, steps up in psi with
// the interval's centre carried along its drift, doubles the step when the pose there is feasible
// and halves it when not, until the step is below 1e-15 rad.
double grid_top(const Joint& j, double x, double y0, double band, double s, double psi_hi, double tol) {
  const auto ok = [&](double y, double p) { return pose_feasible(j, Pose{x, y, s * p}, tol); };
  double best_y = y0, best_p = -1.0;
  for (int a = 0; a <= 400; ++a)
    for (int b = 0; b <= 80; ++b) {
      const double y = y0 - band + 2.0 * band * a / 400, p = psi_hi * b / 80;
      if (p > best_p && ok(y, p)) best_y = y, best_p = p;
    }
  if (best_p < 0.0) return 0.0;
  // The feasible y-interval about feasible y at p: each end by bisection to 1e-15 of the band.
  const auto interval = [&](double y, double p) {
    double ends[2];
    for (int side = 0; side < 2; ++side) {
      const double dir = side ? 1.0 : -1.0;
      double in = 0.0, out = 1e-12;
      while (out < 2.0 * band && ok(y + dir * out, p)) in = out, out *= 2.0;
      for (int k = 0; k < 80 && out - in > 1e-15 * band; ++k) {
        const double mid = 0.5 * (in + out);
        (ok(y + dir * mid, p) ? in : out) = mid;
      }
      ends[side] = y + dir * in;
    }
    return Interval{ends[0], ends[1]};
  };
  const auto mid = [](Interval i) { return 0.5 * (i.lo + i.hi); };
  double p = best_p, c = mid(interval(best_y, p)), drift = 0.0, step = 1e-3 * psi_hi;
  while (step > 1e-15) {
    const double y = c + drift * step;
    if (ok(y, p + step)) {
      const double c2 = mid(interval(y, p + step));
      drift = (c2 - c) / step;
      c = c2, p += step, step *= 2.0;
    } else {
      step *= 0.5;
    }
  }
  return p;
}

}  // namespace

TEST(ShapesVsGrid, TheSliceMeasureIsTheTopOfAFineGridOnRandomShapes) {
  std::mt19937 rng(2024);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    JointParams p;
    p.ch1 = 1.0;
    p.ch2 = 1.0;
    p.theta = (55.0 + 25.0 * (rng() % 1000) / 1000.0) * kDegToRad;
    p.radius = 0.05 + 0.05 * (rng() % 1000) / 1000.0;
    std::vector<std::string> shapes;
    for (const char* c : {"c1", "c2", "c3", "c4"}) shapes.push_back(std::string(c) + "=" + random_polygon(rng, 0.06));
    Joint j;
    try {
      j = make_shaped_joint("P2P2", 1, p, shapes, FieldStyle::cli).joint;
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    const Evaluation ev = evaluate_exact(j);
    if (ev.blocked || ev.rotation_unbounded || ev.max_rotation < 1e-4) continue;
    const ProfilePoint* at = &ev.profile.front();
    for (const ProfilePoint& q : ev.profile)
      if (std::fabs(q.x - ev.argmax_x) < std::fabs(at->x - ev.argmax_x)) at = &q;
    const double s = ev.argmax_psi >= 0.0 ? 1.0 : -1.0;
    const double top = grid_top(j, ev.argmax_x, desired_y(j, ev.argmax_x), at->translation + 0.02, s, ev.max_rotation + 0.02,
                                0.0);
    std::printf("trial %d: exact %.12f grid %.12f (%+.3g)\n", trial, ev.max_rotation, top, top - ev.max_rotation);
    EXPECT_LE(top, ev.max_rotation + 1e-10) << "trial " << trial;
    EXPECT_GE(top, ev.max_rotation - 1e-7) << "trial " << trial << ": " << shapes[0] << " " << shapes[1];
    ++compared;
  }
  std::printf("%d random joints compared\n", compared);
  EXPECT_GE(compared, 30);
}

// The certificates of motion for shapes (rotation_clear, move_clear, pose_move_clear: hull tests of
// the outline pieces) never contradicted by a finer grid: on A.2's family with random polygon pins,
// random short motions from feasible poses; wherever a certificate says the motion is clear, 400
// poses along it are each feasible by pose_feasible. Enough motions are certified, and enough
// refused, that the test says something both ways.
TEST(ShapesVsGrid, CertificatesOfMotionAreNeverContradictedByAFinerGrid) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int certified = 0, refused = 0;
  for (int trial = 0; trial < 12; ++trial) {
    JointParams p;
    p.ch1 = 1.0;
    p.ch2 = 1.0;
    p.theta = (55.0 + 25.0 * U(rng)) * kDegToRad;
    p.radius = 0.05 + 0.05 * U(rng);
    p.clearance = U(rng) < 0.5 ? 0.0 : 0.01;
    std::vector<std::string> shapes;
    for (const char* c : {"c1", "c2", "c3", "c4"}) shapes.push_back(std::string(c) + "=" + random_polygon(rng, 0.06));
    const Joint j = make_shaped_joint("P2P2", 1, p, shapes, FieldStyle::cli).joint;
    const double tol = touching_tolerance(j);
    for (int m = 0; m < 60; ++m) {
      const double x = -0.4 + 0.8 * U(rng), psi = (U(rng) - 0.5) * 0.05;
      std::vector<Interval> ys;
      feasible_link_y(j, x, psi, SliceOptions{tol}, ys);
      std::vector<Interval> finite;
      for (const Interval& s : ys)
        if (std::isfinite(s.lo) && std::isfinite(s.hi)) finite.push_back(s);
      if (finite.empty()) continue;
      const Interval room = finite[rng() % finite.size()];
      const Pose a{x, room.lo + (room.hi - room.lo) * U(rng), psi};
      const double step = 0.02 * U(rng);
      const Pose b{x + (U(rng) - 0.5) * step, a.y + (U(rng) - 0.5) * step, psi + (U(rng) - 0.5) * step};
      const auto along = [&](const Pose& q0, const Pose& q1) {
        for (int k = 0; k <= 400; ++k) {
          const double s = k / 400.0;
          const Pose q{q0.x + s * (q1.x - q0.x), q0.y + s * (q1.y - q0.y), q0.psi + s * (q1.psi - q0.psi)};
          if (!pose_feasible(j, q, tol)) return false;
        }
        return true;
      };
      const Pose turned{a.x, a.y, b.psi}, moved{a.x, b.y, b.psi};
      for (int kind = 0; kind < 3; ++kind) {
        const bool says = kind == 0 ? rotation_clear(j, a.x, a.y, a.psi, b.psi, tol)
                          : kind == 1 ? move_clear(j, a.x, a.y, a.psi, b.y, b.psi, tol)
                                      : pose_move_clear(j, a, b, tol);
        const Pose& end = kind == 0 ? turned : kind == 1 ? moved : b;
        if (says) {
          ++certified;
          EXPECT_TRUE(along(a, end)) << "trial " << trial << " kind " << kind << ": " << shapes[0];
        } else {
          ++refused;
        }
      }
    }
  }
  std::printf("%d motions certified and checked, %d refused\n", certified, refused);
  EXPECT_GT(certified, 300);
  EXPECT_GT(refused, 100);
}

// Where a turn's margin decides: a capsule 1 from the reference point turned from -0.1 to 0.1 rad
// toward a wall x = 1.097. Its far end reaches 1.05 cos(psi) + 0.05: 1.09475 at both ends of the
// turn, 1.1 half way, past the wall. The hull of the end positions alone clears the wall; with the
// path's margin |X| dpsi^2 / 8 = 0.00525 it does not, and the grid says so too.
TEST(ShapesVsGrid, ATurnThatBulgesIntoAWallIsNotCertified) {
  Joint j;
  j.theta = 0.5;
  j.window = Interval{-1.0, -0.5};
  j.walls = {Wall{{{1.097, -3.0}, {1.097, 3.0}}, false}};
  j.contacts = {Contact{"c", {1.0, 0.0}, RoundedPolygon{{{-0.05, 0.0}, {0.05, 0.0}}, 0.05}}};
  EXPECT_TRUE(pose_feasible(j, Pose{0.0, 0.0, -0.1}, 1e-12));
  EXPECT_TRUE(pose_feasible(j, Pose{0.0, 0.0, 0.1}, 1e-12));
  EXPECT_FALSE(pose_feasible(j, Pose{0.0, 0.0, 0.0}, 1e-12));
  EXPECT_FALSE(rotation_clear(j, 0.0, 0.0, -0.1, 0.1, 1e-12));
  EXPECT_FALSE(pose_move_clear(j, Pose{0.0, 0.0, -0.1}, Pose{0.0, 0.0, 0.1}, 1e-12));
  // 0.004 farther the turn is clear, and certified.
  j.walls = {Wall{{{1.101, -3.0}, {1.101, 3.0}}, false}};
  EXPECT_TRUE(rotation_clear(j, 0.0, 0.0, -0.1, 0.1, 1e-12));
}
