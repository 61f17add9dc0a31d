// Sweeps (issue 5): option parsing, point order, and merging shards.
#include <gtest/gtest.h>

#include "synth/io/input_error.hpp"
#include "synth/search/sweep.hpp"

using namespace vj;

TEST(Sweep, VaryParsing) {
  const SweepFactor f = parse_vary("radius=0.02:0.2:10");
  EXPECT_EQ(f.name, "radius");
  ASSERT_EQ(f.values.size(), 10u);
  EXPECT_DOUBLE_EQ(f.values.front(), 0.02);
  EXPECT_DOUBLE_EQ(f.values.back(), 0.2);
  EXPECT_EQ(parse_vary("theta=45:85:9").values[1], 50.0);
  for (const char* bad : {"radius=0.2:0.02:10", "radius=0.02:0.2", "speed=1:2:3", "theta=45:95:3", "radius=a:b:3", "ch1=-1:2:3"})
    EXPECT_THROW(parse_vary(bad), InputError) << bad;
}

TEST(Sweep, MergeRestoresOrderAndRejectsRepeats) {
  const std::string h = "index,sweep_id,sweep_points,type,radius,built\n";
  auto row = [&](int i, const std::string& sid = "00112233445566aa", int total = 4) {
    return std::to_string(i) + "," + sid + "," + std::to_string(total) + ",P2P2," + std::to_string(i + 1) + ",1\n";
  };
  const std::string a = h + row(0) + row(2), b = h + row(1) + row(3);
  EXPECT_EQ(merge_csv({b, a}, {"b", "a"}), h + row(0) + row(1) + row(2) + row(3));
  EXPECT_THROW(merge_csv({a, a}, {"a", "a2"}), InputError);                        // a part twice
  EXPECT_THROW(merge_csv({a, "index,other\n5,x\n"}, {"a", "c"}), InputError);      // another header
  auto problem = [](const std::vector<std::string>& parts) {
    try {
      std::vector<std::string> names;
      for (std::size_t k = 0; k < parts.size(); ++k) names.push_back("p" + std::to_string(k));
      merge_csv(parts, names);
      return std::string();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
  };
  // A shard left out: named with the missing points.
  EXPECT_NE(problem({a}).find("2 of 4 points missing (first: 1, 3)"), std::string::npos) << problem({a});
  // Shards of two different sweeps with the same header.
  EXPECT_NE(problem({a, h + row(1, "ffeeddccbbaa9988") + row(3, "ffeeddccbbaa9988")}).find("p1: line 2: a row of another sweep"),
            std::string::npos);
  // Garbage rows.
  EXPECT_NE(problem({a, h + "garbage\n"}).find("p1: line 2: expected a row of the header's 6 columns"), std::string::npos);
  EXPECT_NE(problem({a, h + "9,00112233445566aa,4,P2P2,1,1\n"}).find("point 9 out of range"), std::string::npos);
}

// The heat map people read (issue 13, item 5): ticks at the factors' values, axes named with their
// units, and a colour bar from 0 to the largest rotation [deg].
TEST(Sweep, HeatMapHasTicksAxesAndAColourBar) {
  const SweepFactor r = parse_vary("radius=0.5:2.5:3"), t = parse_vary("theta=50:70:3");
  std::vector<SweepPoint> pts;
  for (long k = 0; k < 9; ++k) {
    SweepPoint p;
    p.index = k;
    p.type = "P2P2";
    p.values = {r.values[static_cast<std::size_t>(k % 3)], t.values[static_cast<std::size_t>(k / 3)]};
    p.built = true;
    p.rotation_deg = 1.0 + static_cast<double>(k);
    pts.push_back(p);
  }
  const std::string svg = sweep_chart_svg({r, t}, pts, "P2P2");
  for (const char* want : {">radius [mm]<", ">theta [deg]<", "linearGradient", ">9 deg<", ">0<", ">1.5<", ">60<", ">invalid<"})
    EXPECT_NE(svg.find(want), std::string::npos) << want;
}
