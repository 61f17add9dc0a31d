// Issue 26, item 3: ellipses and splines as circular arcs within a certified distance
// (cad/curve_arcs.hpp). Expected values from closed forms (a circle is its own arcs; a curve that
// runs along a circle back and forth or round it more than once) and from independent samples
// of the curve (Cox-de Boor, the ellipse's parametric form), not from the code's own algebra.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <unordered_map>

#include "cad/curve_arcs.hpp"
#include "cad/curve_flatten.hpp"
#include "geometry/angles.hpp"
#include "geometry/wall_piece.hpp"
#include "curve_samples.hpp"

using namespace vj;

namespace {

// The distance from a point to a chain of pieces (a dense polyline, or the arcs), through a grid
// of the pieces' boxes: the rings of cells round the point are searched outwards until the
// nearest piece found is nearer than the next ring.
class Pieces {
 public:
  explicit Pieces(std::vector<WallPiece> pieces) : w_(std::move(pieces)) {
    PieceBox all = piece_box(w_.front());
    for (const WallPiece& w : w_) {
      const PieceBox b = piece_box(w);
      all = {std::min(all.x0, b.x0), std::max(all.x1, b.x1), std::min(all.y0, b.y0), std::max(all.y1, b.y1)};
    }
    x0_ = all.x0, y0_ = all.y0;
    cell_ = std::max({all.x1 - all.x0, all.y1 - all.y0, 1e-9}) / 256.0;
    for (std::size_t k = 0; k < w_.size(); ++k) {
      const PieceBox b = piece_box(w_[k]);
      for (int i = ix(b.x0); i <= ix(b.x1); ++i)
        for (int j = iy(b.y0); j <= iy(b.y1); ++j) cells_[key(i, j)].push_back(k);
    }
  }
  double distance(Vec2 q) const {
    const int ci = ix(q.x), cj = iy(q.y);
    double best = kInf;
    for (int ring = 0; ring < 600; ++ring) {
      for (int i = ci - ring; i <= ci + ring; ++i)
        for (int j = cj - ring; j <= cj + ring; ++j) {
          if (std::max(std::abs(i - ci), std::abs(j - cj)) != ring) continue;
          const auto it = cells_.find(key(i, j));
          if (it == cells_.end()) continue;
          for (std::size_t k : it->second) best = std::min(best, point_piece_distance(q, w_[k]));
        }
      if (best <= ring * cell_) return best;  // every cell not searched is at least ring cells away
    }
    for (const WallPiece& w : w_) best = std::min(best, point_piece_distance(q, w));
    return best;
  }

 private:
  int ix(double x) const { return static_cast<int>(std::floor((x - x0_) / cell_)); }
  int iy(double y) const { return static_cast<int>(std::floor((y - y0_) / cell_)); }
  static long long key(int i, int j) { return (static_cast<long long>(i) << 32) ^ static_cast<unsigned>(j); }
  std::vector<WallPiece> w_;
  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

Pieces polyline(const std::vector<Vec2>& p) {
  std::vector<WallPiece> w;
  for (std::size_t k = 0; k + 1 < p.size(); ++k) w.push_back({p[k], p[k + 1], 0.0});
  return Pieces(std::move(w));
}

Pieces arc_pieces(const ArcCurve& a) {
  std::vector<WallPiece> w;
  for (std::size_t k = 0; k + 1 < a.points.size(); ++k) w.push_back({a.points[k], a.points[k + 1], a.bulges[k]});
  return Pieces(std::move(w));
}

// Points along each piece of the arcs, 9 a piece, its ends included.
std::vector<Vec2> arc_samples(const ArcCurve& a) {
  std::vector<Vec2> out;
  for (std::size_t k = 0; k + 1 < a.points.size(); ++k) {
    const WallPiece w{a.points[k], a.points[k + 1], a.bulges[k]};
    for (int t = 0; t <= 8; ++t) {
      if (w.straight()) {
        out.push_back(w.a + (t / 8.0) * (w.b - w.a));
      } else {
        const Arc arc = piece_arc(w);
        out.push_back(arc.point_at(arc.start + arc.sweep * t / 8.0));
      }
    }
  }
  return out;
}

// Each side of the two-sided distance: the curve's dense samples from the arcs (exact points of
// the curve, so no room), the arcs' samples from the samples' polyline (room for its chords).
void expect_within(const ArcCurve& a, const std::vector<Vec2>& dense, double polyline_room, const std::string& what) {
  double to_arcs = 0.0, to_curve = 0.0;
  const Pieces arcs = arc_pieces(a), curve = polyline(dense);
  for (const Vec2& q : dense) to_arcs = std::max(to_arcs, arcs.distance(q));
  for (const Vec2& q : arc_samples(a)) to_curve = std::max(to_curve, curve.distance(q));
  EXPECT_LE(to_arcs, a.deviation + 1e-12) << what;
  EXPECT_LE(to_curve, a.deviation + polyline_room) << what;
}

// A polynomial in t over [0, T], by its power coefficients (lowest first), in Bernstein form over
// s = t / T in [0, 1]: c_j = sum_{i <= j} C(j, i) / C(n, i) a_i T^i.
std::vector<double> bernstein(const std::vector<double>& power, double T) {
  const int n = static_cast<int>(power.size()) - 1;
  auto choose = [](int a, int b) {
    double c = 1.0;
    for (int i = 1; i <= b; ++i) c = c * (a - b + i) / i;
    return c;
  };
  std::vector<double> c(power.size(), 0.0);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= j; ++i) c[static_cast<std::size_t>(j)] += choose(j, i) / choose(n, i) * power[static_cast<std::size_t>(i)] * std::pow(T, i);
  return c;
}

BezierPiece piece_from_power(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& w, double T) {
  const std::vector<double> bx = bernstein(x, T), by = bernstein(y, T), bw = bernstein(w, T);
  BezierPiece b;
  for (std::size_t i = 0; i < bx.size(); ++i) b.push_back({bx[i], by[i], bw[i]});
  return b;
}

}  // namespace

