// Loads on contacts that are not circles (issue 24, item 4): where a rounded polygon touches a wall
// (a flat face at both ends of where it lies on the wall, a corner at one point), the equilibrium
// a face makes (it bears a moment), and the sizing (a face's pressure is its load over its length,
// a corner's Hertz at its rounding, the pin's shear over its section), against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/angles.hpp"
#include "geometry/wall_touch.hpp"
#include "objectives/equilibrium.hpp"
#include "objectives/evaluate.hpp"
#include "synth/mechanics/sizing.hpp"
#include "synth/spec_file/read_spec.hpp"
#include "text_file.hpp"
#include "worlds.hpp"

using namespace vj;

namespace {

constexpr double L = 0.4, r = 0.1;  // a capsule's length and rounding [mm]

RoundedPolygon capsule(double angle = 0.0) {
  const Vec2 h = rotate(Vec2{L / 2, 0.0}, angle);
  return RoundedPolygon{{-1.0 * h, h}, r};
}

Wall segment(Vec2 a, Vec2 b) { return Wall{{a, b}, false}; }

// The capsule at the origin between a floor y = -r and (optionally) a ceiling y = r.
Joint capsule_on_floor(bool ceiling, double angle = 0.0) {
  Joint j;
  j.theta = 0.5;
  j.window = Interval{-10.0, -1.0};
  const double low = -support_distance(ContactShape{capsule(angle)}, 0.0, {0.0, -1.0});
  j.walls.push_back(segment({-30.0, low}, {30.0, low}));
  if (ceiling) j.walls.push_back(segment({-30.0, -low}, {30.0, -low}));
  j.contacts.push_back(Contact{"c", {0.0, 0.0}, capsule(angle)});
  return j;
}

}  // namespace

TEST(WallTouch, AFlatFaceTouchesAtBothEndsOfWhereItLiesOnTheWall) {
  std::vector<WallTouch> t;
  touch_wall_edge(capsule(), {0.0, r}, 0.0, {-5.0, 0.0}, {5.0, 0.0}, 1e-9, t);
  ASSERT_EQ(t.size(), 2u);
  for (const WallTouch& w : t) {
    EXPECT_NEAR(w.normal.y, 1.0, 1e-15);
    EXPECT_EQ(w.reach, r);
    EXPECT_NEAR(std::fabs(w.center.x), L / 2, 1e-15);
  }
  std::vector<FaceTouch> f = flat_faces(t, 1e-9);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0].length, L, 1e-15);
  // A wall shorter than the face: the face bears on the wall's length, its ends the touches.
  t.clear();
  touch_wall_edge(capsule(), {0.0, r}, 0.0, {-0.05, 0.0}, {0.15, 0.0}, 1e-9, t);
  ASSERT_EQ(t.size(), 2u);
  f = flat_faces(t, 1e-9);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0].length, 0.2, 1e-15);
  // Turned by 1e-4 rad, the face lifts off at one end by L 1e-4, far beyond the tolerance: a
  // corner, no face.
  t.clear();
  touch_wall_edge(capsule(), {0.0, support_distance(ContactShape{capsule()}, 1e-4, {0.0, -1.0})}, 1e-4, {-5.0, 0.0}, {5.0, 0.0}, 1e-9, t);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_TRUE(flat_faces(t, 1e-9).empty());
  // Away by more than the tolerance: nothing.
  t.clear();
  touch_wall_edge(capsule(), {0.0, r + 1e-6}, 0.0, {-5.0, 0.0}, {5.0, 0.0}, 1e-9, t);
  EXPECT_TRUE(t.empty());
  // A wall's corner under the inside of the face touches there, with the normal toward the face.
  t.clear();
  touch_wall_edge(capsule(), {0.0, r}, 0.0, {0.05, 0.0}, {0.05, -3.0}, 1e-9, t);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0].center.x, 0.05, 1e-15);
  EXPECT_NEAR(t[0].normal.y, 1.0, 1e-15);
}

