// Contacts that are not circles (issue 24): rounded polygons in the evaluator, checked against
// closed forms, against an independent pose test, against CGAL's Minkowski sums, and against the
// circle they reduce to; and read from and written to geometry files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "geometry/contact_shape.hpp"
#include "geometry/cspace_slice.hpp"
#include "geometry/distance.hpp"
#include "objectives/blocked.hpp"
#include "objectives/evaluate.hpp"
#include "objectives/link_slice.hpp"
#include "objectives/reachable.hpp"
#include "synth/io/geometry_file.hpp"
#include "synth/io/input_error.hpp"
#include "synth/search/synthesize.hpp"
#include "synth/spec_file/read_spec.hpp"
#include "synth/joints/contact_shapes.hpp"
#include "synth/joints/p2p2.hpp"
#include "synth/joints/registry.hpp"
#include "cli_run.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

namespace {
Contact polygon_contact(const std::string& name, Vec2 center, std::vector<Vec2> poly, double r) {
  return Contact{name, center, RoundedPolygon{std::move(poly), r}};
}
// One contact alone in the slot |y| <= h (tests/worlds.hpp), window [-1, 0].
Joint alone_in_slot(double h, Contact c) {
  Joint j = slot(h);
  j.contacts = {std::move(c)};
  return j;
}
// CGAL's two fits bracket the exact rooms of joint j at (x, psi): every circumscribed-free interval
// lies in an exact one, and every exact one in an inscribed-free one (within 1e-8: the rooms reach
// the touching tolerance, 1e-9, past a flat face, which both fits draw exactly). Returns the exact
// intervals compared.
int expect_cgal_brackets(const Joint& j, const CSpaceSlice& inner, const CSpaceSlice& outer, double x, double psi) {
  std::vector<Interval> exact;
  feasible_link_y(j, x, psi, SliceOptions{}, exact);
  const std::vector<Interval> lo = inner.free_y(x), hi = outer.free_y(x);
  for (const Interval& a : lo) {
    bool in_exact = false;
    for (const Interval& e : exact) in_exact = in_exact || (e.lo <= a.lo + 1e-8 && a.hi <= e.hi + 1e-8);
    EXPECT_TRUE(in_exact) << "psi " << psi << " x " << x << " [" << a.lo << ", " << a.hi << "]";
  }
  for (const Interval& e : exact) {
    bool in_outer = false;
    for (const Interval& b : hi) in_outer = in_outer || (b.lo <= e.lo + 1e-8 && e.hi <= b.hi + 1e-8);
    EXPECT_TRUE(in_outer) << "psi " << psi << " x " << x << " [" << e.lo << ", " << e.hi << "]";
  }
  return static_cast<int>(exact.size());
}
}  // namespace

// A capsule of length L and rounding r alone in a straight slot of width 2 (r + d): at fixed x,
// with y free, its end disks stay in the slot while (L / 2) sin psi <= d, so it turns at most
// asin(2 d / L); sliding in x changes nothing in a straight slot, so the reachable bracket holds
// the same value.
TEST(Shapes, ACapsuleInASlotTurnsAsinTwoDOverL) {
  for (const auto& [L, r, d] : {std::array<double, 3>{0.4, 0.1, 0.02}, {1.0, 0.05, 0.1}, {0.3, 0.2, 0.001}}) {
    const Joint j = alone_in_slot(r + d, polygon_contact("shoe", {0.0, 0.0}, {{-0.5 * L, 0.0}, {0.5 * L, 0.0}}, r));
    const Evaluation ev = evaluate_exact(j);
    const double truth = std::asin(2.0 * d / L);
    std::printf("capsule L %.3f r %.3f d %.3f: slice %.9f deg, closed form %.9f deg\n", L, r, d, ev.max_rotation / kDeg,
                truth / kDeg);
    EXPECT_FALSE(ev.blocked);
    EXPECT_NEAR(ev.max_rotation, truth, 1e-7);
    const ReachResult rr = reachable_rotation(j, ev);
    EXPECT_LE(rr.rotation(), truth + 1e-7);
    EXPECT_GE(rr.rotation_upper(), truth - 1e-7);
  }
}

