// Hostile input (issue 11): every row of the fuzzing report, refused with exit 2 before any work,
// naming the file, the field and the value, with no signal and nothing written; text from inputs
// escaped where it is written.
#include <gtest/gtest.h>

#include "cli_run.hpp"
#include "text_file.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

#include "synth/io/atomic_file.hpp"
#include "synth/io/geometry_file.hpp"
#include "synth/io/output_set.hpp"
#include "synth/io/input_error.hpp"
#include "synth/io/text_escape.hpp"
#include "synth/joints/p2p2.hpp"
#include "synth/search/sweep.hpp"
#include "synth/search/synthesize.hpp"
#include "synth/spec_file/read_spec.hpp"

namespace fs = std::filesystem;
using namespace vj;

namespace {

std::string read(const fs::path& p) { return vj::test::read_text(p); }

std::string default_spec() { return read(fs::path(VJ_SPECS) / "default.json"); }

std::string with(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::logic_error("with: no " + from);
  return s.replace(at, from.size(), to);
}

// The problems a reader reports for `text`, joined ("" when it parses).
template <class Reader>
std::string problems_of(Reader read_it, const std::string& text) {
  try {
    read_it(text);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}
std::string spec_problems(const std::string& text) {
  return problems_of([](const std::string& t) { parse_spec(t, "s.json"); }, text);
}
std::string geometry_problems(const std::string& text) {
  return problems_of([](const std::string& t) { parse_geometry(t, "g.json"); }, text);
}
std::string a2_text() { return geometry_to_json(make_p2p2(a2_params())).dump(); }

int run(const std::string& args, std::string* out = nullptr) { return vj::test::run_vjsynth(args, out, "vj_hostile"); }
fs::path scratch(const std::string& name) { return vj::test::scratch_dir("vj_hostile", name); }

}  // namespace

// A key repeated in one object (JSON leaves which value counts; nlohmann kept the last, and the
// file was read with exit 0 as if the first were not there): refused by its path, exit 2, before
// any work and with nothing written. The same key in two objects is two keys.
TEST(Hostile, ARepeatedKeyIsRefusedByItsPath) {
  EXPECT_NE(spec_problems(with(default_spec(), "\"theta_deg\": 60", "\"theta_deg\": 60, \"theta_deg\": 75"))
                .find("s.json: theta_deg: the key appears twice in its object; expected each key once"),
            std::string::npos);
  EXPECT_NE(spec_problems(with(default_spec(), "\"E\": 210000,", "\"E\": 210000, \"E\": 1,")).find("s.json: materials.pin.E: the key appears twice"),
            std::string::npos);
  EXPECT_NE(spec_problems(with(default_spec(), "\"force\": [0, -400],", "\"force\": [0, -400], \"force\": [0, 400],"))
                .find("s.json: loads[0].force: the key appears twice"),
            std::string::npos);
  EXPECT_EQ(spec_problems(default_spec()), "");  // "E" in pin and in link, "name" in each load case
  // The generator's parameters come first in the file: its theta_deg is the one repeated.
  EXPECT_NE(geometry_problems(with(a2_text(), "\"theta_deg\":", "\"theta_deg\":10,\"theta_deg\":")).find("g.json: generator.parameters.theta_deg: the key appears twice"),
            std::string::npos);
  EXPECT_NE(geometry_problems(with(a2_text(), "\"walls\":", "\"walls\":[],\"walls\":")).find("g.json: walls: the key appears twice"),
            std::string::npos);
  const fs::path dir = scratch("repeated_key");
  const fs::path spec = dir / "spec.json";
  std::ofstream(spec) << with(default_spec(), "\"thickness\": 6", "\"thickness\": 6, \"thickness\": 0.5");
  std::string out;
  EXPECT_EQ(run("synth " + spec.string() + " -o " + (dir / "out").string(), &out), 2) << out;
  EXPECT_NE(out.find("thickness: the key appears twice"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Hostile, DeepNestingIsRefusedBeforeParsing) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_NE(spec_problems(deep).find("s.json: arrays and objects nested more than 64 deep"), std::string::npos);
  EXPECT_NE(spec_problems(with(default_spec(), "\"theta_deg\": 60", "\"theta_deg\": " + deep)).find("nested more than 64"),
            std::string::npos);
  // A valid geometry whose free-form generator is deep.
  const std::string g = with(a2_text(), "\"generator\":{", "\"generator\":{\"deep\":" + deep + ",");
  EXPECT_NE(geometry_problems(g).find("g.json: arrays and objects nested more than 64 deep"), std::string::npos);
  // At the limit it still reads: 64 levels in the generator (the file's own object is the first).
  const std::string ok63 = std::string(62, '[') + std::string(62, ']');
  EXPECT_EQ(geometry_problems(with(a2_text(), "\"generator\":{", "\"generator\":{\"deep\":" + ok63 + ",")), "");
  // Brackets inside strings do not count.
  EXPECT_EQ(geometry_problems(with(a2_text(), "\"generator\":{", "\"generator\":{\"s\":\"" + std::string(1000, '[') + "\",")), "");
}

TEST(Hostile, ANumberBeyondADoubleNamesItsField) {
  EXPECT_NE(spec_problems(with(default_spec(), "\"theta_deg\": 60", "\"theta_deg\": 1e400"))
                .find("s.json: theta_deg: expected a finite number, got '1e400'"),
            std::string::npos);
  const std::string p = spec_problems(with(default_spec(), "\"force\": [0, -400]", "\"force\": [0, -4e999]"));
  EXPECT_NE(p.find("loads[0].force[1]: expected a finite number, got '-4e999'"), std::string::npos) << p;
}

// The generator block is kept as is, but drawings and reports read its type and variation: a
// number for the type (which made `draw` stop with a JSON library exception) is refused up front.
TEST(Hostile, AGeneratorsTypeAndVariationAreChecked) {
  const std::string a2 = a2_text();
  EXPECT_NE(geometry_problems(with(a2, "\"type\":\"P2P2\"", "\"type\":5")).find("g.json: generator.type: expected a joint type's name, a string, got 5"),
            std::string::npos);
  EXPECT_NE(geometry_problems(with(a2, "\"variation\":1", "\"variation\":1.5")).find("g.json: generator.variation: expected a variation number"),
            std::string::npos);
  EXPECT_EQ(geometry_problems(with(a2, "\"type\":\"P2P2\"", "\"type\":\"my own\"")), "");  // any name is kept
}

// A file that is JSON but not an object names the file too (it printed "(top level): ..." alone).
TEST(Hostile, ANonObjectFileNamesTheFile) {
  EXPECT_EQ(geometry_problems("[]"), "g.json: (top level): expected an object {theta_deg, walls, contacts}, got []");
  EXPECT_EQ(spec_problems("42"), "s.json: (top level): expected an object, got 42");
}

TEST(Hostile, GeometryLimitsAreStatedAndEnforced) {
  nlohmann::json g = nlohmann::json::parse(a2_text());
  g["walls"][0]["points"][0][0] = 1e240;
  EXPECT_NE(geometry_problems(g.dump()).find("walls[0].points[0][0]: expected a coordinate within +-1e9"), std::string::npos);
  g = nlohmann::json::parse(a2_text());
  g["contacts"][0]["radius"] = 2e9;
  EXPECT_NE(geometry_problems(g.dump()).find("contacts[0].radius: expected a coordinate within +-1e9"), std::string::npos);
  g = nlohmann::json::parse(a2_text());
  nlohmann::json many = nlohmann::json::array();
  for (std::size_t k = 0; k <= kMaxContacts; ++k) many.push_back(g["contacts"][k % 4]);
  g["contacts"] = many;
  EXPECT_NE(geometry_problems(g.dump()).find("contacts: 65 contacts; expected at most 64"), std::string::npos);
  g = nlohmann::json::parse(a2_text());
  nlohmann::json pts = nlohmann::json::array();
  for (std::size_t k = 0; k <= kMaxWallPoints; ++k) pts.push_back({100.0 + static_cast<double>(k), k % 2 ? 100.0 : 101.0});
  g["walls"].push_back({{"points", pts}, {"closed", false}});
  EXPECT_NE(geometry_problems(g.dump()).find("points in all; expected at most 20000"), std::string::npos);
  // A contact's name: printable, at most 100 characters.
  g = nlohmann::json::parse(a2_text());
  g["contacts"][0]["name"] = std::string("a\0b", 3);
  EXPECT_NE(geometry_problems(g.dump()).find("contacts[0].name: expected a name of 1 to 100 characters, no control characters"),
            std::string::npos);
}

TEST(Hostile, SpecRangesAreCheckedBeforeAnyWork) {
  EXPECT_NE(spec_problems(with(default_spec(), "\"theta_deg\": 60", "\"theta_deg\": 90")).find("theta_deg: expected an angle from 1 to 89 degrees, got 90"),
            std::string::npos);
  EXPECT_NE(spec_problems(with(default_spec(), "\"theta_deg\": 60", "\"theta_deg\": 1e-9")).find("theta_deg"), std::string::npos);
  EXPECT_NE(spec_problems(with(default_spec(), "\"min\": 10", "\"min\": 1e-15")).find("channels.ch1.min: expected a length from 0.001 to 100000 [mm]"),
            std::string::npos);
  EXPECT_NE(spec_problems(with(default_spec(), "\"max\": 16", "\"max\": 1e9")).find("channels.ch1.max: expected a length from 0.001"),
            std::string::npos);
  for (const char* name : {"a\\u0000b", "<img src=x onerror=alert(1)>", ".hidden", ""})
    EXPECT_NE(spec_problems(with(default_spec(), "\"name\": \"default\"", std::string("\"name\": \"") + name + "\"")).find("name: expected a file name"),
              std::string::npos) << name;
  EXPECT_NE(spec_problems(with(default_spec(), "\"name\": \"default\"", "\"name\": \"" + std::string(101, 'x') + "\"")).find("name: expected"),
            std::string::npos);
  EXPECT_EQ(spec_problems(with(default_spec(), "\"name\": \"default\"", "\"name\": \"" + std::string(100, 'x') + "\"")), "");
  EXPECT_NE(spec_problems(with(default_spec(), "\"name\": \"twist\"", "\"name\": \"tw\\nist\"")).find("loads[1].name: expected a name"),
            std::string::npos);
}

TEST(Hostile, ATypeThatCannotBeBuiltIsReportedAndTheOthersKept) {
  // At theta = 89 deg no P1P1 variation 3 can be built: it needs ch1 cos(theta) > 2r, and
  // 16 mm cos(89 deg) = 0.28 mm is less than 2 x 0.5 mm, the spec's smallest radius. P2P2 can be
  // (issue 11: synthesis used to stop with exit 2 and throw the P2P2 result away).
  Spec s = parse_spec(default_spec(), "d.json");
  s.theta = 89.0 * 3.141592653589793 / 180.0;
  s.types = {"P1P1", "P2P2"};
  s.optimizer.max_evaluations = 10;
  const std::vector<SynthResult> all = synthesize_all(s);
  ASSERT_EQ(all.size(), 2u);
  const SynthResult& r = all[0];
  // The other type's result is there, built and assessed (whatever its verdict).
  EXPECT_EQ(all[1].type, "P2P2");
  EXPECT_FALSE(all[1].geometry.joint.contacts.empty());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, "error: cannot be built for this spec");
  ASSERT_FALSE(r.constraints.empty());
  EXPECT_NE(r.constraints[0].name.find("can be built: P1P1 variation 3"), std::string::npos) << r.constraints[0].name;
}

TEST(Hostile, SweepSizesAreBoundedWithoutOverflow) {
  EXPECT_THROW(parse_vary("radius=0.5:2.5:1000000000"), InputError);
  const SweepFactor f = parse_vary("radius=1:2:10000");
  EXPECT_EQ(sweep_point_count({f, f, f}, 1), kMaxSweepPoints + 1);  // 1e12 points: no wrap to a small number
  EXPECT_EQ(sweep_point_count({f}, 3), 30000);
}

TEST(Hostile, MarkupInNamesIsEscaped) {
  EXPECT_EQ(markup_escape("<img src=x onerror=\"a('1')\">&"), "&lt;img src=x onerror=&quot;a(&#39;1&#39;)&quot;&gt;&amp;");
  EXPECT_EQ(markdown_escape("a|b<c\nd"), "a\\|b&lt;c d");
  // "<=" cannot open HTML (CommonMark's tags start with a letter, '/', '!' or '?'): as written.
  EXPECT_EQ(markdown_escape("radius <= 2.5 mm"), "radius <= 2.5 mm");
  EXPECT_EQ(markdown_escape("<script>x</script>"), "&lt;script>x&lt;/script>");
  EXPECT_EQ(markdown_escape("<!-- a --> <?php"), "&lt;!-- a --> &lt;?php");
}

TEST(Hostile, CliRowsExitTwoWithNoSignalAndNothingWritten) {
  const fs::path d = scratch("cli");
  std::ofstream(d / "deep.json") << std::string(100000, '[') + std::string(100000, ']');
  std::ofstream(d / "big.json") << with(default_spec(), "\"theta_deg\": 60", "\"theta_deg\": 1e400");
  std::string out;
  for (const char* cmd : {"eval", "synth", "compare"}) {
    const std::string o = std::string(cmd) == "eval" ? " --profile " + (d / "o").string() : " -o " + (d / "o").string();
    EXPECT_EQ(run(std::string(cmd) + " " + (d / "deep.json").string() + o, &out), 2) << cmd << out;
    EXPECT_NE(out.find("nested more than 64"), std::string::npos) << out;
  }
  EXPECT_EQ(run("synth " + (d / "big.json").string() + " -o " + (d / "o").string(), &out), 2);
  EXPECT_NE(out.find("theta_deg: expected a finite number, got '1e400'"), std::string::npos) << out;
  nlohmann::json g = nlohmann::json::parse(a2_text());
  g["walls"][0]["points"][0][0] = 1e240;
  std::ofstream(d / "far.json") << g.dump();
  EXPECT_EQ(run("export " + (d / "far.json").string() + " --dxf " + (d / "far.dxf").string(), &out), 2) << out;
  // An existing directory where a file goes: named, before any work.
  std::ofstream(d / "a2.json") << a2_text();
  EXPECT_EQ(run("eval " + (d / "a2.json").string() + " --profile " + d.string(), &out), 2);
  EXPECT_NE(out.find("--profile: " + d.string() + " is a directory; expected a file to write"), std::string::npos) << out;
  EXPECT_EQ(run("sweep " + (d / "big.json").string() + " --vary radius=1:2:2 -o " + (d / "s").string(), &out), 2);
  const std::string spec = (fs::path(VJ_SPECS) / "default.json").string();
  EXPECT_EQ(run("sweep " + spec + " --vary radius=1:2:2 --types P2P2,P2P2 -o " + (d / "s").string(), &out), 2);
  EXPECT_NE(out.find("--types: expected each type once"), std::string::npos) << out;
  // Nothing was written by any of these.
  for (const char* name : {"o", "far.dxf", "s"}) EXPECT_FALSE(fs::exists(d / name)) << name;
  // Markup in a contact name is escaped in the drawing (the SVG stays well-formed XML).
  g = nlohmann::json::parse(a2_text());
  g["contacts"][0]["name"] = "<img src=x onerror=alert(1)>";
  std::ofstream(d / "markup.json") << g.dump();
  ASSERT_EQ(run("draw " + (d / "markup.json").string() + " -o " + (d / "m.svg").string(), &out), 0) << out;
  const std::string svg = read(d / "m.svg");
  EXPECT_EQ(svg.find("<img"), std::string::npos);
  EXPECT_NE(svg.find("&lt;img src=x onerror=alert(1)&gt;"), std::string::npos);
}

TEST(Interrupted, AnOutputSetIsMarkedCompleteLastAndCleansUpAfterAKilledRun) {
  const fs::path d = scratch("set");
  // What a SIGKILLed run leaves: temporaries of a process that is gone, and its old manifest.
  const pid_t gone = ::fork();
  ASSERT_GE(gone, 0);
  if (gone == 0) std::_Exit(0);
  ASSERT_EQ(::waitpid(gone, nullptr, 0), gone);
  auto ours = [&](const std::string& name) {  // temporary_name()'s pattern, of the process gone
    const std::string t = fs::path(temporary_name(name)).filename().string();
    const std::string mark = ".vjsynth-tmp." + std::to_string(::getpid()) + ".";
    return t.substr(0, t.find(mark)) + ".vjsynth-tmp." + std::to_string(gone) + "." + t.substr(t.find(mark) + mark.size());
  };
  const std::string old_tmp = ours("old.json"), sub_tmp = ours("summary.json");
  std::ofstream(d / old_tmp) << "";
  fs::create_directories(d / "P2P2");
  std::ofstream(d / "P2P2" / sub_tmp) << "{";
  std::ofstream(d / "manifest.json") << R"({"complete": true})";
  std::ofstream(d / "keep.tmp.notapid") << "x";  // not ours: kept
  {
    OutputSet out(d.string());
    EXPECT_FALSE(fs::exists(d / "manifest.json"));  // incomplete from here until finish()
    EXPECT_FALSE(fs::exists(d / old_tmp));
    EXPECT_TRUE(fs::exists(d / "P2P2" / sub_tmp));  // a directory is cleaned when the set first writes into it
    EXPECT_TRUE(fs::exists(d / "keep.tmp.notapid"));
    out.write("a.txt", "a");
    out.write("P2P2/b.txt", "b");
    EXPECT_FALSE(fs::exists(d / "P2P2" / sub_tmp));
    EXPECT_FALSE(fs::exists(d / "manifest.json"));
    out.finish("test");
  }
  const nlohmann::json m = nlohmann::json::parse(read(d / "manifest.json"));
  EXPECT_EQ(m["complete"], true);
  EXPECT_EQ(m["files"], (nlohmann::json{"a.txt", "P2P2/b.txt"}));
}

TEST(Interrupted, ASignalRemovesTheTemporariesInFlight) {
  const fs::path d = scratch("signal");
  const std::string tmp = temporary_name((d / "x.json").string());
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    install_signal_cleanup();
    std::ofstream(tmp) << "half";
    register_temporary(tmp);
    ::raise(SIGTERM);
    std::_Exit(0);  // not reached: the handler re-raises with the default action
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  EXPECT_FALSE(fs::exists(tmp));
}

TEST(Interrupted, CompareWritesItsManifestLast) {
  const fs::path d = scratch("compare");
  std::string spec = default_spec();
  spec = with(spec, "\"types\": [\"P1P1\", \"P1P2\", \"P2P2\"]", "\"types\": [\"P2P2\"]");
  spec = with(spec, "\"max_evaluations\": 240", "\"max_evaluations\": 10");
  std::ofstream(d / "s.json") << spec;
  std::string out;
  ASSERT_EQ(run("compare " + (d / "s.json").string() + " -o " + (d / "o").string(), &out), 0) << out;
  const nlohmann::json m = nlohmann::json::parse(read(d / "o" / "manifest.json"));
  EXPECT_EQ(m["complete"], true);
  for (const auto& f : m["files"]) EXPECT_TRUE(fs::exists(d / "o" / f.get<std::string>())) << f;
  // Every file of the set is listed, and the manifest is the newest file.
  std::size_t n = 0;
  const auto newest = fs::last_write_time(d / "o" / "manifest.json");
  for (const auto& e : fs::recursive_directory_iterator(d / "o"))
    if (e.is_regular_file() && e.path().filename() != "manifest.json") {
      ++n;
      EXPECT_LE(fs::last_write_time(e.path()), newest) << e.path();
    }
  EXPECT_EQ(n, m["files"].size());
}

// A typo is never silently ignored, comments ('_' keys) are; the optimizer block is optional and
// the defaults a spec took are listed (issue 13, item 11); `vjsynth init` writes a spec that reads.
TEST(SpecDefaults, UnknownFieldsCommentsDefaultsAndInit) {
  EXPECT_NE(spec_problems(with(default_spec(), "\"max_size\": 60", "\"max_size\": 60, \"max_sise\": 60"))
                .find("max_sise: unknown field; expected one of name, units, theta_deg"),
            std::string::npos);
  EXPECT_NE(spec_problems(with(default_spec(), "\"seed\": 7", "\"seed\": 7, \"sed\": 1")).find("optimizer.sed: unknown field"),
            std::string::npos);
  EXPECT_EQ(spec_problems(with(default_spec(), "\"max_size\": 60", "\"max_size\": 60, \"_max_size\": \"a comment\"")), "");
  nlohmann::json g = nlohmann::json::parse(a2_text());
  g["contacts"][0]["raduis"] = 1;
  EXPECT_NE(geometry_problems(g.dump()).find("contacts[0].raduis: unknown field"), std::string::npos);
  // No optimizer block: every field takes its default, and the spec says which.
  nlohmann::json s = nlohmann::json::parse(default_spec());
  s.erase("optimizer");
  const Spec sp = parse_spec(s.dump(), "s.json");
  EXPECT_EQ(sp.optimizer.algorithm, "auto");
  EXPECT_EQ(sp.optimizer.max_evaluations, OptimizerSettings{}.max_evaluations);
  EXPECT_EQ(sp.defaults_used.size(), 4u);
  EXPECT_EQ(parse_spec(default_spec(), "d.json").defaults_used.size(), 0u);
  // init's spec reads, with its comments, and takes the optimizer's defaults.
  const fs::path d = scratch("init");
  ASSERT_EQ(run("init -o " + (d / "s.json").string()), 0);
  const Spec init = parse_spec(read(d / "s.json"), "s.json");
  EXPECT_EQ(init.types, (std::vector<std::string>{"P1P1", "P1P2", "P2P2"}));
  EXPECT_EQ(init.defaults_used.size(), 4u);
}

// A wall's "bulges" (its arcs): one per edge, each in [-1, 1], against circles only; read back as
// written. A wrong one names its path, exit 2, before any work.
TEST(Hostile, AWallsBulgesAreCheckedByPath) {
  GeometryFile g = make_p2p2(a2_params());
  Wall& w = g.joint.walls[0];
  w.bulges.assign(w.edge_count(), 0.0);
  w.bulges[1] = 0.25;
  const std::string text = geometry_to_json(g).dump();
  const GeometryFile back = parse_geometry(text, "g.json");
  EXPECT_EQ(back.joint.walls[0].bulges, w.bulges);
  EXPECT_FALSE(back.joint.walls[1].has_arcs());  // absent: straight
  auto replaced = [&](const std::string& from, const std::string& to) { return with(text, from, to); };
  EXPECT_NE(geometry_problems(replaced("0.25", "1.5")).find("g.json: walls[0].bulges[1]: expected a bulge in [-1, 1]"), std::string::npos)
      << geometry_problems(replaced("0.25", "1.5"));
  EXPECT_NE(geometry_problems(replaced("0.25", "\"x\"")).find("g.json: walls[0].bulges[1]"), std::string::npos);
  EXPECT_NE(geometry_problems(replaced("0.25,", "")).find("g.json: walls[0].bulges: expected a list of " + std::to_string(w.edge_count()) + " numbers"),
            std::string::npos)
      << geometry_problems(replaced("0.25,", ""));
  // A rounded polygon against arcs: refused, naming the contact.
  GeometryFile s = g;
  s.joint.contacts[0].shape = RoundedPolygon{{{-0.05, -0.05}, {0.05, -0.05}, {0.05, 0.05}, {-0.05, 0.05}}, 0.02};
  EXPECT_NE(geometry_problems(geometry_to_json(s).dump()).find("g.json: contacts[0].shape: a rounded polygon against walls with arcs"),
            std::string::npos)
      << geometry_problems(geometry_to_json(s).dump());
}
