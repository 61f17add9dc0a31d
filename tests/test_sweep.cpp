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
  const std::string h = "index,type,radius,built\n";
  const std::string a = h + "0,P2P2,1,1\n2,P2P2,3,1\n", b = h + "1,P2P2,2,1\n3,P2P2,4,1\n";
  EXPECT_EQ(merge_csv({b, a}, {"b", "a"}), h + "0,P2P2,1,1\n1,P2P2,2,1\n2,P2P2,3,1\n3,P2P2,4,1\n");
  EXPECT_THROW(merge_csv({a, a}, {"a", "a2"}), InputError);
  EXPECT_THROW(merge_csv({a, "index,other\n5,x\n"}, {"a", "c"}), InputError);
}
