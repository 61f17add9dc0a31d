// The third, independent check of the evaluator (issue 5): the free y-intervals read off CGAL's
// exact Minkowski-sum slice at a fixed rotation agree with the closed-form rooms of
// objectives/link_slice. CGAL's disk is a polygon, so two slices bracket the truth: with the
// circumscribed polygon the obstacles are too large (free set inside the true one), with the
// inscribed one too small (free set around it). The closed form must sit between them, and the
// bracket's width must be what the polygon's fit explains.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <vector>

#include "geometry/angles.hpp"
#include "geometry/cspace_slice.hpp"
#include "objectives/link_slice.hpp"
#include "synth/joints/registry.hpp"

namespace vj {
namespace {

// Whether every interval of `inner` lies inside some interval of `outer`, within tol.
bool contained(const std::vector<Interval>& inner, const std::vector<Interval>& outer, double tol, std::string* why) {
  for (const Interval& a : inner) {
    bool found = false;
    for (const Interval& b : outer)
      if (b.lo <= a.lo + tol && a.hi <= b.hi + tol) found = true;
    if (!found) {
      *why = "[" + std::to_string(a.lo) + ", " + std::to_string(a.hi) + "] is in no interval of the outer set";
      return false;
    }
  }
  return true;
}

// The largest distance from an end of an exact interval to the nearest end of the same kind in `other`.
double end_gap(const std::vector<Interval>& exact, const std::vector<Interval>& other) {
  double worst = 0.0;
  for (const Interval& a : exact) {
    double lo = kInf, hi = kInf;
    for (const Interval& b : other) {
      if (std::isfinite(a.lo)) lo = std::min(lo, std::fabs(b.lo - a.lo));
      if (std::isfinite(a.hi)) hi = std::min(hi, std::fabs(b.hi - a.hi));
    }
    if (std::isfinite(a.lo)) worst = std::max(worst, lo);
    if (std::isfinite(a.hi)) worst = std::max(worst, hi);
  }
  return worst;
}

std::vector<Interval> closed_form(const Joint& j, double x, double psi) {
  std::vector<Interval> out;
  feasible_link_y(j, x, psi, SliceOptions{}, out);
  return out;
}

TEST(CSpaceSlice, OneThinWallIsACapsuleOfItsRadius) {
  // A horizontal thin wall from (-5, 0) to (5, 0) and a contact at the reference point: on X = 0
  // the obstacle is (-r, r), so the free set is (-inf, -r] and [r, inf), bracketed by the fits.
  const double r = 0.3;
  const std::vector<Wall> walls{Wall{{{-5.0, 0.0}, {5.0, 0.0}}, false}};
  const std::vector<Contact> contacts{{"c", {0.0, 0.0}, r}};
  CSpaceSliceOptions in, out;
  in.fit = DiskFit::Circumscribed;
  out.fit = DiskFit::Inscribed;
  const auto inner = CSpaceSlice(walls, contacts, 0.0, in).free_y(0.0);
  const auto outer = CSpaceSlice(walls, contacts, 0.0, out).free_y(0.0);
  ASSERT_EQ(inner.size(), 2u);
  ASSERT_EQ(outer.size(), 2u);
  // The disk's top is a vertex of the 48-gon (vertex at angle 90 degrees), so the inscribed fit
  // is exact there to the 1e-12 nudge, and the circumscribed one is off by r (1/cos(pi/48) - 1).
  EXPECT_NEAR(outer[1].lo, r, 1e-11);
  EXPECT_NEAR(inner[1].lo, r / std::cos(kPi / 48), 1e-11);
  EXPECT_NEAR(outer[0].hi, -r, 1e-11);
  EXPECT_TRUE(std::isinf(outer[0].lo) && std::isinf(outer[1].hi));
}

TEST(CSpaceSlice, ContactOffsetShiftsTheObstacle) {
  // The same wall, the contact at a = (1, 2) in the moving frame, turned by psi: the obstacle
  // moves by -R(psi) a, so on X = x the free y starts at r - (R(psi) a).y.
  const double r = 0.25, psi = 0.3;
  const std::vector<Wall> walls{Wall{{{-5.0, 0.0}, {5.0, 0.0}}, false}};
  const std::vector<Contact> contacts{{"c", {1.0, 2.0}, r}};
  CSpaceSliceOptions opt;
  opt.fit = DiskFit::Inscribed;
  const auto free = CSpaceSlice(walls, contacts, psi, opt).free_y(0.5);
  const Vec2 a = rotate(contacts[0].center, psi);
  ASSERT_EQ(free.size(), 2u);
  EXPECT_NEAR(free[1].lo, r - a.y, 1e-11);
  EXPECT_NEAR(free[0].hi, -r - a.y, 1e-11);
}

TEST(CSpaceSlice, APocketTheDiskCannotEnterIsAHoleAndStaysFree) {
  // A C-shaped plate: an outer square of side 6 with a 4 x 4 pocket opening upwards through a
  // mouth 0.4 wide. A disk of radius 0.3 seals the mouth, so the grown plate has a hole: the
  // pocket less 0.3 all round, where the center is free (and unreachable from outside). On
  // X = 0 the closed form finds [-1.7, 1.7] inside and the open space above [3.3, inf) and
  // below (-inf, -3.3]; CGAL's two fits bracket all three.
  const std::vector<Wall> walls{Wall{{{-3, -3}, {3, -3}, {3, 3}, {0.2, 3}, {0.2, 2}, {2, 2}, {2, -2},
                                      {-2, -2}, {-2, 2}, {-0.2, 2}, {-0.2, 3}, {-3, 3}}, true}};
  const std::vector<Contact> contacts{{"c", {0.0, 0.0}, 0.3}};
  Joint j;
  j.theta = kPi / 4;
  j.walls = walls;
  j.contacts = contacts;
  CSpaceSliceOptions in, out;
  in.fit = DiskFit::Circumscribed;
  out.fit = DiskFit::Inscribed;
  const CSpaceSlice inner(walls, contacts, 0.0, in), outer(walls, contacts, 0.0, out);
  bool hole = false;
  for (const SlicePolygon& p : outer.obstacle(0)) hole = hole || !p.holes.empty();
  EXPECT_TRUE(hole);
  for (double x : {0.0, -1.1, 1.37}) {
    std::vector<Interval> exact;
    feasible_link_y(j, x, 0.0, SliceOptions{}, exact);
    ASSERT_EQ(exact.size(), 3u) << x;
    std::string why;
    EXPECT_TRUE(contained(inner.free_y(x), exact, 3e-9, &why)) << x << ": " << why;
    EXPECT_TRUE(contained(exact, outer.free_y(x), 3e-9, &why)) << x << ": " << why;
    EXPECT_NEAR(exact[1].lo, -1.7, 1e-8);
  }
}

struct Case {
  const char* type;
  int variation;
  double play;  // each contact's radius is (1 - play) times the one its walls were placed for
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.type << " variation " << c.variation << ", play " << c.play; }

class CSpaceAgainstClosedForm : public ::testing::TestWithParam<Case> {};

TEST_P(CSpaceAgainstClosedForm, CgalBracketsTheClosedFormRooms) {
  const Case c = GetParam();
  JointParams p;
  p.theta = 60.0 * kDegToRad;
  p.radius = 0.1;
  Joint j = make_joint(c.type, c.variation, p).joint;
  for (Contact& k : j.contacts) k.shape = Circle{circle_radius(k.shape) * (1.0 - c.play)};
  const int n = 96;
  CSpaceSliceOptions in, out;
  in.disk_vertices = out.disk_vertices = n;
  in.fit = DiskFit::Circumscribed;
  out.fit = DiskFit::Inscribed;
  const Interval win = default_window(j);
  const double r = 0.1;
  // Where a curved part of an obstacle (the disk at a wall's end) meets the line, an end moves by
  // at most the chord half-length of the polygon's sagitta: 2 pi r / n; along a straight wall at
  // most the offset error r (1/cos(pi/n) - 1) over |n_y| >= cos(theta). The first dominates.
  const double bound = 2.0 * kPi * r / n;
  // The closed form shrinks each barrier by SliceOptions::tol (1e-9) at both ends, so its rooms
  // may exceed the true ones by that much.
  const double tol = 3.0 * SliceOptions{}.tol;
  int compared = 0;
  double worst = 0.0;
  for (double psi_deg : {0.0, 0.7, -1.5, 4.0}) {
    const double psi = psi_deg * kDegToRad;
    const CSpaceSlice inner(j.walls, j.contacts, psi, in), outer(j.walls, j.contacts, psi, out);
    for (int k = 0; k <= 24; ++k) {
      // Irrational-looking stations avoid lining the sample up with a vertex.
      const double x = win.lo + (win.hi - win.lo) * (k + 0.37) / 25.3;
      const auto exact = closed_form(j, x, psi);
      const auto lo_set = inner.free_y(x), hi_set = outer.free_y(x);
      std::string why;
      EXPECT_TRUE(contained(lo_set, exact, tol, &why)) << c.type << " psi " << psi_deg << " x " << x << ": circumscribed " << why;
      EXPECT_TRUE(contained(exact, hi_set, tol, &why)) << c.type << " psi " << psi_deg << " x " << x << ": exact " << why;
      const double gap = end_gap(exact, hi_set);
      worst = std::max(worst, gap);
      EXPECT_LE(gap, bound) << c.type << " psi " << psi_deg << " x " << x;
      compared += static_cast<int>(exact.size());
    }
  }
  EXPECT_GT(compared, 100);
  RecordProperty("worst_end_gap", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(Library, CSpaceAgainstClosedForm,
                         ::testing::Values(Case{"P2P2", 1, 0.0}, Case{"P2P2", 1, 0.4}, Case{"P1P1", 1, 0.3},
                                           Case{"P1P2", 1, 0.3}, Case{"P2P1", 1, 0.2}),
                         [](const auto& info) {
                           return std::string(info.param.type) + "_play" + std::to_string(static_cast<int>(info.param.play * 100));
                         });

}  // namespace
}  // namespace vj
