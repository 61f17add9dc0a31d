// Issue 26, items 1 and 3 (in part): CIRCLE, ELLIPSE and SPLINE read as walls, each within a
// certified distance of the curve drawn, and the drawing's own answer bracketed by it. Expected
// values from closed forms (a NURBS circle, an ellipse's implicit equation) and from an
// independent evaluation of the spline (the Cox-de Boor recursion, not the knot insertion the
// reader uses).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

#include "cad/curve_flatten.hpp"
#include "cad/dxf_read.hpp"
#include "geometry/clip.hpp"
#include "geometry/angles.hpp"
#include "geometry/distance.hpp"
#include "objectives/evaluate.hpp"
#include "synth/io/drawn_bracket.hpp"
#include "synth/io/geometry_file.hpp"
#include "synth/io/input_error.hpp"
#include "synth/joints/p2p2.hpp"
#include "synth/joints/registry.hpp"
#include "cli_run.hpp"
#include "worlds.hpp"
#include "detailed_profiles.hpp"
#include "curve_samples.hpp"

using namespace vj;

namespace {

double distance_to_polyline(Vec2 p, const std::vector<Vec2>& poly) {
  double d = norm(p - poly[0]);
  for (std::size_t k = 0; k + 1 < poly.size(); ++k) d = std::min(d, point_segment_distance(p, poly[k], poly[k + 1]).distance);
  return d;
}

// The two-sided distance between the flattened points and the curve's dense independent samples:
// every sample within it of the chords, and every chord within it of the samples' polyline.
double hausdorff(const std::vector<Vec2>& chords, const std::vector<Vec2>& dense) {
  double d = 0.0;
  for (const Vec2& q : dense) d = std::max(d, distance_to_polyline(q, chords));
  for (std::size_t k = 0; k + 1 < chords.size(); ++k)
    for (int t = 0; t <= 8; ++t) d = std::max(d, distance_to_polyline(chords[k] + (t / 8.0) * (chords[k + 1] - chords[k]), dense));
  return d;
}

std::string dxf_file(const std::string& entities, const std::string& name) {
  const std::string path = (std::filesystem::temp_directory_path() / ("vj_curves_" + name + "_" + std::to_string(::getpid()) + ".dxf")).string();
  std::ofstream(path, std::ios::binary) << "0\nSECTION\n2\nHEADER\n9\n$INSUNITS\n70\n4\n0\nENDSEC\n0\nSECTION\n2\nENTITIES\n" + entities +
                                               "0\nENDSEC\n0\nEOF\n";
  return path;
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// A SPLINE entity in DXF groups: 70 flags (8 planar, 4 rational), 71 degree, 72/73/74 counts,
// 40 knots, 10/20/30 control points each followed by its 41 weight.
std::string spline_entity(const Spline& s, const std::string& layer) {
  std::string e = "0\nSPLINE\n8\n" + layer + "\n70\n" + std::to_string(s.weights.empty() ? 8 : 12) + "\n71\n" + std::to_string(s.degree) +
                  "\n72\n" + std::to_string(s.knots.size()) + "\n73\n" + std::to_string(s.control.size()) + "\n74\n0\n";
  for (double k : s.knots) e += "40\n" + num(k) + "\n";
  for (std::size_t i = 0; i < s.control.size(); ++i) {
    e += "10\n" + num(s.control[i].x) + "\n20\n" + num(s.control[i].y) + "\n30\n0\n";
    if (!s.weights.empty()) e += "41\n" + num(s.weights[i]) + "\n";
  }
  return e;
}

Spline quarter_circle() {  // the unit quarter circle, exactly, as a rational quadratic
  return Spline{2, {0, 0, 0, 1, 1, 1}, {{1, 0}, {1, 1}, {0, 1}}, {1.0, std::sqrt(0.5), 1.0}};
}
}  // namespace

TEST(DxfCurves, ANurbsCircleFlattensOntoTheCircleWithinTheTolerance) {
  for (double tol : {1e-2, 1e-4, 1e-7}) {
    const FlatCurve f = flatten_spline(quarter_circle(), tol, 100000);
    ASSERT_GE(f.points.size(), 2u);
    EXPECT_LE(f.deviation, tol);
    for (const Vec2& p : f.points) EXPECT_NEAR(norm(p), 1.0, 1e-14);  // every vertex on the circle
    // Each chord of the unit circle stays within its sagitta 1 - sqrt(1 - c^2 / 4) of the arc.
    double worst = 0.0;
    for (std::size_t k = 0; k + 1 < f.points.size(); ++k) {
      const double c = norm(f.points[k + 1] - f.points[k]);
      worst = std::max(worst, 1.0 - std::sqrt(1.0 - c * c / 4.0));
    }
    EXPECT_LE(worst, tol) << tol;
    EXPECT_GT(worst, tol / 64.0) << "far finer than asked: " << tol;  // halvings overshoot by at most 4 each
    EXPECT_NEAR(f.points.front().x, 1.0, 1e-15);
    EXPECT_NEAR(f.points.back().y, 1.0, 1e-15);
  }
  // The whole circle: nine control points, knots doubled at the quarters.
  const double w = std::sqrt(0.5);
  const Spline full{2, {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1},
                    {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}},
                    {1, w, 1, w, 1, w, 1, w, 1}};
  const FlatCurve f = flatten_spline(full, 1e-5, 100000);
  for (const Vec2& p : f.points) EXPECT_NEAR(norm(p), 1.0, 1e-14);
  EXPECT_NEAR(norm(f.points.front() - f.points.back()), 0.0, 1e-15);
}

