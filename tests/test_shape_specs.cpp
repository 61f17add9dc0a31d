// A spec's contact shapes (issue 24, item 3): the crescent family, a polygon searched vertex by
// vertex within its ranges, and contacts' own shapes by name; each read by field, made into
// design variables with their names, and synthesized into files whose shapes are the spec's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/angles.hpp"
#include "geometry/contact_shape.hpp"
#include "synth/io/input_error.hpp"
#include "synth/joints/design_vector.hpp"
#include "synth/search/synthesize.hpp"
#include "synth/spec_file/read_spec.hpp"
#include "text_file.hpp"

using namespace vj;

namespace {

std::string default_text() { return vj::test::read_text(std::string(VJ_SPECS) + "/default.json"); }

// The default spec with `extra` members added ("" when read, else the error's words).
std::string refused(const std::string& extra) {
  std::string t = default_text();
  t.insert(t.rfind('}'), ", " + extra);
  try {
    parse_spec(t, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Spec with(const std::string& extra) {
  std::string t = default_text();
  t.insert(t.rfind('}'), ", " + extra);
  return parse_spec(t, "s.json");
}

bool same(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].x != b[k].x || a[k].y != b[k].y) return false;
  return true;
}

std::vector<std::string> names(const std::vector<DesignVariable>& vars) {
  std::vector<std::string> n;
  for (const DesignVariable& v : vars) n.push_back(v.name());
  return n;
}

}  // namespace

// The crescent: width `size`, simple, not convex (a vertex turns the other way), symmetric about y.
TEST(ShapeSpecs, TheCrescentIsASimplePolygonThatIsNotConvex) {
  const std::vector<Vec2> c = shape_family_polygon("crescent", 2.0, 0.0);
  ASSERT_EQ(c.size(), 8u);
  EXPECT_EQ(rounded_polygon_problem(RoundedPolygon{c, 0.1}), "");
  double lo = 1e9, hi = -1e9;
  int left_turns = 0, right_turns = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    lo = std::min(lo, c[k].x), hi = std::max(hi, c[k].x);
    const double t = cross(c[(k + 1) % 8] - c[k], c[(k + 2) % 8] - c[(k + 1) % 8]);
    (t > 0 ? left_turns : right_turns) += 1;
  }
  EXPECT_NEAR(hi - lo, 2.0, 1e-15);
  EXPECT_GT(left_turns, 0);
  EXPECT_GT(right_turns, 0);
}

TEST(ShapeSpecs, BadShapesAreRefusedByField) {
  EXPECT_EQ(refused(R"("contact_shape": {"kind": "crescent", "size": 1})"), "");
  EXPECT_NE(refused(R"("contact_shape": {"kind": "polygon", "size": 1, "vertices": [[0, 0]]})").find("contact_shape.size"), std::string::npos);
  EXPECT_NE(refused(R"("contact_shape": {"kind": "capsule", "size": 1, "vertices": [[0, 0]]})").find("contact_shape.vertices"), std::string::npos);
  EXPECT_NE(refused(R"("contact_shape": {"kind": "polygon"})").find("contact_shape.vertices"), std::string::npos);
  EXPECT_NE(refused(R"("contact_shape": {"kind": "polygon", "vertices": []})").find("contact_shape.vertices"), std::string::npos);
  EXPECT_NE(refused(R"("contact_shape": {"kind": "polygon", "vertices": [[0, 0, 1]]})").find("contact_shape.vertices[0]"), std::string::npos);
  EXPECT_NE(refused(R"("contact_shape": {"kind": "polygon", "vertices": [[0, "a"]]})").find("contact_shape.vertices[0][1]"), std::string::npos);
  EXPECT_NE(refused(R"("contact_shape": {"kind": "polygon", "vertices": [[{"min": 1, "max": 0}, 0]]})").find("contact_shape.vertices[0][0]"),
            std::string::npos);
  // A bow tie at its ranges' midpoints is no shape.
  const std::string bow = refused(R"("contact_shape": {"kind": "polygon", "vertices": [[0, 0], [1, 1], [1, 0], [0, 1]]})");
  EXPECT_NE(bow.find("contact_shape.vertices"), std::string::npos);
  EXPECT_NE(bow.find("simple polygon"), std::string::npos);
  std::string many = R"("contact_shape": {"kind": "polygon", "vertices": [)";
  for (int k = 0; k < 65; ++k) many += (k ? "," : "") + std::string("[") + std::to_string(std::cos(k * 0.0966)) + "," + std::to_string(std::sin(k * 0.0966)) + "]";
  EXPECT_NE(refused(many + "]}").find("1 to 64 vertices"), std::string::npos);
  // Contacts' own shapes: by a name every type asked for has.
  EXPECT_EQ(refused(R"("contact_shapes": {"c2": {"kind": "capsule", "size": 1}})"), "");
  EXPECT_NE(refused(R"("contact_shapes": {"x1": {"kind": "capsule", "size": 1}})").find("contact_shapes.x1"), std::string::npos);
  EXPECT_NE(refused(R"("contact_shapes": {"c0": {"kind": "capsule", "size": 1}})").find("contact_shapes.c0"), std::string::npos);
  const std::string beyond = refused(R"("contact_shapes": {"c4": {"kind": "capsule", "size": 1}})");  // default.json asks for P1P1 (c1 to c3)
  EXPECT_NE(beyond.find("contact_shapes.c4"), std::string::npos);
  EXPECT_NE(beyond.find("P1P1 has c1 to c3"), std::string::npos);
  EXPECT_NE(refused(R"("contact_shapes": {"c1": {"kind": "capsule"}})").find("contact_shapes.c1.size"), std::string::npos);
  EXPECT_NE(refused(R"("contact_shapes": [])").find("contact_shapes"), std::string::npos);
}