// A square of side s with rounding r in a slot of width s + 2 r + 2 d: its corners reach
// (s / 2)(cos psi + sin psi) + r, so it turns at most asin((1 + 2 d / s) / sqrt 2) - 45 deg while
// 2 d / s < sqrt 2 - 1; with d = 0 not at all.
TEST(Shapes, ARoundedSquareInASlotTurnsAsItsCornersAllow) {
  const double s = 0.4, r = 0.05;
  for (double d : {0.0, 0.01, 0.05}) {
    const Joint j = alone_in_slot(0.5 * s + r + d, polygon_contact("key", {0.0, 0.0},
                                                                  {{-0.5 * s, -0.5 * s}, {0.5 * s, -0.5 * s}, {0.5 * s, 0.5 * s}, {-0.5 * s, 0.5 * s}}, r));
    const Evaluation ev = evaluate_exact(j);
    const double truth = std::asin((1.0 + 2.0 * d / s) / std::sqrt(2.0)) - 0.25 * kPi;
    std::printf("square s %.2f r %.2f d %.3f: slice %.9f deg, closed form %.9f deg\n", s, r, d, ev.max_rotation / kDeg, truth / kDeg);
    EXPECT_FALSE(ev.blocked);
    EXPECT_NEAR(ev.max_rotation, truth, 1e-7) << d;
  }
}

// A one-vertex polygon at its center is the circle: the same slice profile and reachable bracket
// to the last digit, on the thesis's A.2 joint with every pin so replaced.
TEST(Shapes, AOneVertexPolygonIsTheCircleToTheLastDigit) {
  const Joint circles = make_p2p2(a2_params()).joint;
  Joint polys = circles;
  for (Contact& c : polys.contacts) c.shape = RoundedPolygon{{{0.0, 0.0}}, circle_radius(c.shape)};
  const Evaluation a = evaluate_exact(circles), b = evaluate_exact(polys);
  EXPECT_EQ(a.max_rotation, b.max_rotation);
  EXPECT_EQ(a.max_translation, b.max_translation);
  ASSERT_EQ(a.profile.size(), b.profile.size());
  for (std::size_t k = 0; k < a.profile.size(); ++k) {
    EXPECT_EQ(a.profile[k].psi_plus, b.profile[k].psi_plus) << k;
    EXPECT_EQ(a.profile[k].psi_minus, b.profile[k].psi_minus) << k;
  }
  const ReachResult ra = reachable_rotation(circles, a), rb = reachable_rotation(polys, b);
  EXPECT_EQ(ra.up_lo, rb.up_lo);
  EXPECT_EQ(ra.up_hi, rb.up_hi);
  EXPECT_EQ(ra.down_lo, rb.down_lo);
  EXPECT_EQ(ra.down_hi, rb.down_hi);
  EXPECT_EQ(ra.cells, rb.cells);
}

// The rooms on a vertical line against an independent test of each point: random rounded polygons
// (3 to 6 vertices, convex or not) turned at random, against random walls (thin and closed). A
// center well inside a room is a feasible pose, one well inside a barrier is not (pose_feasible:
// segment distances and inside tests, no interval arithmetic).
TEST(Shapes, RoomsAgreeWithAPointTestOnRandomShapesAndWalls) {
  std::mt19937 rng(24);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int checked = 0, blocked_points = 0;
  for (int trial = 0; trial < 200; ++trial) {
    // A star-shaped polygon about the origin (so simple): angles sorted, radii random.
    const int n = 3 + static_cast<int>(rng() % 4);
    std::vector<double> ang;
    for (int k = 0; k < n; ++k) ang.push_back(kPi * (U(rng) + 1.0));
    std::sort(ang.begin(), ang.end());
    RoundedPolygon rp;
    for (int k = 0; k < n; ++k) {
      const double rad = 0.1 + 0.3 * (U(rng) + 1.0) / 2.0;
      rp.polygon.push_back({rad * std::cos(ang[k]), rad * std::sin(ang[k])});
    }
    rp.radius = 0.02 + 0.05 * (U(rng) + 1.0);
    if (!rounded_polygon_problem(rp).empty()) continue;
    Joint j;
    j.theta = kPi / 4;
    for (int w = 0; w < 3; ++w) {
      Wall wall;
      wall.closed = w == 2;
      const Vec2 c{1.5 * U(rng), 1.5 * U(rng)};
      const int m = wall.closed ? 4 : 2;
      for (int k = 0; k < m; ++k) wall.points.push_back(c + Vec2{0.4 * U(rng), 0.4 * U(rng)});
      if (wall.closed) {  // a convex quadrilateral about c: a simple plate
        wall.points = {c + Vec2{-0.3, -0.2}, c + Vec2{0.3, -0.25}, c + Vec2{0.35, 0.3}, c + Vec2{-0.25, 0.2}};
      }
      j.walls.push_back(wall);
    }
    j.contacts = {Contact{"p", {0.0, 0.0}, rp}};
    const double psi = 0.5 * U(rng), u = 0.8 * U(rng);
    std::vector<Interval> rooms;
    rooms_on_vertical_line(j.walls, j.contacts[0].shape, psi, u, SliceOptions{1e-12}, rooms);
    for (int s = 0; s < 400; ++s) {
      const double y = -2.5 + 5.0 * s / 399.0;
      double gap = kInf;  // distance to the nearest room end
      bool in_room = false;
      for (const Interval& room : rooms) {
        if (room.lo <= y && y <= room.hi) in_room = true;
        gap = std::min({gap, std::fabs(y - room.lo), std::fabs(y - room.hi)});
      }
      if (gap < 1e-6) continue;  // at a room's end: either answer is right within the tolerance
      const bool feasible = pose_feasible(j, Pose{u, y, psi}, 1e-12);
      EXPECT_EQ(in_room, feasible) << "trial " << trial << " y " << y << " psi " << psi << " u " << u;
      ++checked;
      blocked_points += !feasible;
    }
  }
  std::printf("%d points checked, %d of them blocked\n", checked, blocked_points);
  EXPECT_GT(checked, 40000);
  EXPECT_GT(blocked_points, 2000);
}