TEST(DxfCurves, RandomSplinesAgreeWithCoxDeBoorWithinTheStatedDistance) {
  // Degrees 1 to 5, clamped and unclamped (uniform, periodic-style) knots with repeats, rational and
  // not: the flattened points against 4,000 independent samples of the curve.
  std::mt19937 rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    const Spline s = random_spline(rng, trial);
    const bool clamped = trial % 2 == 0;
    ASSERT_EQ(spline_problem(s), "") << trial;
    const double tol = trial % 4 == 0 ? 1e-2 : 1e-4;
    const FlatCurve f = flatten_spline(s, tol, 200000);
    const std::vector<Vec2> dense = dense_spline_samples(s, 4000);
    EXPECT_LT(norm(f.points.front() - dense.front()), 1e-9) << trial;
    EXPECT_LT(norm(f.points.back() - dense.back()), 1e-9) << trial;
    EXPECT_LE(f.deviation, tol) << trial;
    // The dense samples' own chords are within a few 1e-6 of the curve here (4,000 of a curve
    // about 20 long): the bound, checked against them, gets that much room.
    EXPECT_LE(hausdorff(f.points, dense), tol + 2e-5) << "trial " << trial << " degree " << s.degree << (clamped ? " clamped" : " unclamped");
  }
  // Degree 1 is its control polygon.
  const Spline line{1, {0, 0, 1, 2, 2}, {{0, 0}, {1, 2}, {3, 1}}, {}};
  const FlatCurve f = flatten_spline(line, 1e-9, 100);
  ASSERT_EQ(f.points.size(), 3u);
  EXPECT_EQ(f.points[1].x, 1.0);
  EXPECT_EQ(f.points[1].y, 2.0);
  EXPECT_EQ(f.deviation, 0.0);
}

TEST(DxfCurves, BadSplinesAreNamed) {
  Spline s = quarter_circle();
  EXPECT_EQ(spline_problem(s), "");
  s.degree = 0;
  EXPECT_NE(spline_problem(s).find("degree 0"), std::string::npos);
  s = quarter_circle();
  s.knots.pop_back();
  EXPECT_NE(spline_problem(s).find("5 knots for 3 control points of degree 2; expected 6"), std::string::npos);
  s = quarter_circle();
  s.knots = {0, 0, 1, 0.5, 1, 1};
  EXPECT_NE(spline_problem(s).find("non-decreasing"), std::string::npos);
  s = quarter_circle();
  s.weights[1] = 0.0;
  EXPECT_NE(spline_problem(s).find("weights > 0"), std::string::npos);
  s = quarter_circle();
  s.knots = {0, 0, 0, 0, 1, 1};
  EXPECT_NE(spline_problem(s).find("empty parameter domain"), std::string::npos);
  // A knot repeated beyond the degree inside the domain breaks the curve.
  s = Spline{1, {0, 0, 1, 1, 2, 2}, {{0, 0}, {1, 0}, {1, 1}, {2, 1}}, {}};
  EXPECT_NE(spline_problem(s).find("repeated 2 times inside the domain"), std::string::npos) << spline_problem(s);
}