TEST(WallTouch, SectionAreasAreTheClosedFormsAndTheRoundingInvertsThem) {
  EXPECT_NEAR(section_area(Circle{0.3}), kPi * 0.09, 1e-15);
  EXPECT_NEAR(section_area(ContactShape{capsule()}), 2 * L * r + kPi * r * r, 1e-15);
  const double s = 0.5;
  const RoundedPolygon square{{{-s / 2, -s / 2}, {s / 2, -s / 2}, {s / 2, s / 2}, {-s / 2, s / 2}}, r};
  EXPECT_NEAR(section_area(ContactShape{square}), s * s + 4 * s * r + kPi * r * r, 1e-15);
  for (const ContactShape& c : {ContactShape{Circle{r}}, ContactShape{capsule()}, ContactShape{square}}) {
    const double a = section_area(c);
    RoundedPolygon unrounded;
    if (const RoundedPolygon* p = std::get_if<RoundedPolygon>(&c)) unrounded = RoundedPolygon{p->polygon, 0.0};
    const ContactShape bare = std::holds_alternative<Circle>(c) ? ContactShape{Circle{0.0}} : ContactShape{unrounded};
    EXPECT_NEAR(rounding_for_area(bare, a), r, 1e-12);
  }
  // A crescent is not convex: its bound (sqrt(A) + sqrt(pi) r)^2 never passes its true area, here
  // its outline's (chords inside its arcs, so less than the true area by less than the perimeter
  // times the chords' 1e-3 of its size).
  const RoundedPolygon crescent{{{-0.4, 0.0}, {0.0, 0.3}, {0.4, 0.0}, {0.0, 0.15}}, 0.05};
  const ShapeOutline o = shape_outline(ContactShape{crescent});
  double twice = 0.0, perimeter = 0.0;
  for (std::size_t k = 0; k < o.outline.size(); ++k) {
    twice += cross(o.outline[k], o.outline[(k + 1) % o.outline.size()]);
    perimeter += norm(o.outline[(k + 1) % o.outline.size()] - o.outline[k]);
  }
  const double outline_area = 0.5 * std::fabs(twice), size = bounding_radius(ContactShape{crescent});
  EXPECT_LE(section_area(ContactShape{crescent}), outline_area + perimeter * 1e-3 * size);
  EXPECT_GT(section_area(ContactShape{crescent}), 0.5 * outline_area);
}

// A capsule on a floor, loaded down by F with a moment M: its face's two ends bear
// F/2 + M/L and F/2 - M/L (the moment balance about the center, arms -L/2 and +L/2), while
// |M| <= F L / 2. A circle there bears no moment at all.
TEST(Equilibrium, AFlatFaceBearsAMomentACircleCannot) {
  const Joint j = capsule_on_floor(false);
  const double F = 100.0;
  for (const double M : {0.0, 5.0, -12.0, 19.9}) {
    const EquilibriumResult e = solve_equilibrium(j, Pose{-1.0, 0.0, 0.0}, {0.0, -F}, M, {0.0, 0.0}, 1e-9);
    ASSERT_TRUE(e.carried) << M;
    ASSERT_EQ(e.active, 2);
    for (std::size_t k = 0; k < 2; ++k) {
      const double x = e.touching[k].arm.x;  // from the reference point, the capsule's center
      EXPECT_NEAR(e.touching_force[k], F / 2 - (x > 0 ? 1 : -1) * M / L, 1e-9) << M;
    }
    EXPECT_NEAR(e.force[0], F, 1e-9);
  }
  EXPECT_FALSE(solve_equilibrium(j, Pose{-1.0, 0.0, 0.0}, {0.0, -F}, 20.1, {0.0, 0.0}, 1e-9).carried);  // past F L / 2
  Joint circle = j;
  circle.contacts[0].shape = Circle{r};
  EXPECT_FALSE(solve_equilibrium(circle, Pose{-1.0, 0.0, 0.0}, {0.0, -F}, 5.0, {0.0, 0.0}, 1e-9).carried);
}

// The sizing of that capsule in a slot of its own width, over the poses of the path: a load down F
// lies on the floor's face, pressure F / (L t); no corner bears it (Hertz 0); the pin shears over
// 2 L r + pi r^2; the least rounding the shear allows is the root of pi r^2 + 2 L r = F / tau.
// Turned by 30 deg, the capsule stands on its lower corner: loaded right above it, the corner bears
// F, Hertz at the rounding.
TEST(Sizing, AFlatFaceSpreadsItsLoadOverItsLengthACornerIsHertz) {
  Spec s = parse_spec(vj::test::read_text(std::string(VJ_SPECS) + "/default.json"), "default.json");
  const double F = 500.0;
  s.loads = {LoadCase{"down", {0.0, -F}, 0.0, {0.0, 0.0}}};
  const LoadReport flat = analyse_loads(capsule_on_floor(true), s, nullptr);
  ASSERT_TRUE(flat.carried) << flat.failure;
  const ContactLoad& c = flat.contacts[0];
  EXPECT_NEAR(c.peak_force, F, 1e-9);
  EXPECT_NEAR(c.face_length, L, 1e-12);
  EXPECT_NEAR(c.peak_face_pressure, F / (L * s.thickness), 1e-9);
  EXPECT_EQ(c.peak_hertz_pressure, 0.0);
  const double area = 2 * L * r + kPi * r * r;
  EXPECT_NEAR(c.peak_shear, F / area, 1e-9);
  const double need = F / s.pin.allowable_shear;
  EXPECT_NEAR(c.min_radius, (-2 * L + std::sqrt(4 * L * L + 4 * kPi * need)) / (2 * kPi), 1e-12);
  const double p_allow = std::min(s.pin.allowable_pressure, s.link.allowable_pressure);
  EXPECT_LT(c.peak_face_pressure / p_allow, c.peak_shear / s.pin.allowable_shear);
  EXPECT_EQ(c.governs, "shear");

  const double turn = 30.0 * kDegToRad;
  const Vec2 corner = rotate(Vec2{-L / 2, 0.0}, turn);  // the lower vertex
  s.loads = {LoadCase{"on the corner", {0.0, -F}, 0.0, corner}};
  const LoadReport tilted = analyse_loads(capsule_on_floor(false, turn), s, nullptr);
  ASSERT_TRUE(tilted.carried) << tilted.failure;
  const ContactLoad& k = tilted.contacts[0];
  EXPECT_NEAR(k.peak_force, F, 1e-9);
  EXPECT_EQ(k.peak_face_pressure, 0.0);
  EXPECT_NEAR(k.peak_hertz_pressure, hertz_line_pressure(F / s.thickness, effective_modulus(s.pin, s.link), r), 1e-9);
  const double hertz_need = (F / s.thickness) * effective_modulus(s.pin, s.link) / (kPi * p_allow * p_allow);
  EXPECT_NEAR(k.min_radius, std::max(hertz_need, (-2 * L + std::sqrt(4 * L * L + 4 * kPi * need)) / (2 * kPi)), 1e-12);
  // 500 N shears the pin at 18 times its allowable, presses the corner at 4.6 times: shear governs.
  EXPECT_EQ(k.governs, "shear");
  // With a pin that does not shear, the corner's Hertz and the face's pressure govern.
  s.pin.allowable_shear = 1e9;
  EXPECT_EQ(analyse_loads(capsule_on_floor(false, turn), s, nullptr).contacts[0].governs, "hertz");
  s.loads = {LoadCase{"down", {0.0, -F}, 0.0, {0.0, 0.0}}};
  EXPECT_EQ(analyse_loads(capsule_on_floor(true), s, nullptr).contacts[0].governs, "face_pressure");
}

