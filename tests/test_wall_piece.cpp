// The closed-form queries on an arc wall edge (geometry/wall_piece.hpp), each against the arc
// sampled densely (an independent method: a minimum over 20,000 points of the arc is within the
// sampling's half-step of the true one, and never below it).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/wall_piece.hpp"

using namespace vj;

namespace {
constexpr double kPi = 3.141592653589793;

std::vector<Vec2> sample(const WallPiece& w, int n = 20000) {
  const Arc arc = piece_arc(w);
  std::vector<Vec2> pts;
  for (int k = 0; k <= n; ++k) pts.push_back(arc.point_at(arc.start + arc.sweep * k / n));
  return pts;
}
double sampled_point_distance(Vec2 p, const std::vector<Vec2>& pts) {
  double d = kInf;
  for (Vec2 q : pts) d = std::min(d, norm(p - q));
  return d;
}
// The largest gap between neighbouring samples: how far above the true minimum a sampled one can be.
double step(const std::vector<Vec2>& pts) {
  double s = 0.0;
  for (std::size_t k = 1; k < pts.size(); ++k) s = std::max(s, norm(pts[k] - pts[k - 1]));
  return s;
}
WallPiece random_piece(std::mt19937& rng) {
  std::uniform_real_distribution<double> c(-2.0, 2.0), b(-1.0, 1.0);
  double bulge = b(rng);
  if (std::fabs(bulge) < 0.05) bulge = 0.5;
  return {{c(rng), c(rng)}, {c(rng), c(rng)}, bulge};
}
}  // namespace

// DXF's bulge: tan(sweep / 4), positive counter-clockwise from a to b.
TEST(WallPiece, ABulgeOfOneIsAHalfCircleOnItsSide) {
  const WallPiece up{{1, 0}, {-1, 0}, 1.0}, down{{1, 0}, {-1, 0}, -1.0};
  for (const WallPiece& w : {up, down}) {
    const Arc a = piece_arc(w);
    EXPECT_NEAR(a.center.x, 0.0, 1e-15);
    EXPECT_NEAR(a.center.y, 0.0, 1e-15);
    EXPECT_NEAR(a.radius, 1.0, 1e-15);
    EXPECT_NEAR(a.sweep, kPi, 1e-15);
    const Vec2 mid = a.point_at(a.start + 0.5 * a.sweep);
    EXPECT_NEAR(mid.y, w.bulge > 0 ? 1.0 : -1.0, 1e-15);  // counter-clockwise from (1, 0) passes (0, 1)
  }
  const Arc q = piece_arc({{1, 0}, {0, 1}, std::tan(kPi / 8)});  // a quarter circle
  EXPECT_NEAR(q.radius, 1.0, 1e-14);
  EXPECT_NEAR(norm(q.center), 0.0, 1e-14);
  const PieceBox b = piece_box({{1, 0}, {-1, 0}, 1.0});
  EXPECT_NEAR(b.y1, 1.0, 1e-15);  // the top of the half circle, past both ends
  EXPECT_NEAR(b.y0, 0.0, 1e-15);
}

TEST(WallPiece, DistancesAreThoseOfTheSampledArc) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> c(-3.0, 3.0);
  for (int trial = 0; trial < 300; ++trial) {
    const WallPiece w = random_piece(rng);
    const std::vector<Vec2> pts = sample(w);
    const double h = step(pts);
    const Vec2 p{c(rng), c(rng)}, q{c(rng), c(rng)};
    const double dp = point_piece_distance(p, w), sp = sampled_point_distance(p, pts);
    EXPECT_LE(dp, sp + 1e-12);
    EXPECT_GE(dp, sp - h);
    const PiecePoint foot = closest_on_piece(p, w);
    EXPECT_NEAR(norm(foot.point - p), dp, 1e-12);
    EXPECT_LE(sampled_point_distance(foot.point, pts), h);  // the foot is on the arc
    // A segment: the sampled arc against the exact point-segment distance.
    double ss = kInf;
    for (Vec2 s : pts) ss = std::min(ss, point_segment_distance(s, p, q).distance);
    const double ds = segment_piece_distance(p, q, w);
    EXPECT_LE(ds, ss + 1e-12);
    EXPECT_GE(ds, ss - h);
    // Another arc: both sampled.
    const WallPiece v = random_piece(rng);
    const Arc av = piece_arc(v);
    const std::vector<Vec2> pv = sample(v, 2000);
    double sa = kInf;
    for (Vec2 s : pv) sa = std::min(sa, point_piece_distance(s, w));
    const double da = arc_arc_distance(av, piece_arc(w));
    EXPECT_LE(da, sa + 1e-12) << trial;
    EXPECT_GE(da, sa - step(pv)) << trial;
    EXPECT_NEAR(arc_arc_distance(piece_arc(w), av), da, 1e-12);  // symmetric
    (void)av;
  }
}