// Searched ranges become variables with names; fixed ones do not. The spec's contact_shape gives
// variables only while some contact takes it.
TEST(ShapeSpecs, EverySearchedRangeIsOneNamedVariable) {
  const Spec poly = with(R"("contact_shape": {"kind": "polygon", "vertices": [[{"min": -2, "max": 0}, 0], [1, {"min": -1, "max": 1}], [0, 1]]})");
  EXPECT_EQ(names(shape_variables(poly, 4)), (std::vector<std::string>{"vertex1_x", "vertex2_y"}));
  const Spec each = with(R"("contact_shape": {"kind": "capsule", "size": {"min": 1, "max": 2}},
                            "contact_shapes": {"c3": {"kind": "triangle", "size": {"min": 0.5, "max": 3}}, "c1": {"kind": "circle"}})");
  EXPECT_EQ(names(shape_variables(each, 3)), (std::vector<std::string>{"shape_size", "shape_size_c3"}));
  const Spec all_own = with(R"("contact_shape": {"kind": "capsule", "size": {"min": 1, "max": 2}},
                               "contact_shapes": {"c1": {"kind": "circle"}, "c2": {"kind": "square", "size": 1}, "c3": {"kind": "square", "size": 1}})");
  EXPECT_TRUE(shape_variables(all_own, 3).empty());
  // The design point gives each contact its own polygon: c1 a circle, c2 the capsule at x, c3 the
  // triangle at its own x.
  const std::vector<DesignVariable> vars = shape_variables(each, 3);
  const DesignPoint d = design_point(each, vars, {1.5, 2.5}, 3);
  ASSERT_EQ(d.params.contact_polygons.size(), 3u);
  EXPECT_TRUE(d.params.contact_polygons[0].empty());
  EXPECT_TRUE(same(d.params.contact_polygons[1], shape_family_polygon("capsule", 1.5, 0.0)));
  EXPECT_TRUE(same(d.params.contact_polygons[2], shape_family_polygon("triangle", 2.5, 0.0)));
}

// Synthesis makes what the spec asks, contact by contact: a searched polygon's vertices within
// their ranges, a named contact's own family at its size, the others circles; every constraint holds.
TEST(ShapeSpecs, SynthesisMakesEachContactsOwnShape) {
  Spec s = with(R"("contact_shapes": {"c1": {"kind": "polygon", "vertices": [[{"min": -1, "max": 0}, 0], [{"min": 0.2, "max": 1}, 0], [0, {"min": 0.2, "max": 1}]]},
                                      "c3": {"kind": "triangle", "size": 1.5}})");
  s.optimizer.max_evaluations = 40;
  const SynthResult r = synthesize(s, "P2P2");
  ASSERT_TRUE(r.ok) << r.message;
  const auto& cs = r.geometry.joint.contacts;
  ASSERT_EQ(cs.size(), 4u);
  const RoundedPolygon* c1 = std::get_if<RoundedPolygon>(&cs[0].shape);
  ASSERT_NE(c1, nullptr);
  ASSERT_EQ(c1->polygon.size(), 3u);
  EXPECT_TRUE(c1->polygon[0].x >= -1.0 && c1->polygon[0].x <= 0.0 && c1->polygon[0].y == 0.0);
  EXPECT_TRUE(c1->polygon[1].x >= 0.2 && c1->polygon[1].x <= 1.0 && c1->polygon[1].y == 0.0);
  EXPECT_TRUE(c1->polygon[2].y >= 0.2 && c1->polygon[2].y <= 1.0 && c1->polygon[2].x == 0.0);
  for (std::size_t k = 0; k < r.design_names.size(); ++k) {
    if (r.design_names[k] == "vertex1_x_c1") EXPECT_EQ(r.design[k], c1->polygon[0].x);
    if (r.design_names[k] == "vertex3_y_c1") EXPECT_EQ(r.design[k], c1->polygon[2].y);
  }
  EXPECT_NE(std::find(r.design_names.begin(), r.design_names.end(), "vertex2_x_c1"), r.design_names.end());
  EXPECT_TRUE(std::holds_alternative<Circle>(cs[1].shape));
  EXPECT_TRUE(same(std::get<RoundedPolygon>(cs[2].shape).polygon, shape_family_polygon("triangle", 1.5, 0.0)));
  EXPECT_TRUE(std::holds_alternative<Circle>(cs[3].shape));
  for (const ConstraintCheck& c : r.constraints) EXPECT_TRUE(c.satisfied) << c.name;
}

// The shipped example of shaped pins reads, and asks what docs/joints.md says it does.
TEST(ShapeSpecs, TheShippedSquarePinsSpecReads) {
  const Spec s = parse_spec(vj::test::read_text(std::string(VJ_SPECS) + "/square_pins_75.json"), "square_pins_75.json");
  EXPECT_EQ(s.contact_shape.kind, "square");
  EXPECT_EQ(s.contact_shape.size.lo, 0.5);
  EXPECT_EQ(s.contact_shape.size.hi, 6.0);
  EXPECT_NEAR(s.theta, 75.0 * kDegToRad, 1e-15);
  EXPECT_EQ(s.types, std::vector<std::string>{"P2P2"});
  EXPECT_EQ(names(shape_variables(s, 4)), std::vector<std::string>{"shape_size"});
}