TEST(CurveArcs, RandomSplinesAreWithinTheirCertifiedDistanceInFewerPiecesThanChords) {
  // The splines of the chord flattener's test: every proof that accepts an arc is checked
  // against 4,000 independent samples, and the arcs' pieces are never more than the chords'
  // (a piece the chords accept, the arcs accept too, at the same halving or before).
  std::mt19937 rng(11);
  long arcs = 0, chords = 0, arc_pieces = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Spline s = random_spline(rng, trial);
    ASSERT_EQ(spline_problem(s), "") << trial;
    for (double tol : {1e-2, 1e-4, 1e-6}) {
      const ArcCurve a = spline_as_arcs(s, tol, 200000);
      const FlatCurve f = flatten_spline(s, tol, 2000000);
      const std::vector<Vec2> dense = dense_spline_samples(s, 4000);
      ASSERT_EQ(a.bulges.size() + 1, a.points.size());
      EXPECT_LT(norm(a.points.front() - dense.front()), 1e-9) << trial;
      EXPECT_LT(norm(a.points.back() - dense.back()), 1e-9) << trial;
      EXPECT_LE(a.deviation, tol) << trial;
      for (double b : a.bulges) EXPECT_LT(std::fabs(b), kMaxBulge);
      expect_within(a, dense, 2e-5, "trial " + std::to_string(trial) + " degree " + std::to_string(s.degree) + " tol " + std::to_string(tol));
      EXPECT_LE(a.points.size(), f.points.size()) << trial;
      if (tol == 1e-6) {
        arcs += static_cast<long>(a.points.size()) - 1;
        chords += static_cast<long>(f.points.size()) - 1;
        for (double b : a.bulges) arc_pieces += b != 0.0;
      }
    }
  }
  // Recorded for docs/cad.md: at 1e-6, pieces as arcs against chords over the 60 splines.
  std::printf("[ 60 splines at 1e-6: %ld pieces as arcs (%ld of them arcs), %ld chords ]\n", arcs, arc_pieces, chords);
  EXPECT_LT(arcs, chords);
}

// Where a drawing's curve meets a line tangentially (a fillet), its first and last arcs keep the
// curve's end tangents, so they stay on the curve's side of the line: the arc through a piece's
// ends and middle leaves the line at a small angle and may cross it by up to the tolerance, and a
// pin that runs along the line with no play meets it (A.2's spline fillets read as blocked; see
// DxfCurves.SplineFilletsReadAsArcsBracketTheFineAnswerInFewerPieces). Random splines: each end
// piece is a segment, or an arc whose end tangent is the curve's there (by Cox-de Boor, not the
// Bezier pieces the reader uses); allowing the three-point arc at the ends fails this (checked).
TEST(CurveArcs, TheEndArcsLeaveAndReachTheCurveAlongItsEndTangents) {
  std::mt19937 rng(27);
  auto angle_between = [](Vec2 p, Vec2 q) { return std::fabs(std::atan2(cross(p, q), dot(p, q))); };
  auto rotated = [](Vec2 v, double a) { return Vec2{std::cos(a) * v.x - std::sin(a) * v.y, std::sin(a) * v.x + std::cos(a) * v.y}; };
  int end_arcs = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Spline s = random_spline(rng, trial);
    if (s.degree < 2) continue;
    // The curve's end tangents by Cox-de Boor, a step of 1e-8 of the domain in.
    const double lo = s.knots[static_cast<std::size_t>(s.degree)], hi = s.knots[s.control.size()], du = 1e-8 * (hi - lo);
    const Vec2 t0 = cox_de_boor(s, lo + du) - cox_de_boor(s, lo), t1 = cox_de_boor(s, hi) - cox_de_boor(s, hi - du);
    for (double tol : {1e-4, 1e-6}) {
      const ArcCurve a = spline_as_arcs(s, tol, 200000);
      const std::size_t n = a.bulges.size();
      const double b0 = a.bulges.front(), b1 = a.bulges.back();
      if (b0 != 0.0) {
        ++end_arcs;
        const Vec2 leaves = rotated(a.points[1] - a.points[0], -2.0 * std::atan(b0));
        EXPECT_LT(angle_between(leaves, t0), 1e-6) << "trial " << trial << " tol " << tol;
      }
      if (b1 != 0.0) {
        ++end_arcs;
        const Vec2 arrives = rotated(a.points[n] - a.points[n - 1], 2.0 * std::atan(b1));
        EXPECT_LT(angle_between(arrives, t1), 1e-6) << "trial " << trial << " tol " << tol;
      }
    }
  }
  EXPECT_GT(end_arcs, 60) << "most end pieces are arcs";
}