// The neighbourhood of radius rho met by X = u: a point of the line is in one of the intervals
// exactly when it is closer than rho to the arc (points within 1e-9 of the boundary skipped).
TEST(WallPiece, TheNeighbourhoodOnAVerticalLineIsExact) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> c(-3.0, 3.0), rr(0.01, 1.5);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const WallPiece w = random_piece(rng);
    const double rho = rr(rng), u = c(rng);
    std::vector<Interval> parts;
    piece_on_vertical_line(w, rho, u, parts);
    for (int k = 0; k < 200; ++k) {
      const double y = -5.0 + 10.0 * k / 199.0;
      const double d = point_piece_distance({u, y}, w);
      if (std::fabs(d - rho) < 1e-9) continue;
      bool in = false;
      for (const Interval& s : parts) in = in || (s.lo <= y && y <= s.hi);
      EXPECT_EQ(in, d < rho) << trial << " y " << y << " d " << d;
      (d < rho ? inside : outside)++;
    }
  }
  EXPECT_GT(inside, 5000);
  EXPECT_GT(outside, 5000);
}

// A circle of radius 1 drawn as two half-circle arcs (and a rounded square: four quarter arcs and
// four lines): the even-odd crossings on vertical and horizontal lines give the inside exactly.
TEST(WallPiece, CrossingsGiveTheInsideOfAPlateWithArcs) {
  Wall disk{{{1, 0}, {-1, 0}}, true, {1.0, 1.0}};
  const double t8 = std::tan(kPi / 8);
  Wall rounded{{{1, 0}, {2, 0}, {3, 1}, {3, 2}, {2, 3}, {1, 3}, {0, 2}, {0, 1}}, true, {0, t8, 0, t8, 0, t8, 0, t8}};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> c(-1.5, 3.5);
  for (int k = 0; k < 20000; ++k) {
    const Vec2 p{c(rng), c(rng)};
    const bool in_disk = norm(p) < 1.0;
    // Rounded square [0, 3]^2 with corners of radius 1 about (1, 1), (2, 1), (2, 2), (1, 2).
    const Vec2 q{std::clamp(p.x, 1.0, 2.0), std::clamp(p.y, 1.0, 2.0)};
    const bool in_rounded = norm(p - q) < 1.0;
    if (std::fabs(norm(p) - 1.0) > 1e-12) EXPECT_EQ(point_in_polygon(p, disk), in_disk) << p.x << " " << p.y;
    if (std::fabs(norm(p - q) - 1.0) > 1e-12) EXPECT_EQ(point_in_polygon(p, rounded), in_rounded) << p.x << " " << p.y;
    // The vertical line through p: p is inside where an odd number of crossings lie above it.
    for (const Wall* w : {&disk, &rounded}) {
      std::vector<double> ys;
      for (std::size_t e = 0; e < w->edge_count(); ++e) piece_crossings_vertical(w->piece(e), p.x, ys);
      int above = 0;
      for (double y : ys) above += y > p.y;
      const bool truth = w == &disk ? in_disk : in_rounded;
      const double margin = w == &disk ? std::fabs(norm(p) - 1.0) : std::fabs(norm(p - q) - 1.0);
      if (margin > 1e-12) EXPECT_EQ(above % 2 == 1, truth) << p.x << " " << p.y;
    }
  }
}

// The first parameter at which a moving point comes within `need` of the arc, against bisection
// on the sampled distance along a fine grid of the segment.
TEST(WallPiece, TheFirstApproachAlongASegmentIsInClosedForm) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> c(-3.0, 3.0), nn(0.05, 0.8);
  int hits = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const WallPiece w = random_piece(rng);
    const Vec2 p0{c(rng), c(rng)}, p1{c(rng), c(rng)};
    const double need = nn(rng);
    const double s = first_within_arc(p0, p1, w, need);
    // The grid's first point within `need` lies at or just after s.
    double grid = -1.0;
    for (int k = 0; k <= 100000; ++k) {
      const double t = k / 100000.0;
      if (point_piece_distance(p0 + t * (p1 - p0), w) < need) {
        grid = t;
        break;
      }
    }
    if (grid < 0.0) {
      EXPECT_LT(s, 0.0) << trial;
      continue;
    }
    ++hits;
    EXPECT_GE(s, 0.0) << trial;
    EXPECT_LE(s, grid + 1e-12) << trial;
    EXPECT_GE(s, grid - 1.01e-5) << trial;
  }
  EXPECT_GT(hits, 50);
}

// Chords within the tolerance: every chord's middle is within tol of the arc, every vertex on it.
TEST(WallPiece, FlattenedArcsStayWithinTheirTolerance) {
  Wall w{{{1, 0}, {-1, 0}, {-1, -2}}, false, {1.0, -0.3}};
  const Wall f = flattened(w, 1e-4);
  ASSERT_GT(f.points.size(), 20u);
  EXPECT_FALSE(f.has_arcs());
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < f.points.size(); ++k) {
    const Vec2 m = 0.5 * (f.points[k] + f.points[k + 1]);
    double d = kInf;
    for (std::size_t e = 0; e < w.edge_count(); ++e) d = std::min(d, point_piece_distance(m, w.piece(e)));
    worst = std::max(worst, d);
    double v = kInf;
    for (std::size_t e = 0; e < w.edge_count(); ++e) v = std::min(v, point_piece_distance(f.points[k], w.piece(e)));
    EXPECT_LT(v, 1e-12);
  }
  EXPECT_LE(worst, 1e-4);
  EXPECT_GT(worst, 0.25e-4);  // not needlessly fine
}