// Edges exactly parallel to walls (a rounded square or a triangle's base on a level wall, at
// psi 0 and a quarter turn), where the convex way's boundary holds both copies of the edge along
// the wall: the rooms agree with the point test. Taking one copy only fails it (a square beside a
// short wall's end), found by the crescent's pieces against CGAL's sums.
TEST(Shapes, RoomsAgreeWithAPointTestWhereEdgesLieAlongWalls) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const std::vector<std::vector<Vec2>> shapes = {shape_family_polygon("square", 0.3, 0.0), shape_family_polygon("triangle", 0.4, 0.0),
                                                 {{0.3, 0.3}, {0.03, 0.3}, {0.03, 0.2}, {0.2, 0.2}},
                                                 shape_family_polygon("crescent", 0.5, 0.0)};
  int checked = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const std::vector<Vec2>& poly = shapes[static_cast<std::size_t>(trial) % shapes.size()];
    Joint j;
    j.theta = kPi / 4;
    for (int w = 0; w < 3; ++w) {  // level and upright walls, short, so their ends count
      const Vec2 c{0.6 * U(rng), 0.6 * U(rng)};
      const double h = 0.05 + 0.2 * (U(rng) + 1.0);
      j.walls.push_back(w % 2 ? Wall{{c, c + Vec2{0.0, h}}, false} : Wall{{c, c + Vec2{h, 0.0}}, false});
    }
    j.contacts = {Contact{"p", {0.0, 0.0}, RoundedPolygon{poly, 0.05}}};
    const double psi = trial % 3 == 0 ? 0.5 * kPi : 0.0, u = 0.7 * U(rng);
    std::vector<Interval> rooms;
    rooms_on_vertical_line(j.walls, j.contacts[0].shape, psi, u, SliceOptions{1e-12}, rooms);
    for (int s = 0; s < 400; ++s) {
      const double y = -1.5 + 3.0 * s / 399.0;
      double gap = kInf;
      bool in_room = false;
      for (const Interval& room : rooms) {
        if (room.lo <= y && y <= room.hi) in_room = true;
        gap = std::min({gap, std::fabs(y - room.lo), std::fabs(y - room.hi)});
      }
      if (gap < 1e-6) continue;
      EXPECT_EQ(in_room, pose_feasible(j, Pose{u, y, psi}, 1e-12)) << "trial " << trial << " y " << y << " u " << u;
      ++checked;
    }
  }
  EXPECT_GT(checked, 40000);
}

// CGAL's exact Minkowski sums of the walls with the reflected shape's polygons (the polygon
// (+) the disk's inscribed or circumscribed polygon), bracket the rooms of rounded polygons convex
// or not (a rounded triangle, a capsule, a crescent): the third check, as for circles.
TEST(Shapes, CgalSlicesOfRoundedPolygonsBracketTheRooms) {
  const Joint base = make_p2p2(a2_params()).joint;
  Joint j = base;
  j.contacts[0].shape = RoundedPolygon{{{-0.08, -0.03}, {0.08, -0.03}, {0.0, 0.06}}, 0.05};  // a rounded triangle
  j.contacts[1].shape = RoundedPolygon{{{-0.06, 0.0}, {0.06, 0.0}}, 0.06};               // a capsule
  j.contacts[2].shape = RoundedPolygon{{{-0.07, 0.0}, {0.0, 0.05}, {0.07, 0.0}, {0.0, 0.025}}, 0.02};  // a crescent
  for (double psi : {0.0, 0.02, -0.05}) {
    CSpaceSliceOptions in, out;
    in.fit = DiskFit::Circumscribed;
    out.fit = DiskFit::Inscribed;
    const CSpaceSlice inner(j.walls, j.contacts, psi, in), outer(j.walls, j.contacts, psi, out);
    for (double x : {-0.5, -0.2, 0.0, 0.3}) expect_cgal_brackets(j, inner, outer, x, psi);
  }
}

