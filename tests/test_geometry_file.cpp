// The geometry file contract: round trip, and every bad input named with its field and value.
#include <gtest/gtest.h>

#include "synth/io/geometry_file.hpp"
#include "synth/io/input_error.hpp"
#include "synth/joints/p2p2.hpp"

using namespace vj;

namespace {
// All problems reported for `text`, joined; empty when it parses.
std::string problems(const std::string& text) {
  try {
    parse_geometry(text, "f.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
const char* kGood = R"({"theta_deg": 76, "walls": [{"points": [[-50, 0.6], [0.1, 0.6], [12, 48]], "closed": false}],
  "contacts": [{"name": "c1", "center": [-0.62, -0.5], "radius": 0.1}], "window": [-1.5, 1.5]})";
}  // namespace

TEST(GeometryFile, ExampleOfTheContractParses) {
  EXPECT_EQ(problems(kGood), "");
  const GeometryFile g = parse_geometry(kGood, "f.json");
  EXPECT_NEAR(g.joint.theta, 76 * 3.14159265358979 / 180, 1e-12);
  ASSERT_TRUE(g.joint.window.has_value());
  EXPECT_EQ(g.joint.window->lo, -1.5);
}

TEST(GeometryFile, RoundTripIsExact) {
  const GeometryFile g = make_p2p2(a2_params());
  const std::string once = geometry_to_json(g).dump();
  const GeometryFile back = parse_geometry(once, "mem");
  EXPECT_EQ(geometry_to_json(back).dump(), once);
}

TEST(GeometryFile, BadInputsNameTheFieldAndValue) {
  EXPECT_NE(problems("{not json").find("malformed JSON"), std::string::npos);
  EXPECT_NE(problems(R"({"walls": [], "contacts": []})").find("theta_deg: missing"), std::string::npos);
  auto with = [](const std::string& from, const std::string& to) {
    std::string s = kGood;
    s.replace(s.find(from), from.size(), to);
    return problems(s);
  };
  EXPECT_NE(with("\"theta_deg\": 76", "\"theta_deg\": 95").find("theta_deg: expected an angle in (0, 90) degrees, got 95"), std::string::npos);
  EXPECT_NE(with("\"theta_deg\": 76", "\"theta_deg\": \"76\"").find("theta_deg: expected a finite number, got \"76\""), std::string::npos);
  EXPECT_NE(with("\"radius\": 0.1", "\"radius\": -0.1").find("contacts[0].radius: expected a radius >= 0, got -0.1"), std::string::npos);
  // A contact's shape: "circle" (the default) is the one vjsynth reads so far.
  EXPECT_EQ(with("\"radius\": 0.1", "\"shape\": \"circle\", \"radius\": 0.1"), "");
  EXPECT_NE(with("\"radius\": 0.1", "\"shape\": \"square\", \"radius\": 0.1").find("contacts[0].shape: expected \"circle\""), std::string::npos);
  EXPECT_NE(with("\"radius\": 0.1", "\"radius\": NaN").find("malformed JSON"), std::string::npos);  // JSON has no NaN
  EXPECT_NE(with("[[-50, 0.6], [0.1, 0.6], [12, 48]]", "[[-50, 0.6]]").find("walls[0].points: expected a list of at least 2 points"), std::string::npos);
  EXPECT_NE(with("[0.1, 0.6], [12, 48]", "[0.1, 0.6], [0.1, 0.6]").find("walls[0].points[2]: repeats the previous point"), std::string::npos);
  EXPECT_NE(with("\"closed\": false", "\"closed\": 0").find("walls[0].closed: expected true or false, got 0"), std::string::npos);
  EXPECT_NE(with("\"center\": [-0.62, -0.5]", "\"center\": [1, 2, 3]").find("contacts[0].center: expected 2 numbers [x, y], got [1,2,3]"), std::string::npos);
  EXPECT_NE(with("\"window\": [-1.5, 1.5]", "\"window\": [1.5, -1.5]").find("window: expected [lo, hi] with lo < hi"), std::string::npos);
  // All problems at once.
  const std::string many = with("\"theta_deg\": 76", "\"theta_deg\": 0, \"x\": 1").empty() ? "" : with("\"radius\": 0.1", "\"radius\": -1");
  EXPECT_NE(problems(R"({"theta_deg": 0, "walls": 3, "contacts": [{"name": 1, "center": [0, 0], "radius": -1}]})").find("walls: expected"), std::string::npos);
  const std::string all = problems(R"({"theta_deg": 0, "walls": 3, "contacts": [{"name": 1, "center": [0, 0], "radius": -1}]})");
  EXPECT_NE(all.find("theta_deg"), std::string::npos);
  EXPECT_NE(all.find("contacts[0].name"), std::string::npos);
  EXPECT_NE(all.find("contacts[0].radius"), std::string::npos);
  (void)many;
}

// Units travel with the geometry (issue 13, item 3): read, written back, refused when unknown.
TEST(GeometryFile, LengthUnitIsReadWrittenAndChecked) {
  GeometryFile g = parse_geometry(kGood, "f.json");
  EXPECT_EQ(g.length_unit, "");
  EXPECT_EQ(unit_words(g), "joint units");
  EXPECT_FALSE(geometry_to_json(g).contains("units"));
  std::string with_mm = kGood;
  with_mm.insert(1, "\"units\": {\"length\": \"mm\"}, ");
  g = parse_geometry(with_mm, "f.json");
  EXPECT_EQ(g.length_unit, "mm");
  EXPECT_EQ(parse_geometry(geometry_to_json(g).dump(), "again").length_unit, "mm");
  std::string bad = kGood;
  bad.insert(1, "\"units\": {\"length\": \"furlong\"}, ");
  EXPECT_NE(problems(bad).find("units.length: expected one of \"mm\", \"cm\", \"m\", \"in\", got \"furlong\""), std::string::npos)
      << problems(bad);
}