// A link with play bears its loads where they take it (synth/mechanics/settled_pose.hpp): two
// pins of radius r, d apart, in a slot |y| <= h, loaded as the default spec loads its designs.
// "push across" (400 N down through the reference point) drops both pins on the floor, 200 N each.
// "twist" (150 N up at (2, 0), 1500 N mm) turns the link until it wedges at
// psi_w = asin(2 (h - r) / d), the left pin on the floor and the right one on the ceiling:
//     N_l - N_r + 150 = 0,   (N_l + N_r) (d / 2) cos psi_w = 1500 + 2 cos psi_w 150.
// Before, every pose was skipped (the link turns by far more than 1e-3 rad) and the loads were
// said not carried, with no force on any pin.
TEST(Sizing, ALinkWithPlayBearsItsLoadsWhereTheyTakeIt) {
  const double d = 1.0, h = 0.3, r = 0.1;
  Joint j = vj::test::two_contacts_in_slot(d, h, r);
  j.theta = 0.5;
  j.window = Interval{-10.0, -1.0};
  const Evaluation ev = evaluate_exact(j);
  Spec s = parse_spec(vj::test::read_text(std::string(VJ_SPECS) + "/default.json"), "default.json");
  const double psi_w = std::asin(2.0 * (h - r) / d), c = std::cos(psi_w);
  const double sum = (1500.0 + 2.0 * c * 150.0) / (0.5 * d * c);
  const double n_right = 0.5 * (sum + 150.0), n_left = 0.5 * (sum - 150.0);
  ASSERT_GT(n_left, 200.0);  // the twist, not the push, sizes both pins
  const LoadReport r_all = analyse_loads(j, s, &ev);
  ASSERT_TRUE(r_all.carried) << r_all.failure;
  EXPECT_EQ(r_all.settled, r_all.poses);
  EXPECT_EQ(r_all.poses, 25);
  EXPECT_NEAR(r_all.contacts[0].peak_force, n_left, 1e-6 * n_left);
  EXPECT_NEAR(r_all.contacts[1].peak_force, n_right, 1e-6 * n_right);
  EXPECT_EQ(r_all.contacts[0].worst_case, "twist");
  // The push alone: 200 N on each pin, on the floor.
  Spec push = s;
  push.loads.resize(1);
  ASSERT_EQ(push.loads[0].name, "push across");
  const LoadReport r_push = analyse_loads(j, push, &ev);
  ASSERT_TRUE(r_push.carried) << r_push.failure;
  EXPECT_NEAR(r_push.contacts[0].peak_force, 200.0, 1e-6);
  EXPECT_NEAR(r_push.contacts[1].peak_force, 200.0, 1e-6);
  // Without a profile the loads are taken at the desired poses, as given: with play no pin
  // touches there, and nothing is carried.
  EXPECT_FALSE(analyse_loads(j, s, nullptr).carried);
}

// A load that turns the link to the rotation limit is not carried: one pin in a slot turns freely.
TEST(Sizing, ALoadThatTurnsTheLinkToTheLimitIsNotCarried) {
  Joint j = vj::test::slot(0.3);
  j.contacts = {{"only", {0.0, 0.0}, 0.1}};
  j.theta = 0.5;
  j.window = Interval{-10.0, -1.0};
  const Evaluation ev = evaluate_exact(j);
  Spec s = parse_spec(vj::test::read_text(std::string(VJ_SPECS) + "/default.json"), "default.json");
  const LoadReport r = analyse_loads(j, s, &ev);
  EXPECT_FALSE(r.carried);
  EXPECT_EQ(r.failed_case, "twist");
  EXPECT_NE(r.failure.find("rotation limit"), std::string::npos) << r.failure;
}
