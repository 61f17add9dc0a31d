// The vjsynth executable: exit status 2 and nothing written on bad input; outputs on good input.
#include <gtest/gtest.h>

#include "synth/joints/thesis_constraints.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {
// Runs vjsynth with `args`; its output (stdout and stderr) goes to a file of this call's own, as
// CTest runs these tests in parallel processes.
int run(const std::string& args, std::string* out = nullptr) {
  static int calls = 0;
  const std::string capture = (fs::temp_directory_path() / ("vj_cli_out_" + std::to_string(::getpid()) + "_" +
                                                            std::to_string(++calls) + ".txt")).string();
  const int status = std::system((std::string(VJ_BINARY) + " " + args + " >" + capture + " 2>&1").c_str());
  if (out) {
    std::ifstream in(capture);
    std::stringstream ss;
    ss << in.rdbuf();
    *out = ss.str();
  }
  fs::remove(capture);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("vj_cli_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// specs/default.json with one type and `evaluations` evaluations, written to `path`.
void write_default_spec_for(const fs::path& path, const std::string& type, int evaluations) {
  std::ifstream in(std::string(VJ_SPECS) + "/default.json");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string spec = ss.str();
  auto swap = [&spec](const std::string& from, const std::string& to) { spec.replace(spec.find(from), from.size(), to); };
  swap("\"types\": [\"P1P1\", \"P1P2\", \"P2P2\"]", "\"types\": [\"" + type + "\"]");
  swap("\"max_evaluations\": 240", "\"max_evaluations\": " + std::to_string(evaluations));
  std::ofstream(path) << spec;
}

}  // namespace

TEST(Cli, BadFileExitsTwoAndWritesNothing) {
  const fs::path d = scratch("bad");
  std::ofstream(d / "bad.json") << R"({"theta_deg": 120, "walls": [{"points": [[0,0]], "closed": false}], "contacts": []})";
  std::string out;
  EXPECT_EQ(run("eval " + (d / "bad.json").string() + " --profile " + (d / "p.csv").string(), &out), 2);
  EXPECT_NE(out.find("theta_deg: expected an angle in (0, 90) degrees, got 120"), std::string::npos) << out;
  EXPECT_NE(out.find("walls[0].points"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "p.csv"));
}

TEST(Cli, BadOptionValuesExitTwo) {
  const fs::path d = scratch("opt");
  EXPECT_EQ(run("geometry p2p2 --theta 95 -o " + (d / "g.json").string()), 2);
  EXPECT_FALSE(fs::exists(d / "g.json"));
  ASSERT_EQ(run("geometry p2p2 -o " + (d / "g.json").string()), 0);
  std::string out;
  EXPECT_EQ(run("eval " + (d / "g.json").string() + " --method grid --grid-size 10x10", &out), 2);
  EXPECT_NE(out.find("--grid-size"), std::string::npos);
  EXPECT_EQ(run("eval " + (d / "g.json").string() + " --window 1:0", &out), 2);
  EXPECT_NE(out.find("--window"), std::string::npos);
  EXPECT_EQ(run("eval " + (d / "missing.json").string(), &out), 2);
  // The reachable search's options: named, with the value as given (degrees), before any work.
  EXPECT_EQ(run("eval " + (d / "g.json").string() + " --reach-tol-deg -1", &out), 2);
  EXPECT_NE(out.find("--reach-tol-deg: expected a number in (0, 45), got -1"), std::string::npos) << out;
  EXPECT_EQ(run("eval " + (d / "g.json").string() + " --reach-max-work 5", &out), 2);
  EXPECT_NE(out.find("--reach-max-work: expected a whole number from 1000 to 1e7, got 5"), std::string::npos) << out;
  EXPECT_EQ(run("eval " + (d / "g.json").string() + " --samples 1000000000", &out), 2);  // hours of work: refused
  EXPECT_NE(out.find("--samples: expected a whole number from 2 to 100000, got 1e+09"), std::string::npos) << out;
}

TEST(Cli, EvalJsonHasTheContractFields) {
  const fs::path d = scratch("json");
  ASSERT_EQ(run("geometry P2P2 --ch1 1 --ch2 1 --theta 76 --radius 0.1 -o " + (d / "p2p2.json").string()), 0);
  std::string out;
  ASSERT_EQ(run("eval " + (d / "p2p2.json").string() + " --json --profile " + (d / "prof.csv").string(), &out), 0);
  const auto j = nlohmann::json::parse(out);
  for (const char* k : {"blocked", "max_undesired_rotation_rad", "max_undesired_rotation_deg", "argmax_x",
                        "max_undesired_translation", "window", "method", "seconds", "profile"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["method"], "exact");
  EXPECT_FALSE(j["blocked"].get<bool>());
  EXPECT_TRUE(j["profile"][0].contains("psi_plus_rad"));
  EXPECT_TRUE(fs::exists(d / "prof.csv"));
}

TEST(Cli, DemoWritesItsOutputs) {
  const fs::path d = scratch("demo");
  ASSERT_EQ(run("demo -o " + d.string()), 0);
  for (const char* f : {"geometry.json", "evaluation.json", "profile.csv"}) EXPECT_TRUE(fs::exists(d / f)) << f;
}

TEST(Cli, SynthBadSpecExitsTwoAndWritesNothing) {
  const fs::path d = scratch("synth_bad");
  std::ofstream(d / "bad.json") << R"({"name": "x", "theta_deg": 0, "types": ["P9"], "loads": []})";
  std::string out;
  EXPECT_EQ(run("synth " + (d / "bad.json").string() + " -o " + (d / "out").string(), &out), 2);
  EXPECT_NE(out.find("theta_deg: expected an angle from 1 to 89 degrees, got 0"), std::string::npos) << out;
  EXPECT_NE(out.find("types[0]: expected one of"), std::string::npos) << out;
  EXPECT_NE(out.find("channels: missing"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(Cli, SynthWritesTheFourFilesPerType) {
  const fs::path d = scratch("synth_ok");
  write_default_spec_for(d / "spec.json", "P2P2", 20);
  std::string out;
  ASSERT_EQ(run("synth " + (d / "spec.json").string() + " -q -o " + (d / "out").string(), &out), 0) << out;
  for (const char* f : {"geometry.json", "summary.json", "profile.csv", "drawing.svg"})
    EXPECT_TRUE(fs::exists(d / "out" / "P2P2" / f)) << f;
  const auto summary = nlohmann::json::parse(std::ifstream(d / "out" / "P2P2" / "summary.json"));
  for (const char* k : {"status", "message", "evaluations", "seconds", "nominal_objective_rad", "objective_rad",
                        "max_undesired_rotation_rad", "constraints", "contacts"})
    EXPECT_TRUE(summary.contains(k)) << k;
  EXPECT_TRUE(summary["contacts"][0].contains("peak_normal_force_N"));
  EXPECT_TRUE(summary["contacts"][0].contains("peak_pressure_MPa"));
  // The geometry file reads back with vjsynth eval.
  EXPECT_EQ(run("eval " + (d / "out" / "P2P2" / "geometry.json").string() + " --no-reachable", &out), 0) << out;
}

// A type with no valid design: exit 1, the finding, and where its loads fail (the pose, what
// touches there), so the designer reads more than a load case's name. P1P1 on the default spec at
// 20 evaluations breaks "twist" where only its P1 pair holds the link.
TEST(Cli, SynthSaysWhereTheLoadsOfATypeWithNoValidDesignFail) {
  const fs::path d = scratch("synth_none");
  write_default_spec_for(d / "spec.json", "P1P1", 20);
  std::string out;
  ASSERT_EQ(run("synth " + (d / "spec.json").string() + " -q -o " + (d / "out").string(), &out), 1) << out;
  EXPECT_NE(out.find("error: P1P1: no valid design found in 20 evaluations: cannot carry load case"), std::string::npos) << out;
  EXPECT_NE(out.find("\n  its loads: load case \""), std::string::npos) << out;
  EXPECT_NE(out.find("is not carried at x = "), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "out" / "P1P1" / "geometry.json"));
}

TEST(Cli, DrawSliceWritesCgalSvgAndRefusesBadInput) {
  const fs::path d = scratch("slice");
  ASSERT_EQ(run("geometry P2P2 --theta 60 --radius 0.1 -o " + (d / "g.json").string()), 0);
  ASSERT_EQ(run("draw " + (d / "g.json").string() + " --slice-deg 1.5 --zoom 0.5 -o " + (d / "s.svg").string()), 0);
  std::ifstream in(d / "s.svg");
  std::stringstream ss;
  ss << in.rdbuf();
  for (const char* c : {"c1", "c2", "c3", "c4"}) EXPECT_NE(ss.str().find(std::string("<title>") + c + " would enter"), std::string::npos) << c;
  std::string out;
  EXPECT_EQ(run("draw " + (d / "g.json").string() + " --slice-deg 95 -o " + (d / "bad.svg").string(), &out), 2);
  EXPECT_NE(out.find("--slice-deg"), std::string::npos) << out;
  // A closed wall that crosses itself has no Minkowski sum: a clear error, exit 2, nothing written.
  std::ofstream(d / "bow.json") << R"({"theta_deg": 60, "walls": [{"points": [[0,0],[2,2],[2,0],[0,2]], "closed": true}],
                                     "contacts": [{"name": "c", "center": [-3, 0], "radius": 0.2}]})";
  EXPECT_EQ(run("draw " + (d / "bow.json").string() + " --slice-deg 1 -o " + (d / "bow.svg").string(), &out), 2);
  EXPECT_NE(out.find("walls[0]"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "bad.svg"));
  EXPECT_FALSE(fs::exists(d / "bow.svg"));
}

TEST(Cli, CompareWritesTablesReportValidTypesAndTheRecommendedDxf) {
  const fs::path d = scratch("compare");
  std::string out;
  ASSERT_EQ(run(std::string("compare ") + VJ_SPECS + "/default.json -o " + d.string(), &out), 0) << out;
  for (const char* f : {"comparison.md", "comparison.json", "report.html", "P2P2/geometry.json", "P2P2/summary.json",
                        "P2P2/profile.csv", "P2P2/drawing.svg", "P2P2/joint.dxf"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  // A type's files are written exactly when its result is valid (the default spec's P1P2 is not:
  // its least violating design cannot carry the "twist" case, or escapes as well, as the loads'
  // share moves it); an invalid one gets its summary.json alone,
  // with what it breaks and the advice (issue 27), and no geometry.
  std::ifstream in(d / "comparison.json");
  const nlohmann::json rows = nlohmann::json::parse(in);
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) {
    const fs::path td = d / row["type"].get<std::string>();
    EXPECT_EQ(fs::exists(td / "geometry.json"), row["valid"].get<bool>()) << row.dump();
    EXPECT_TRUE(fs::exists(td / "summary.json")) << row.dump();
    if (row["type"] == "P1P2") {
      EXPECT_FALSE(row["valid"].get<bool>());
      EXPECT_EQ(row["outcome"], "no valid design found");
      std::ifstream sj(td / "summary.json");
      const nlohmann::json sum = nlohmann::json::parse(sj);
      EXPECT_EQ(sum["outcome"], "no valid design found");
      const std::string finding = sum["finding"].get<std::string>();
      EXPECT_TRUE(finding.find("escapes") != std::string::npos || finding.find("cannot carry load case \"twist\"") != std::string::npos) << finding;
      EXPECT_TRUE(sum["advice"].is_array());
      EXPECT_FALSE(fs::exists(td / "drawing.svg"));
    }
    if (row["recommended"].get<bool>()) {
      EXPECT_EQ(row["type"], "P2P2");
    }
  }
  EXPECT_EQ(run("eval " + (d / "P2P2/geometry.json").string()), 0);
}

// Conventions (issue 13, items 8 and 9): --version, a bare vjsynth prints its usage (exit 2), and
// outputs carry no -0 and no 59.99999999999999 for an angle given as 60.
TEST(Cli, VersionUsageAndTidyNumbers) {
  std::string out;
  EXPECT_EQ(run("--version", &out), 0);
  EXPECT_NE(out.find("vjsynth 0.1.0"), std::string::npos) << out;
  EXPECT_EQ(run("", &out), 2);
  EXPECT_NE(out.find("Usage: vjsynth"), std::string::npos) << out;
  // Issue 25: the usage lists the commands (it listed none: the check ran before they were added).
  for (const char* c : {"synth", "compare", "eval", "tolerance", "drive"}) EXPECT_NE(out.find(std::string("  ") + c + " "), std::string::npos) << c << "\n" << out;
  // Issue 25: classify --sweeps printed its constraints as raw JSON, 89.0000000000001 among them;
  // the terminal line has six significant digits (the JSON files keep every digit).
  ASSERT_EQ(run("classify --sweeps", &out), 0);
  EXPECT_EQ(out.find("0000000"), std::string::npos) << out;
  EXPECT_EQ(out.find("9999999"), std::string::npos) << out;
  EXPECT_NE(out.find("89.0]"), std::string::npos) << out;
  const fs::path d = scratch("tidy");
  ASSERT_EQ(run("geometry P2P2 --theta 60 --ch1 12 --ch2 15 --radius 1.2 -o " + (d / "g.json").string()), 0);
  const std::string g = [&] { std::ifstream in(d / "g.json"); std::stringstream ss; ss << in.rdbuf(); return ss.str(); }();
  EXPECT_EQ(g.find("59.999"), std::string::npos);
  ASSERT_EQ(run("eval " + (d / "g.json").string() + " --json --profile " + (d / "p.csv").string(), &out), 0);
  EXPECT_FALSE(std::regex_search(out, std::regex(R"(-0(\.0+)?[^0-9.eE])"))) << "a -0 in eval --json";
  const std::string csv = [&] { std::ifstream in(d / "p.csv"); std::stringstream ss; ss << in.rdbuf(); return ss.str(); }();
  EXPECT_EQ(csv.find(",-0,"), std::string::npos);
  // summary.json's Eq. 5.1 value read 59.99999999999999 for a 60 deg spec: theta as given.
  vj::JointParams p;
  p.theta = 60.0 * vj::kDegToRad;
  p.ch1 = 12.0;
  p.ch2 = 15.0;
  EXPECT_EQ(vj::eq_5_1_check(p).value, 60.0);
}

// Meaningless option combinations are refused, not ignored (issue 13, item 8).
TEST(Cli, DrawOptionsThatNeedEachOther) {
  const fs::path d = scratch("drawopts");
  ASSERT_EQ(run("geometry P2P2 -o " + (d / "g.json").string()), 0);
  std::string out;
  EXPECT_EQ(run("draw " + (d / "g.json").string() + " --zoom 0.5 -o " + (d / "a.svg").string(), &out), 2);
  EXPECT_NE(out.find("--zoom requires --slice-deg"), std::string::npos) << out;
  EXPECT_EQ(run("draw " + (d / "g.json").string() + " --slice-deg 1 --show-peak -o " + (d / "a.svg").string(), &out), 2);
  EXPECT_FALSE(fs::exists(d / "a.svg"));
  EXPECT_EQ(run("draw " + (d / "g.json").string() + " --slice-deg 1 --zoom 0.5 -o " + (d / "a.svg").string(), &out), 0) << out;
}

// eval: an option of the other method is refused, not ignored (issue 13, item 8).
TEST(Cli, EvalOptionsOfTheOtherMethodAreRefused) {
  const fs::path d = scratch("evalopts");
  ASSERT_EQ(run("geometry P2P2 -o " + (d / "g.json").string()), 0);
  std::string out;
  EXPECT_EQ(run("eval " + (d / "g.json").string() + " --grid-size 10x10x10", &out), 2);
  EXPECT_NE(out.find("--grid-size: a grid-method option; expected with --method grid"), std::string::npos) << out;
  EXPECT_EQ(run("eval " + (d / "g.json").string() + " --method grid --samples 5 --grid-size 20x20x20", &out), 2);
  EXPECT_NE(out.find("--samples: an exact-method option"), std::string::npos) << out;
  EXPECT_EQ(run("eval " + (d / "g.json").string() + " --method grid --grid-size 20x20x20", &out), 0) << out;
}

// Progress on the commands that can run longer than a second (issue 13): a line on a terminal
// (util-linux's `script` gives the command one), none with -q, none when stderr is not one.
TEST(Cli, EvalAndClassifySayWhatTheyDoOnATerminalOnly) {
  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1) to make a terminal";
  const fs::path d = scratch("progress");
  ASSERT_EQ(run("geometry P2P2 -o " + (d / "g.json").string()), 0);
  const std::string g = (d / "g.json").string();
  auto on_terminal = [&](const std::string& args) {
    const std::string out = (d / "tty.txt").string();
    std::system(("script -qec \"" + std::string(VJ_BINARY) + " " + args + "\" /dev/null > " + out + " 2>&1").c_str());
    std::ifstream in(out);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  EXPECT_NE(on_terminal("eval " + g).find("evaluating " + g + ": slice measure, then the reachable rotation's bracket ..."),
            std::string::npos);
  EXPECT_EQ(on_terminal("eval " + g + " -q").find("evaluating "), std::string::npos);
  std::string piped;
  ASSERT_EQ(run("eval " + g, &piped), 0);
  EXPECT_EQ(piped.find("evaluating "), std::string::npos);
  EXPECT_NE(on_terminal("classify --theta 60").find("classifying every type and variation ..."), std::string::npos);
  fs::remove_all(d);
}

// A key or name in someone's file cannot drive the terminal: the error line that quotes it shows
// its control characters as \xHH (an escape sequence in a contact's name read raw before).
TEST(Cli, ErrorLinesShowControlCharactersAsEscapes) {
  const fs::path d = scratch("terminal");
  ASSERT_EQ(run("geometry P2P2 -o " + (d / "g.json").string()), 0);
  std::ofstream(d / "req.json") << "{\"friction\": {\"mu\": 0.2, \"loads\": [{\"name\": \"a\", \"force\": [0, -1]}], "
                                   "\"contact_mu\": {\"\\u001b[2Jc1\": 0.1}}, \"\\u0007bell\": 1}";
  std::string out;
  EXPECT_EQ(run("drive " + (d / "g.json").string() + " --request " + (d / "req.json").string(), &out), 2);
  EXPECT_EQ(out.find('\x1b'), std::string::npos) << out;
  EXPECT_NE(out.find("\\x1b[2Jc1"), std::string::npos) << out;
}