TEST(DxfCurves, EllipsesFlattenWithinTheirBound) {
  // |p''| <= a: chords at parameter steps h stay within h^2 a / 8; checked by dense samples and,
  // for the vertices, by the implicit equation (x/a)^2 + (y/b)^2 = 1 in the ellipse's frame.
  for (double ratio : {1.0, 0.5, 0.05, 1.6}) {  // 1.6: beyond the format's 1, as some files write
    const Vec2 major{3.0 * std::cos(0.4), 3.0 * std::sin(0.4)};
    const EllipseArc e{{1.0, -2.0}, major, ratio * perp(major), 0.3, 4.0};
    const double tol = 1e-4;
    const long n = ellipse_chord_count(e, tol);
    EXPECT_LE(ellipse_chord_deviation(e, n), tol);
    const std::vector<Vec2> pts = flatten_ellipse(e, tol);
    ASSERT_EQ(pts.size(), static_cast<std::size_t>(n) + 1);
    const Vec2 ua = (1.0 / 3.0) * major, ub = perp(ua);
    for (const Vec2& p : pts) {
      const double x = dot(p - e.center, ua) / 3.0, y = dot(p - e.center, ub) / (3.0 * ratio);
      EXPECT_NEAR(x * x + y * y, 1.0, 1e-12);
    }
    std::vector<Vec2> dense;
    for (int k = 0; k <= 20000; ++k) {
      const double t = e.t0 + e.sweep * k / 20000.0;
      dense.push_back(e.center + std::cos(t) * e.major + std::sin(t) * e.minor);
    }
    EXPECT_LE(hausdorff(pts, dense), tol + 1e-7) << ratio;
  }
}