TEST(CurveArcs, EllipsesAreWithinTheirCertifiedDistance) {
  for (double ratio : {1.0, 0.5, 0.05, 1.6})
    for (double tol : {1e-4, 1e-7}) {
      const Vec2 major{3.0 * std::cos(0.4), 3.0 * std::sin(0.4)};
      const EllipseArc e{{1.0, -2.0}, major, ratio * perp(major), 0.3, 4.0};
      const ArcCurve a = ellipse_as_arcs(e, tol, 1000000);
      EXPECT_LE(a.deviation, tol);
      std::vector<Vec2> dense;
      for (int k = 0; k <= 200000; ++k) {
        const double t = e.t0 + e.sweep * k / 200000.0;
        dense.push_back(e.center + std::cos(t) * e.major + std::sin(t) * e.minor);
      }
      // The dense polyline's own chords: within (4 / 200000)^2 4.8 / 8 = 2.4e-10 of the ellipse.
      expect_within(a, dense, 1e-9, "ratio " + std::to_string(ratio) + " tol " + std::to_string(tol));
      const long n_chords = ellipse_chord_count(e, tol);
      std::printf("[ ellipse ratio %.2f at %.0e: %zu arcs, %ld chords ]\n", ratio, tol, a.points.size() - 1, n_chords);
      EXPECT_LT(static_cast<long>(a.points.size()) - 1, n_chords);
    }
}

TEST(CurveArcs, ACircleIsItsOwnArcs) {
  // An ellipse with equal axes is a circle: its rational quadratics are its quarter arcs exactly,
  // so each becomes one arc (sweep 4 rad: 3 parts of 4/3 rad), with only rounding left.
  const EllipseArc c{{0.5, 0.25}, {2.0, 0.0}, {0.0, 2.0}, 0.3, 4.0};
  const ArcCurve a = ellipse_as_arcs(c, 1e-9, 1000);
  ASSERT_EQ(a.points.size(), 4u);
  EXPECT_LT(a.deviation, 1e-12);  // the bound's allowance for rounding
  for (std::size_t k = 0; k < 3; ++k) {
    const Arc arc = piece_arc(WallPiece{a.points[k], a.points[k + 1], a.bulges[k]});
    EXPECT_NEAR(arc.radius, 2.0, 1e-12);
    EXPECT_NEAR(arc.center.x, 0.5, 1e-12);
    EXPECT_NEAR(arc.center.y, 0.25, 1e-12);
    EXPECT_NEAR(std::fabs(arc.sweep), 4.0 / 3.0, 1e-12);
  }
}