// The same against thin walls, where the shape is swept along each wall segment (not a hull when
// the shape is not convex): a crescent between two slanted thin walls.
TEST(Shapes, CgalSlicesOfACrescentAgainstThinWallsBracketTheRooms) {
  const std::vector<Wall> walls{Wall{{{-2.0, 0.12}, {0.0, 0.1}, {2.0, 0.3}}, false}, Wall{{{-2.0, -0.15}, {2.0, -0.1}}, false}};
  const std::vector<Contact> contacts{polygon_contact("moon", {0.0, 0.0}, {{-0.07, 0.0}, {0.0, 0.05}, {0.07, 0.0}, {0.0, 0.025}}, 0.02)};
  Joint j;
  j.walls = walls;
  j.contacts = contacts;
  int compared = 0;
  for (double psi : {0.0, 0.4, -1.0}) {
    CSpaceSliceOptions in, out;
    in.fit = DiskFit::Circumscribed;
    out.fit = DiskFit::Inscribed;
    const CSpaceSlice inner(walls, contacts, psi, in), outer(walls, contacts, psi, out);
    for (double x = -1.0; x <= 1.0; x += 0.125) compared += expect_cgal_brackets(j, inner, outer, x, psi);
  }
  EXPECT_GT(compared, 100);
}

// A cup whose mouth (0.06 wide) its rounding (0.05) seals: the shape has a hole, its pocket less the
// rounding. A short thin wall fits in that hole, so the shape may stand around it: a room the
// exact slice and CGAL's sums (the shape's hole kept, swept along thin walls and summed with a
// plate) both show, CGAL's two fits bracketing the exact rooms; a plate beside it too.
TEST(Shapes, CgalSlicesOfAShapeWithASealedPocketBracketTheRooms) {
  const std::vector<Vec2> cup{{-0.3, -0.3}, {0.3, -0.3}, {0.3, 0.3}, {0.03, 0.3}, {0.03, 0.2}, {0.2, 0.2}, {0.2, -0.2},
                              {-0.2, -0.2}, {-0.2, 0.2}, {-0.03, 0.2}, {-0.03, 0.3}, {-0.3, 0.3}};
  ASSERT_EQ(rounded_polygon_problem(RoundedPolygon{cup, 0.05}), "");
  const std::vector<Wall> walls{Wall{{{-0.05, 0.0}, {0.05, 0.0}}, false}, Wall{{{-3.0, -0.9}, {3.0, -0.9}}, false},
                                Wall{{{0.7, 0.5}, {1.2, 0.5}, {1.2, 1.0}, {0.7, 1.0}}, true}};
  const std::vector<Contact> contacts{polygon_contact("cup", {0.0, 0.0}, cup, 0.05)};
  Joint j;
  j.walls = walls;
  j.contacts = contacts;
  int compared = 0, around = 0;
  for (double psi : {0.0, 0.3, -0.7}) {
    CSpaceSliceOptions in, out;
    in.fit = DiskFit::Circumscribed;
    out.fit = DiskFit::Inscribed;
    const CSpaceSlice inner(walls, contacts, psi, in), outer(walls, contacts, psi, out);
    for (double x = -0.1; x <= 1.3; x += 0.05) {
      compared += expect_cgal_brackets(j, inner, outer, x, psi);
      for (const Interval& room : outer.free_y(x)) around += room.lo > -0.2 && room.lo < 0.0 && room.hi > 0.0 && room.hi < 0.2;  // around the short wall
    }
  }
  EXPECT_GT(compared, 60);
  EXPECT_GT(around, 3);
}