TEST(DxfCurves, CirclesEllipsesAndSplinesAreReadAsWalls) {
  // A plate 0 <= x <= 4, 0 <= y <= 2 drawn with its top edge a straight cubic SPLINE (collinear
  // control points) reads as the same rectangle as with a LINE.
  const std::string sides = "0\nLINE\n8\nP\n10\n0\n20\n0\n11\n4\n21\n0\n0\nLINE\n8\nP\n10\n4\n20\n0\n11\n4\n21\n2\n"
                            "0\nLINE\n8\nP\n10\n0\n20\n2\n11\n0\n21\n0\n";
  const Spline top{3, {0, 0, 0, 0, 1, 1, 1, 1}, {{4, 2}, {3, 2}, {1.5, 2}, {0, 2}}, {}};
  const DxfWalls a = read_walls_dxf(dxf_file(sides + spline_entity(top, "P"), "plate"), "P", 1e-6);
  ASSERT_EQ(a.walls.size(), 1u);
  EXPECT_TRUE(a.walls[0].closed);
  EXPECT_EQ(a.walls[0].points.size(), 4u) << "the straight spline's points merge into one edge";
  EXPECT_TRUE(a.warnings.empty()) << ::testing::PrintToString(a.warnings);
  // The rational quarter circle read from the file: its weights reach the reader (vertices on the circle).
  const DxfWalls q = read_walls_dxf(dxf_file(spline_entity(quarter_circle(), "Q"), "nurbs"), "Q", 1e-5);
  ASSERT_EQ(q.walls.size(), 1u);
  for (const Vec2& p : q.walls[0].points) EXPECT_NEAR(norm(p), 1.0, 1e-12);
  EXPECT_GT(q.deviation, 0.0);
  EXPECT_LE(q.deviation, 1e-5);
  // A CIRCLE is a closed plate (a post), within the tolerance; a mirrored one about (-x, y).
  const DxfWalls c = read_walls_dxf(dxf_file("0\nCIRCLE\n8\nC\n10\n5\n20\n1\n40\n2\n210\n0\n220\n0\n230\n-1\n", "circle"), "C", 1e-4);
  ASSERT_EQ(c.walls.size(), 1u);
  EXPECT_TRUE(c.walls[0].closed);
  for (const Vec2& p : c.walls[0].points) EXPECT_NEAR(norm(p - Vec2{-5, 1}), 2.0, 1e-12);
  EXPECT_LE(c.deviation, 1e-4);
  // An ELLIPSE, whole (parameters 0 to 2 pi written to 12 digits) and mirrored: minor axis turned the other way.
  const std::string ell = "0\nELLIPSE\n8\nE\n10\n1\n20\n1\n30\n0\n11\n2\n21\n0\n31\n0\n40\n0.5\n41\n0\n42\n6.28318530718\n";
  const DxfWalls e = read_walls_dxf(dxf_file(ell, "ellipse"), "E", 1e-4);
  ASSERT_EQ(e.walls.size(), 1u);
  EXPECT_TRUE(e.walls[0].closed) << "a whole ellipse is a closed plate, not a sliver";
  for (const Vec2& p : e.walls[0].points) EXPECT_NEAR(std::pow((p.x - 1) / 2, 2) + std::pow(p.y - 1, 2), 1.0, 1e-12);
  const std::string half = "0\nELLIPSE\n8\nE\n10\n0\n20\n0\n30\n0\n11\n2\n21\n0\n31\n0\n40\n0.5\n41\n0\n42\n3.14159265358979\n";
  const DxfWalls up = read_walls_dxf(dxf_file(half, "half"), "E", 1e-4);
  const DxfWalls down = read_walls_dxf(dxf_file(half + "210\n0\n220\n0\n230\n-1\n", "halfm"), "E", 1e-4);
  double up_y = 0.0, down_y = 0.0;
  for (const Vec2& p : up.walls[0].points) up_y = std::max(up_y, p.y);
  for (const Vec2& p : down.walls[0].points) down_y = std::min(down_y, p.y);
  EXPECT_NEAR(up_y, 1.0, 1e-6);     // counter-clockwise from +x: the upper half
  EXPECT_NEAR(down_y, -1.0, 1e-6);  // mirrored: the lower half
  // A spline by fit points only is named, not read.
  const std::string fit = "0\nSPLINE\n8\nP\n70\n8\n71\n3\n72\n0\n73\n0\n74\n3\n11\n0\n21\n0\n31\n0\n11\n1\n21\n1\n31\n0\n11\n2\n21\n0\n31\n0\n";
  const DxfWalls w = read_walls_dxf(dxf_file(sides + fit, "fit"), "P", 1e-4);
  ASSERT_FALSE(w.warnings.empty());
  EXPECT_NE(w.warnings[0].find("given by 3 fit points and no control points not read"), std::string::npos) << w.warnings[0];
}

TEST(DxfCurves, AHoleInAPlateIsNamedAndAPinInACutOutRefused) {
  namespace fs = std::filesystem;
  const fs::path d = vj::test::scratch_dir("vj_dxf_curves", "holes");
  // A.2's joint; its plates exported, then a mounting hole drawn inside the upper plate and a
  // cut-out around pin c1 inside a large plate drawn around everything.
  ASSERT_EQ(vj::test::run_vjsynth("geometry P2P2 -o " + (d / "a2.json").string(), nullptr, "vj_dxf_curves"), 0);
  ASSERT_EQ(vj::test::run_vjsynth("export " + (d / "a2.json").string() + " --dxf " + (d / "a2.dxf").string(), nullptr, "vj_dxf_curves"), 0);
  std::ifstream in(d / "a2.dxf");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  auto with = [&](const std::string& extra, const std::string& name) {
    std::string t = text;
    t.insert(t.find("  0\nENDSEC", t.find("ENTITIES")), extra);
    std::ofstream(d / name) << t;
    return (d / name).string();
  };
  const std::string hole = with("0\nCIRCLE\n8\nSTATIONARY_LINK\n10\n-2\n20\n4\n40\n0.2\n", "hole.dxf");
  const std::string eval = "eval " + (d / "a2.json").string() + " --no-reachable --walls-dxf ";
  std::string out, plain;
  ASSERT_EQ(vj::test::run_vjsynth(eval + (d / "a2.dxf").string() + " --json", &plain, "vj_dxf_curves"), 0) << plain;
  EXPECT_EQ(vj::test::run_vjsynth(eval + hole + " --strict", &out, "vj_dxf_curves"), 0) << out;
  EXPECT_NE(out.find("note: " + hole + ": 1 closed loop on layer \"STATIONARY_LINK\" lies inside another"), std::string::npos) << out;
  EXPECT_EQ(vj::test::run_vjsynth(eval + hole + " --json", &out, "vj_dxf_curves"), 0);
  auto rotation = [](const std::string& json) { return json.substr(json.find("\"max_undesired_rotation_rad\""), 60); };
  EXPECT_EQ(rotation(out), rotation(plain)) << "a hole in a plate changes nothing";
  // Pin c1 (A.2: at (-0.6247, -0.5)) in a round cut-out of a plate drawn around the joint.
  const std::string around = "0\nLWPOLYLINE\n8\nSTATIONARY_LINK\n90\n4\n70\n1\n10\n-20\n20\n-20\n10\n20\n20\n-20\n10\n20\n20\n20\n10\n-20\n20\n20\n";
  const std::string cut = with(around + "0\nCIRCLE\n8\nSTATIONARY_LINK\n10\n-0.6247\n20\n-0.5\n40\n0.15\n", "cut.dxf");
  EXPECT_EQ(vj::test::run_vjsynth(eval + cut, &out, "vj_dxf_curves"), 2) << out;
  EXPECT_NE(out.find(cut + ": contact c1 sits inside a closed loop"), std::string::npos) << out;
}