TEST(CurveArcs, ACurveOnTheCircleThatRunsBackIsNotItsArc) {
  // The quarter circle's rational quadratic C(t) taken at t = phi(s) = (1 + b) s^2 - b s: on the
  // unit circle everywhere (|B| = 1 exactly), but it first runs back past its start, to
  // t = -b^2 / (4 (1 + b)), before it turns. Against the arc from its start to its end the radial
  // bound is 0, and only the monotone step refuses it; the curve as arcs stays within its bound.
  const double w = std::sqrt(0.5), b = 0.3;
  // C(t) = alpha + beta t + gamma t^2 (homogeneous x, y, w).
  const double al[3] = {1, 0, 1}, be[3] = {2 * w - 2, 2 * w, 2 * w - 2}, ga[3] = {1 - 2 * w, 1 - 2 * w, 2 - 2 * w};
  std::vector<double> comp[3];
  for (int d = 0; d < 3; ++d)
    comp[d] = {al[d], -b * be[d], (1 + b) * be[d] + b * b * ga[d], -2 * b * (1 + b) * ga[d], (1 + b) * (1 + b) * ga[d]};
  const BezierPiece piece = piece_from_power(comp[0], comp[1], comp[2], 1.0);
  for (const HPoint& h : piece) ASSERT_GT(h.w, 0.0);
  const Arc quarter = piece_arc(WallPiece{{1, 0}, {0, 1}, std::tan(kPi / 8)});
  EXPECT_EQ(piece_arc_deviation(piece, quarter, +1), -1.0);
  // As a spline: the arcs found hold the curve, the part that runs back included.
  Spline s{4, {0, 0, 0, 0, 0, 1, 1, 1, 1, 1}, {}, {}};
  for (const HPoint& h : piece) {
    s.control.push_back(h.point());
    s.weights.push_back(h.w);
  }
  const ArcCurve a = spline_as_arcs(s, 1e-6, 100000);
  std::vector<Vec2> dense = dense_spline_samples(s, 20000);
  const double back = -b * b / (4 * (1 + b));  // the least t
  double least_y = 0.0;
  for (const Vec2& q : dense) least_y = std::min(least_y, q.y);
  EXPECT_LT(least_y, -0.01) << "the curve runs back below its start (t = " << back << ")";
  expect_within(a, dense, 1e-8, "the curve that runs back");
}

TEST(CurveArcs, ACurveThatGoesRoundTheCircleIsNotItsArc) {
  // ((1 + i t) / |1 + i t|)^8 = (1 + i t)^8 / (1 + t^2)^4: on the unit circle, at polar angle
  // 8 atan(t), turning one way throughout. Over t in [0, tan(50 deg)] it goes 400 deg round, from
  // 0 deg to 40 deg: radially 0 from the 40 deg arc and monotone, but 2 away from it on the far
  // side. Only the half-plane step refuses it.
  std::vector<double> x(9, 0.0), y(9, 0.0), wt(9, 0.0);
  std::complex<double> p[9];  // (1 + i t)^8's coefficients: C(8, k) i^k
  double c = 1.0;
  for (int k = 0; k <= 8; ++k) {
    p[k] = c * std::pow(std::complex<double>(0, 1), k);
    c = c * (8 - k) / (k + 1);
    x[static_cast<std::size_t>(k)] = p[k].real();
    y[static_cast<std::size_t>(k)] = p[k].imag();
  }
  const double w4[9] = {1, 0, 4, 0, 6, 0, 4, 0, 1};  // (1 + t^2)^4
  for (int k = 0; k <= 8; ++k) wt[static_cast<std::size_t>(k)] = w4[k];
  const BezierPiece piece = piece_from_power(x, y, wt, std::tan(50 * kDegToRad));
  for (const HPoint& h : piece) ASSERT_GT(h.w, 0.0);
  const Vec2 end = piece.back().point();
  EXPECT_NEAR(std::atan2(end.y, end.x), 40 * kDegToRad, 1e-12);
  const Arc short_arc = piece_arc(WallPiece{{1, 0}, end, std::tan(10 * kDegToRad)});
  EXPECT_NEAR(short_arc.radius, 1.0, 1e-12);
  EXPECT_EQ(piece_arc_deviation(piece, short_arc, +1), -1.0);
}

TEST(CurveArcs, TheRadialBoundHoldsOnRandomPieces) {
  // Random rational pieces of degrees 2 to 6 near a circle, their weights between 0.2 and 3: where
  // the proof accepts the arc, its bound is at least the largest radial distance of 2,000 samples.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ang(0.0, 2.0 * kPi), jitter(-0.02, 0.02), wt(0.2, 3.0), sweep(0.3, 2.5);
  int accepted = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 2 + trial % 5;
    const double a0 = ang(rng), s = sweep(rng);
    BezierPiece b;
    for (int i = 0; i <= n; ++i) {
      const double t = a0 + s * i / n, w = wt(rng);
      const Vec2 q = (1.0 + jitter(rng)) * Vec2{std::cos(t), std::sin(t)};
      b.push_back({w * q.x, w * q.y, w});
    }
    const Vec2 start = b.front().point(), end = b.back().point();
    const Arc arc = piece_arc(WallPiece{start, end, std::tan(s / 4)});
    const double d = piece_arc_deviation(b, arc, +1);
    if (d < 0.0) continue;
    ++accepted;
    double worst = 0.0;
    for (int k = 0; k <= 2000; ++k) {
      BezierPiece level = b;
      const double t = k / 2000.0;
      while (level.size() > 1) {
        for (std::size_t i = 0; i + 1 < level.size(); ++i) level[i] = mix(level[i], level[i + 1], t);
        level.pop_back();
      }
      worst = std::max(worst, std::fabs(norm(level[0].point() - arc.center) - arc.radius));
    }
    EXPECT_GE(d, worst) << trial;
  }
  EXPECT_GT(accepted, 50);
}