// The geometry file carries the shape: read, written and read again the same; a polygon that is
// no simple polygon, too many vertices, or a polygon given to a circle, are refused by field.
TEST(Shapes, GeometryFilesCarryRoundedPolygonsAndRefuseBadOnes) {
  const std::string head = R"({"theta_deg": 60, "walls": [{"points": [[-3, 0.3], [3, 0.3]], "closed": false}], "contacts": [)";
  const std::string good = head + R"({"name": "c1", "center": [0, 0], "shape": "rounded_polygon", "radius": 0.05,
                               "polygon": [[-0.2, 0.0], [0.2, 0.0]]}]})";
  const GeometryFile g = parse_geometry(good, "g.json");
  ASSERT_EQ(g.joint.contacts.size(), 1u);
  const RoundedPolygon* rp = std::get_if<RoundedPolygon>(&g.joint.contacts[0].shape);
  ASSERT_NE(rp, nullptr);
  EXPECT_EQ(rp->polygon.size(), 2u);
  EXPECT_EQ(rp->radius, 0.05);
  const GeometryFile again = parse_geometry(geometry_to_json(g).dump(), "again.json");
  EXPECT_EQ(geometry_to_json(again).dump(), geometry_to_json(g).dump());
  auto refused = [&](const std::string& contact) {
    try {
      parse_geometry(head + contact + "]}", "bad.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string bowtie = refused(R"({"name": "c1", "center": [0, 0], "shape": "rounded_polygon", "radius": 0.01,
                                         "polygon": [[0, 0], [1, 1], [1, 0], [0, 1]]})");
  EXPECT_NE(bowtie.find("bad.json: contacts[0].polygon"), std::string::npos) << bowtie;
  EXPECT_NE(bowtie.find("not a simple polygon"), std::string::npos) << bowtie;
  std::string many = R"({"name": "c1", "center": [0, 0], "shape": "rounded_polygon", "radius": 0.01, "polygon": [)";
  for (int k = 0; k < 65; ++k) many += (k ? ", " : "") + std::string("[") + std::to_string(std::cos(k * 0.0966)) + ", " + std::to_string(std::sin(k * 0.0966)) + "]";
  EXPECT_NE(refused(many + "]}").find("1 to 64 vertices"), std::string::npos);
  EXPECT_NE(refused(R"({"name": "c1", "center": [0, 0], "shape": "rounded_polygon", "radius": 0.01, "polygon": [[0, 0], [1, 0], [2, 0]]})")
                .find("contacts[0].polygon: expected a simple polygon"),
            std::string::npos);
  EXPECT_NE(refused(R"({"name": "c1", "center": [0, 0], "shape": "rounded_polygon", "radius": 0.01, "polygon": [[0, 0], [0, 0]]})")
                .find("the same point"),
            std::string::npos);
  EXPECT_NE(refused(R"({"name": "c1", "center": [0, 0], "shape": "circle", "radius": 0.01, "polygon": [[0, 0]]})").find("no polygon for a circle"),
            std::string::npos);
  EXPECT_NE(refused(R"({"name": "c1", "center": [0, 0], "shape": "rounded_polygon", "radius": 0.01})").find("contacts[0].polygon"),
            std::string::npos);
  EXPECT_NE(refused(R"({"name": "c1", "center": [0, 0], "shape": "rounded_polygon", "radius": -1, "polygon": [[0, 0]]})").find("radius"),
            std::string::npos);
}

// The blocked check is exact for a shape, not only for the disks inside it: a capsule standing
// across channel 1 (its segment along y) slides right to x = -0.2; a thin wall's tip sits
// 0.0005 inside its leading edge at the end, between two of the inner disks (half the rounding
// apart: they reach 0.05105 there, beyond the rounding), so only the capsule itself meets it. 0.001
// farther right it is clear.
TEST(Shapes, TheBlockedCheckSeesTheShapeNotItsInnerDisks) {
  auto world = [](double tip_x) {
    Joint j;
    j.theta = kPi / 4;
    j.window = Interval{-1.0, -0.2};
    const double y_t = -0.5 + 0.0125;
    j.walls = {Wall{{{tip_x, y_t}, {tip_x + 0.3, y_t}}, false}};
    j.contacts = {polygon_contact("bar", {0.0, 0.0}, {{0.0, -0.5}, {0.0, 0.5}}, 0.05)};
    return j;
  };
  const Joint hit = world(-0.2 + 0.05 - 0.0005), clear = world(-0.2 + 0.05 + 0.0005);
  const BlockedReport b = check_desired_path(hit, *hit.window, 1e-12);
  ASSERT_TRUE(b.blocked);
  EXPECT_EQ(b.contact, 0);
  EXPECT_NEAR(b.x, -0.2 - 0.0005, 1e-9);  // the leading edge reaches the tip 0.0005 before the end
  EXPECT_FALSE(check_desired_path(clear, *clear.window, 1e-12).blocked);
  EXPECT_FALSE(pose_feasible(hit, Pose{-0.2, 0.0, 0.0}, 1e-12));  // the independent pose test agrees
  EXPECT_TRUE(pose_feasible(clear, Pose{-0.2, 0.0, 0.0}, 1e-12));
}

// Generated joints with shapes: made for circles that hold each shape, then each face a circle
// touched moved until the shape touches it. So every shape stands exactly its rounding off each
// face its circle touched (its outline pieces at distance r: zero play kept), for P2P2 and P1P1,
// for a capsule and a square, along the whole desired path; a circle asked for gives the
// generator's own walls; and the capsule along x still travels the path.
TEST(Shapes, GeneratedShapesTouchEveryFaceTheirCirclesTouched) {
  const double r = 0.1;
  for (const char* type : {"P2P2", "P1P1"}) {
    JointParams p;
    p.ch1 = 1.0;
    p.ch2 = 1.0;
    p.theta = 60.0 * kDeg;
    p.radius = r;
    const int variation = std::string(type) == "P1P1" ? 3 : 1;
    const GeometryFile plain = make_checked_joint(type, variation, p, FieldStyle::cli);
    GeometryFile expected = plain;
    const std::size_t n = plain.joint.contacts.size();
    expected.generator["parameters"]["contact_shapes"] = std::vector<std::string>(n, "circle");
    const GeometryFile as_circles = with_contact_shapes(plain, std::vector<std::vector<Vec2>>(n), std::vector<double>(n, r));
    EXPECT_EQ(geometry_to_json(as_circles).dump(), geometry_to_json(expected).dump());
    for (const std::vector<Vec2>& poly : {std::vector<Vec2>{{-0.03, 0.0}, {0.03, 0.0}}, std::vector<Vec2>{{-0.02, -0.02}, {0.02, -0.02}, {0.02, 0.02}, {-0.02, 0.02}}}) {
      double extent = 0.0;
      for (const Vec2& v : poly) extent = std::max(extent, norm(v));
      JointParams big = p;
      big.radius = r + extent;
      const GeometryFile circles = make_checked_joint(type, variation, big, FieldStyle::cli);
      const GeometryFile shaped = with_contact_shapes(circles, std::vector<std::vector<Vec2>>(n, poly), std::vector<double>(n, r));
      int touching = 0;
      for (std::size_t k = 0; k < circles.joint.contacts.size(); ++k) {
        const Contact& cc = circles.joint.contacts[k];
        const Contact& sc = shaped.joint.contacts[k];
        for (std::size_t w = 0; w < circles.joint.walls.size(); ++w)
          for (std::size_t e = 0; e < circles.joint.walls[w].edge_count(); ++e) {
            // Where the circle touched this face, the shape's outline stands exactly r off the moved face.
            for (int s = 0; s <= 40; ++s) {
              const Interval win = *circles.joint.window;
              const double x = win.lo + win.width() * s / 40.0;
              const Pose q{x, desired_y(circles.joint, x), 0.0};
              const PointSegmentResult before =
                  point_segment_distance(contact_world(cc, q), circles.joint.walls[w].edge_start(e), circles.joint.walls[w].edge_end(e));
              if (!(before.t > 0.0 && before.t < 1.0 && std::fabs(before.distance - (r + extent)) < 1e-12)) continue;
              const Vec2 a = shaped.joint.walls[w].edge_start(e), b = shaped.joint.walls[w].edge_end(e);
              double d = kInf;
              for (const Vec2& v : poly) d = std::min(d, std::fabs(cross(b - a, contact_world(sc, q) + v - a)) / norm(b - a));
              EXPECT_NEAR(d, r, 1e-12) << type << " contact " << k << " wall " << w << " edge " << e << " x " << x;
              ++touching;
              break;
            }
          }
      }
      EXPECT_GT(touching, 4) << type;
    }
  }
  // The capsule along x on A.2 (P2P2): still clear, and it turns less than the circle there.
  JointParams a2;
  a2.ch1 = a2.ch2 = 1.0;
  a2.theta = 76.0 * kDeg;
  a2.radius = 0.125;
  const GeometryFile capsules = with_contact_shapes(make_checked_joint("P2P2", 1, a2, FieldStyle::cli),
                                                    std::vector<std::vector<Vec2>>(4, {{-0.025, 0.0}, {0.025, 0.0}}), std::vector<double>(4, 0.1));
  const Evaluation ev = evaluate_exact(capsules.joint);
  EXPECT_FALSE(ev.blocked);
  EXPECT_LT(ev.max_rotation, evaluate_exact(make_p2p2(a2_params()).joint).max_rotation);
}

// The CLI's --shape: every contact or one by name; a name the joint lacks, an unknown shape or a
// bad size is exit 2 with the option named, and no file is written.
TEST(Shapes, TheGeometryCommandTakesShapesAndRefusesBadOnes) {
  const std::filesystem::path d = scratch_dir("shapes", "cli");
  std::string out;
  EXPECT_EQ(run_vjsynth("geometry P2P2 --shape capsule:length=0.05 --shape c3=square:size=0.04,angle=10 -o " + (d / "g.json").string(), &out, "shapes"), 0) << out;
  const GeometryFile g = parse_geometry(read_text(d / "g.json"), "g.json");
  ASSERT_EQ(g.joint.contacts.size(), 4u);
  EXPECT_EQ(std::get<RoundedPolygon>(g.joint.contacts[0].shape).polygon.size(), 2u);
  EXPECT_EQ(std::get<RoundedPolygon>(g.joint.contacts[2].shape).polygon.size(), 4u);
  EXPECT_EQ(std::get<RoundedPolygon>(g.joint.contacts[2].shape).radius, 0.1);
  for (const auto& [args, says] : {std::pair<std::string, std::string>{"--shape c9=capsule:length=0.05", "no contact of the joint is named \"c9\" (its contacts: c1, c2, c3, c4)"},
                                   {"--shape hexagon:size=1", "--shape hexagon:size=1: expected circle, capsule"},
                                   {"--shape capsule:length=-1", "capsule needs length > 0"},
                                   {"--shape capsule:width=1", "unknown key \"width\""},
                                   {"--shape 'polygon:0,0;1,1;1,0;0,1'", "not a shape: edges"}}) {
    const std::filesystem::path o = d / "bad.json";
    EXPECT_EQ(run_vjsynth("geometry P2P2 " + args + " -o " + o.string(), &out, "shapes"), 2) << args;
    EXPECT_NE(out.find(says), std::string::npos) << args << ": " << out;
    EXPECT_FALSE(std::filesystem::exists(o)) << args;
  }
  std::filesystem::remove_all(d);
}

// The reachable search's cells use the disks inside a shape, spaced with the cell (their miss
// h^2 / (8 r) shrinks as the cells do), so the bound closes on the shape's own answer: A.2's family
// at 76 deg with rounded triangles (side 0.05, rounding 0.1) kept its bound at the 45 deg limit with
// disks half the rounding apart, 40 deg above the proved rotation; now within 0.01 deg of it. The
// capsule in a slot's bracket is within the tolerance of its closed form.
TEST(Shapes, TheReachableBoundClosesOnTheShapeNotOnItsDisks) {
  JointParams p;
  p.ch1 = p.ch2 = 1.0;
  p.theta = 76.0 * kDeg;
  p.radius = 0.1;
  const GeometryFile g = make_shaped_joint("P2P2", 1, p, {"triangle:size=0.05"}, FieldStyle::cli);
  const Evaluation ev = evaluate_exact(g.joint);
  const ReachResult rr = reachable_rotation(g.joint, ev);
  std::printf("triangles at 76 deg: reachable [%.6f, %.6f] deg, %s\n", rr.rotation() / kDeg, rr.rotation_upper() / kDeg, rr.stopped_by.c_str());
  EXPECT_FALSE(rr.may_escape);
  EXPECT_LT(rr.rotation_upper() - rr.rotation(), 0.01 * kDeg);
  const double L = 0.4, r = 0.1, d = 0.02;
  const Joint slot_joint = alone_in_slot(r + d, polygon_contact("shoe", {0.0, 0.0}, {{-0.5 * L, 0.0}, {0.5 * L, 0.0}}, r));
  const ReachResult cap = reachable_rotation(slot_joint, evaluate_exact(slot_joint));
  EXPECT_TRUE(cap.tight) << cap.stopped_by;
  EXPECT_LE(cap.rotation_upper(), std::asin(2.0 * d / L) + ReachOptions{}.tol + 1e-9);
}

// Synthesis with a spec's contact shape (issue 24, item 3): the capsule's length is one more
// design variable, searched within its range; the result's contacts are capsules of that length
// rounded by their load-sized radii, every constraint holds on the file as written (loads at the
// rounding: Hertz at the rounded corner), and its objective is the file's own evaluation. A fixed
// size adds no variable; a bad contact_shape is refused by field before any work.
TEST(Shapes, SynthesisSearchesTheShapesSizeAndKeepsEveryConstraint) {
  const std::string text = read_text(std::string(VJ_SPECS) + "/default.json");
  Spec s = parse_spec(text, "default.json");
  s.optimizer.max_evaluations = 60;
  s.contact_shape = ContactShapeSpec{"capsule", {0.5, 6.0}, 0.0};
  const SynthResult r = synthesize(s, "P2P2");
  ASSERT_TRUE(r.ok) << r.message;
  double length = -1.0;
  for (std::size_t k = 0; k < r.design_names.size(); ++k)
    if (r.design_names[k] == "shape_size") length = r.design[k];
  ASSERT_GE(length, 0.5);
  EXPECT_LE(length, 6.0);
  for (const Contact& c : r.geometry.joint.contacts) {
    const RoundedPolygon* rp = std::get_if<RoundedPolygon>(&c.shape);
    ASSERT_NE(rp, nullptr) << c.name;
    ASSERT_EQ(rp->polygon.size(), 2u);
    EXPECT_NEAR(norm(rp->polygon[1] - rp->polygon[0]), length, 1e-12);
  }
  for (const ConstraintCheck& c : r.constraints) EXPECT_TRUE(c.satisfied) << c.name;
  const Evaluation ev = evaluate_exact(r.geometry.joint);
  const ReachResult rr = reachable_rotation(r.geometry.joint, ev, synthesis_reach_options());
  EXPECT_EQ(r.objective, std::max(ev.max_rotation, combine_measures(r.geometry.joint, ev, rr).reachable_upper));

  Spec fixed = s;
  fixed.contact_shape.size = {2.0, 2.0};
  fixed.optimizer.max_evaluations = 20;
  const SynthResult f = synthesize(fixed, "P2P2");
  EXPECT_EQ(std::count(f.design_names.begin(), f.design_names.end(), "shape_size"), 0);
  EXPECT_NEAR(norm(std::get<RoundedPolygon>(f.geometry.joint.contacts[0].shape).polygon[1] -
                   std::get<RoundedPolygon>(f.geometry.joint.contacts[0].shape).polygon[0]), 2.0, 1e-12);

  auto refused = [&](const std::string& shape) {
    std::string t = text;
    t.insert(t.rfind('}'), ", \"contact_shape\": " + shape);
    try {
      parse_spec(t, "s.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refused(R"({"kind": "hexagon", "size": 1})").find("contact_shape.kind"), std::string::npos);
  EXPECT_NE(refused(R"({"kind": "capsule"})").find("contact_shape.size"), std::string::npos);
  EXPECT_NE(refused(R"({"kind": "circle", "size": 1})").find("no size, angle or vertices for circles"), std::string::npos);
  EXPECT_NE(refused(R"({"kind": "capsule", "size": {"min": 3, "max": 1}})").find("contact_shape.size"), std::string::npos);
  EXPECT_NE(refused(R"({"kind": "square", "size": 1, "turn": 3})").find("turn"), std::string::npos);
}

// compare --shapes: the comparison once per shape in DIR/<shape>/, and DIR/shapes.json with every
// type's objective for every shape, each the one its own comparison.json gives. Bad lists and a
// missing size range are exit 2 with the option named, and nothing is written.
TEST(Shapes, CompareComparesShapesAsWellAsTypes) {
  const std::filesystem::path d = scratch_dir("shapes", "compare");
  nlohmann::json spec = nlohmann::json::parse(read_text(std::string(VJ_SPECS) + "/default.json"));
  spec["optimizer"]["max_evaluations"] = 30;
  { std::ofstream(d / "small.json") << spec.dump(); }
  std::string out;
  const std::string run = "compare " + (d / "small.json").string() + " -q -o " + (d / "cmp").string();
  ASSERT_EQ(run_vjsynth(run + " --shapes circle,capsule --shape-size 0.5:6", &out, "shapes"), 0) << out;
  const nlohmann::json doc = nlohmann::json::parse(read_text(d / "cmp" / "shapes.json"));
  ASSERT_EQ(doc["rows"].size(), 6u);
  for (const nlohmann::json& row : doc["rows"]) {
    const nlohmann::json sub = nlohmann::json::parse(read_text(d / "cmp" / row["shape"].get<std::string>() / "comparison.json"));
    bool found = false;
    for (const nlohmann::json& r : sub)
      if (r["type"] == row["type"]) {
        found = true;
        EXPECT_EQ(r["objective_deg"], row["objective_deg"]) << row.dump();
      }
    EXPECT_TRUE(found) << row.dump();
    if (row["shape"] == "capsule" && row["valid"].get<bool>()) {
      EXPECT_GE(row["shape_size_mm"].get<double>(), 0.5);
      EXPECT_LE(row["shape_size_mm"].get<double>(), 6.0);
    }
  }
  for (const auto& [args, says] : {std::pair<std::string, std::string>{" --shapes circle,hexagon --shape-size 0.5:6", "\"hexagon\" is no shape"},
                                   {" --shapes capsule", "--shape-size MIN:MAX"},
                                   {" --shapes capsule --shape-size 3:1", "--shape-size 3:1: expected MIN:MAX"},
                                   {" --shape-size 0.5:6", "--shape-size: given without --shapes"},
                                   {" --shapes capsule,capsule --shape-size 0.5:6", "\"capsule\" twice"}}) {
    const std::filesystem::path o = d / "bad";
    EXPECT_EQ(run_vjsynth("compare " + (d / "small.json").string() + " -q -o " + o.string() + args, &out, "shapes"), 2) << args;
    EXPECT_NE(out.find(says), std::string::npos) << args << ": " << out;
    EXPECT_FALSE(std::filesystem::exists(o)) << args;
  }
  std::filesystem::remove_all(d);
}