namespace {
// The closed polygon with its corners inside `box` filleted (tests/detailed_profiles.hpp) as an LWPOLYLINE.
std::string filleted_lwpolyline(const std::vector<Vec2>& p, double rho, const Box& box, const std::string& layer) {
  const std::vector<std::pair<Vec2, double>> out = vj::test::filleted_bulges(p, rho, box);
  std::string e = "0\nLWPOLYLINE\n8\n" + layer + "\n90\n" + std::to_string(out.size()) + "\n70\n1\n";
  for (const auto& [q, b] : out) e += "10\n" + num(q.x) + "\n20\n" + num(q.y) + "\n42\n" + num(b) + "\n";
  return e;
}
}  // namespace

TEST(DxfCurves, TheBracketOfADrawingsAnswerHoldsItsFineValue) {
  // A.2's plates with every corner near the joint filleted (rho = 0.05, half a pin radius): read at
  // a coarse chord tolerance, the slice measure is off; the bracket from the walls' certified
  // distance holds the value read 1,000 times finer, and narrows as the tolerance does. With A.2's
  // own pins (zero play) any growth blocks the path: no lower bound; with pins of radius 0.09
  // (0.01 of play a side) the bracket has both sides.
  const Box box{{-3, 3}, {-2, 6}};
  std::string entities;
  for (const Wall& w : make_joint("P2P2", 1, a2_params()).joint.walls)
    entities += filleted_lwpolyline(clip_polygon(w.points, box), 0.05, box, "P");
  const std::string path = dxf_file(entities, "filleted");
  EvalSettings s;
  s.reachable = false;
  s.play_probe = 0.0;
  for (const double radius : {0.1, 0.09}) {
    JointParams p = a2_params();
    const GeometryFile g = make_joint("P2P2", 1, p);
    auto read = [&](double tol) {
      const DxfWalls d = read_walls_dxf(path, "P", tol);
      Joint j = g.joint;
      j.walls = d.walls;
      for (Contact& c : j.contacts) c.shape = Circle{radius};
      return std::pair{j, d.deviation};
    };
    const auto [fine, fine_dev] = read(1e-6);
    const double reference = run_evaluation(fine, s, FieldStyle::cli).slice.max_rotation;
    const auto [coarse, coarse_dev] = read(1e-3);
    EXPECT_LE(coarse_dev, 1e-3);
    EXPECT_GT(coarse_dev, 1e-4);
    const double point = run_evaluation(coarse, s, FieldStyle::cli).slice.max_rotation;
    const DrawnBracket b = drawn_bracket(coarse, coarse_dev, false, s, FieldStyle::cli);
    ASSERT_TRUE(b.upper_available);
    EXPECT_GT(std::fabs(point - reference), 1e-5) << "the coarse read must be visibly off for this test to mean anything";
    EXPECT_GE(b.slice_hi, reference) << radius << ": " << b.slice_hi * kRadToDeg << " deg";
    EXPECT_GE(b.slice_hi, point);
    if (radius == 0.1) {
      EXPECT_TRUE(b.grown_blocked) << "zero play: growing the pins blocks the path";
    } else {
      EXPECT_FALSE(b.grown_blocked);
      EXPECT_LE(b.slice_lo, reference) << b.slice_lo * kRadToDeg << " deg";
      EXPECT_LE(b.slice_lo, point);
    }
    const auto [mid, mid_dev] = read(1e-4);
    const DrawnBracket m = drawn_bracket(mid, mid_dev, false, s, FieldStyle::cli);
    EXPECT_GE(m.slice_hi, reference);
    EXPECT_LT(m.slice_hi - reference, 0.5 * (b.slice_hi - reference)) << "the bracket narrows with the tolerance";
    if (radius != 0.1) {
      EXPECT_LE(m.slice_lo, reference);
    }
  }
}

