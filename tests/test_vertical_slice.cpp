// The rooms on a vertical line against direct point tests (seeded), and the capsule cases.
#include <gtest/gtest.h>

#include <random>

#include "geometry/distance.hpp"
#include "geometry/vertical_slice.hpp"

using namespace vj;

TEST(VerticalSlice, CapsuleOfHorizontalSegment) {
  const Interval c = capsule_on_vertical_line({0, 0}, {2, 0}, 0.5, 1.0);
  EXPECT_DOUBLE_EQ(c.lo, -0.5);
  EXPECT_DOUBLE_EQ(c.hi, 0.5);
  const Interval e = capsule_on_vertical_line({0, 0}, {2, 0}, 0.5, 2.3);  // end disk
  EXPECT_NEAR(e.hi, std::sqrt(0.25 - 0.09), 1e-15);
  EXPECT_TRUE(capsule_on_vertical_line({0, 0}, {2, 0}, 0.5, 2.6).empty());
}

TEST(VerticalSlice, RoomsAgreeWithPointTests) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const std::vector<Wall> walls = {Wall{{{-1.5, 0.3}, {0.2, 0.5}, {1.1, 1.8}}, false},
                                   Wall{{{-0.5, -1.5}, {1.0, -1.2}, {0.4, -0.2}}, true}};
  SliceOptions opt;
  opt.tol = 1e-12;
  std::vector<Interval> rooms;
  for (int k = 0; k < 300; ++k) {
    const double x = u(rng), r = 0.05 + 0.2 * std::fabs(u(rng));
    rooms_on_vertical_line(walls, r, x, opt, rooms);
    for (int s = 0; s < 50; ++s) {
      const double y = u(rng);
      bool free_pt = true;
      for (const Wall& w : walls) {
        const auto d = point_wall_distance({x, y}, w);
        if (d.distance < r || d.inside) free_pt = false;
      }
      bool in_room = false;
      for (const Interval& room : rooms) in_room = in_room || room.contains(y);
      EXPECT_EQ(free_pt, in_room) << "x=" << x << " y=" << y << " r=" << r;
    }
  }
}

// A near-vertical edge (a mirror can leave d.x ~ 1e-15) must give the vertical edge's interval.
TEST(VerticalSlice, NearVerticalSegmentIsStable) {
  // X = -0.97 is .03 from the edge: the end disks reach sqrt(.05^2 - .03^2) = .04 past its ends.
  const Interval exact = capsule_on_vertical_line({-1.0, 0.8}, {-1.0, 60.0}, 0.05, -0.97);
  const Interval near = capsule_on_vertical_line({-1.0, 0.8}, {-1.0 + 1.8e-15, 60.0}, 0.05, -0.97);
  EXPECT_NEAR(exact.lo, 0.76, 1e-12);
  EXPECT_NEAR(exact.hi, 60.04, 1e-12);
  EXPECT_NEAR(near.lo, exact.lo, 1e-9);
  EXPECT_NEAR(near.hi, exact.hi, 1e-9);
}