TEST(DxfCurves, EndsWithinTheJoinToleranceAreJoinedAndTheGapReported) {
  // A square plate of side 1 in drawn as four LINEs, one end 1e-6 in off (a drawing program that did
  // not snap): joined at eval's default (1e-5 of a joint about 1 in across), the gap reported; with
  // a tolerance below the gap, an open wall, named.
  const std::string lines = "0\nLINE\n8\nP\n10\n0\n20\n0\n11\n1\n21\n0\n0\nLINE\n8\nP\n10\n1\n20\n0\n11\n1\n21\n1\n"
                            "0\nLINE\n8\nP\n10\n1\n20\n1\n11\n0\n21\n1\n0\nLINE\n8\nP\n10\n0\n20\n1\n11\n0.000001\n21\n0\n";
  const std::string path = dxf_file(lines, "gap");
  DxfReadOptions o;
  o.layer = "P";
  o.chord_tol = 1e-4;
  o.join_tol = 1e-5;
  const DxfWalls joined = read_walls_dxf(path, o);
  ASSERT_EQ(joined.walls.size(), 1u);
  EXPECT_TRUE(joined.walls[0].closed);
  EXPECT_NEAR(joined.largest_gap, 1e-6, 1e-12);
  EXPECT_NEAR(joined.deviation, 1e-6, 1e-12) << "the gap counts in the walls' distance from the drawing";
  EXPECT_TRUE(joined.warnings.empty()) << ::testing::PrintToString(joined.warnings);
  o.join_tol = 1e-7;
  const DxfWalls open = read_walls_dxf(path, o);
  ASSERT_EQ(open.walls.size(), 1u);
  EXPECT_FALSE(open.walls[0].closed);
  ASSERT_EQ(open.warnings.size(), 1u);
  EXPECT_NE(open.warnings[0].find("an open wall of 5 points"), std::string::npos) << open.warnings[0];
}

// Issue 26, item 2: a block smaller than the walls' distance from the drawing is not the drawing's
// answer. A.2's plates drawn as LINEs, one end 2e-6 off (joined, so the walls read are within 2e-6
// of the drawing); its pins grown by 1e-6 overlap the walls read by 1e-6 (blocked), but shrunk by
// 2e-6 they clear them: the block is undecided, a named warning, an error with --strict. Grown by
// 1e-5 instead, the shrunk pins overlap too: the drawing's joint is blocked, said without a warning.
TEST(DxfCurves, ABlockWithinTheWallsDistanceFromTheDrawingIsUndecided) {
  namespace fs = std::filesystem;
  const fs::path d = vj::test::scratch_dir("vj_dxf_curves", "undecided");
  const GeometryFile a2 = make_joint("P2P2", 1, a2_params());
  std::string lines;
  for (std::size_t w = 0; w < a2.joint.walls.size(); ++w) {
    const std::vector<Vec2>& p = a2.joint.walls[w].points;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Vec2 a = p[k] + Vec2{0.0, w == 0 && k == 0 ? 2e-6 : 0.0}, b = p[(k + 1) % p.size()];
      lines += "0\nLINE\n8\nP\n10\n" + num(a.x) + "\n20\n" + num(a.y) + "\n11\n" + num(b.x) + "\n21\n" + num(b.y) + "\n";
    }
  }
  const std::string dxf = dxf_file(lines, "undecided");
  auto with_pins = [&](double grow, const std::string& name) {
    GeometryFile g = a2;
    for (Contact& c : g.joint.contacts) c.shape = Circle{0.1 + grow};
    std::ofstream(d / name) << geometry_to_json(g).dump();
    return "eval " + (d / name).string() + " --no-reachable --walls-dxf " + dxf + " --layer P";
  };
  std::string out;
  const std::string close = with_pins(1e-6, "close.json");
  ASSERT_EQ(vj::test::run_vjsynth(close, &out, "vj_dxf_curves"), 0) << out;
  EXPECT_NE(out.find("desired path: BLOCKED"), std::string::npos) << "the walls read do block\n" << out;
  EXPECT_NE(out.find("warning: block undecided: the walls read block the desired path, but the walls drawn are known only to within 2e-06"),
            std::string::npos) << out;
  EXPECT_NE(out.find("block UNDECIDED"), std::string::npos) << out;
  EXPECT_EQ(vj::test::run_vjsynth(close + " --no-drawn-bracket", &out, "vj_dxf_curves"), 0) << out;
  EXPECT_NE(out.find("warning: block not checked against the drawing"), std::string::npos) << out;
  ASSERT_EQ(vj::test::run_vjsynth(close + " --json", &out, "vj_dxf_curves"), 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out.substr(out.find('{')));
  EXPECT_TRUE(j["walls_dxf"]["drawn_bracket"]["block_undecided"].get<bool>());
  EXPECT_TRUE(j["walls_dxf"]["drawn_bracket"]["read_blocked"].get<bool>());
  EXPECT_FALSE(j["walls_dxf"]["drawn_bracket"]["shrunk_blocked"].get<bool>());
  EXPECT_EQ(j["walls_dxf_warnings"].size(), 1u) << j["walls_dxf_warnings"].dump();
  EXPECT_EQ(vj::test::run_vjsynth(close + " --strict", &out, "vj_dxf_curves"), 2) << out;
  EXPECT_NE(out.find("error: " + dxf + ": block undecided"), std::string::npos) << out;
  const std::string deep = with_pins(1e-5, "deep.json");
  EXPECT_EQ(vj::test::run_vjsynth(deep + " --strict", &out, "vj_dxf_curves"), 0) << out;
  EXPECT_NE(out.find("blocked: even with every contact shrunk the desired path is blocked"), std::string::npos) << out;
  EXPECT_EQ(out.find("undecided"), std::string::npos) << out;
}

namespace {
// The closed polygon with every corner inside `box` rounded by a parabolic fillet, as a CAD
// program draws a smooth corner with a spline: LINEs between the tangent points t from each
// corner, and at each corner the quadratic SPLINE from one tangent point to the other with the
// corner as its control point (tangent to both edges).
std::string spline_filleted(const std::vector<Vec2>& p, double t, const Box& box, const std::string& layer) {
  const std::size_t n = p.size();
  std::vector<Vec2> in(n), out(n);
  std::vector<bool> round(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 prev = p[(k + n - 1) % n], v = p[k], next = p[(k + 1) % n];
    const Vec2 d1 = v - prev, d2 = next - v;
    round[k] = v.x > box.x.lo + 3 * t && v.x < box.x.hi - 3 * t && v.y > box.y.lo + 3 * t && v.y < box.y.hi - 3 * t &&
               t < 0.4 * std::min(norm(d1), norm(d2)) && cross(d1, d2) != 0.0;
    in[k] = round[k] ? v - (t / norm(d1)) * d1 : v;
    out[k] = round[k] ? v + (t / norm(d2)) * d2 : v;
  }
  std::string e;
  auto line = [&](Vec2 a, Vec2 b) {
    e += "0\nLINE\n8\n" + layer + "\n10\n" + num(a.x) + "\n20\n" + num(a.y) + "\n11\n" + num(b.x) + "\n21\n" + num(b.y) + "\n";
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (round[k]) e += spline_entity(Spline{2, {0, 0, 0, 1, 1, 1}, {in[k], p[k], out[k]}, {}}, layer);
    line(out[k], in[(k + 1) % n]);
  }
  return e;
}
}  // namespace

TEST(DxfCurves, SplineFilletsReadAsArcsBracketTheFineAnswerInFewerPieces) {
  // Issue 26, item 3: A.2's plates with every corner near the joint rounded by a parabolic SPLINE
  // (t = 0.05 from the corner, half a pin radius), pins of radius 0.09 (0.01 of play a side). Read
  // as arcs at the default chord tolerance, the drawing's answer is bracketed by its certified
  // distance, and the bracket holds the answer read as arcs within 1e-8 (the reference); the walls
  // take fewer pieces than chords at the same tolerance, and than chords at 1e-7.
  const Box box{{-3, 3}, {-2, 6}};
  std::string entities;
  for (const Wall& w : make_joint("P2P2", 1, a2_params()).joint.walls) entities += spline_filleted(clip_polygon(w.points, box), 0.05, box, "P");
  const std::string path = dxf_file(entities, "spline_fillets");
  const GeometryFile g = make_joint("P2P2", 1, a2_params());
  auto read = [&](double tol, bool arcs) {
    DxfReadOptions o;
    o.layer = "P";
    o.chord_tol = tol;
    o.arcs = arcs;
    return read_walls_dxf(path, o);
  };
  auto joint = [&](const DxfWalls& d) {
    Joint j = g.joint;
    j.walls = d.walls;
    for (Contact& c : j.contacts) c.shape = Circle{0.09};
    return j;
  };
  auto pieces = [](const DxfWalls& d) {
    std::size_t n = 0, arcs = 0;
    for (const Wall& w : d.walls) {
      n += w.edge_count();
      for (std::size_t e = 0; e < w.edge_count(); ++e) arcs += w.edge_bulge(e) != 0.0;
    }
    return std::pair{n, arcs};
  };
  EvalSettings s;
  s.reachable = false;
  s.play_probe = 0.0;
  const DxfWalls fine = read(1e-8, true), coarse = read(1e-4, true), chords = read(1e-4, false), fine_chords = read(1e-7, false);
  EXPECT_LE(fine.deviation, 1e-8);
  EXPECT_LE(coarse.deviation, 1e-4);
  EXPECT_GT(pieces(coarse).second, 0u) << "the fillets are arcs";
  EXPECT_LT(pieces(coarse).first, pieces(chords).first);
  EXPECT_LT(pieces(fine).first, pieces(fine_chords).first);
  std::printf("[ pieces: arcs at 1e-4 %zu (%zu arcs), chords at 1e-4 %zu; arcs at 1e-8 %zu, chords at 1e-7 %zu ]\n", pieces(coarse).first,
              pieces(coarse).second, pieces(chords).first, pieces(fine).first, pieces(fine_chords).first);
  // The reference's own distance (1e-8) moves its answer by about 1e-4 of the bracket's width.
  const EvalRun fine_run = run_evaluation(joint(fine), s, FieldStyle::cli);
  const double reference = fine_run.slice.max_rotation;
  EXPECT_FALSE(fine_run.slice.blocked) << "the end arcs keep the fillets' tangents: " << fine_run.slice.block.what;
  const Joint j = joint(coarse);
  EXPECT_FALSE(run_evaluation(j, s, FieldStyle::cli).slice.blocked) << "the end arcs keep the fillets' tangents";
  const double point = run_evaluation(j, s, FieldStyle::cli).slice.max_rotation;
  const DrawnBracket b = drawn_bracket(j, coarse.deviation, false, s, FieldStyle::cli);
  ASSERT_TRUE(b.upper_available);
  ASSERT_FALSE(b.grown_blocked);
  EXPECT_LE(b.slice_lo, reference);
  EXPECT_GE(b.slice_hi, reference);
  EXPECT_LE(b.slice_lo, point);
  EXPECT_GE(b.slice_hi, point);
  std::printf("[ reference %.9f deg, read at 1e-4 %.9f deg, bracket [%.9f, %.9f] ]\n", reference * kRadToDeg, point * kRadToDeg,
              b.slice_lo * kRadToDeg, b.slice_hi * kRadToDeg);
}
