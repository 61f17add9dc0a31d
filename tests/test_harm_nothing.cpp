// Harm nothing (issue 21, item 1): vjsynth writes only regular files; a device, a FIFO or a
// symbolic link at an output path is refused with exit 2 and left as it was, unless --force says
// to write through it (never replacing it); `init` keeps an existing spec; the clean-up of killed
// runs removes only vjsynth's own temporaries, only where it writes. CI runs these as root, as
// the README's set-up does, which is when replacing a device node would do real harm.
#include <gtest/gtest.h>

#include "cli_run.hpp"
#include "text_file.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include "synth/io/atomic_file.hpp"
#include "synth/io/output_set.hpp"

namespace fs = std::filesystem;
using namespace vj;

namespace {

int run(const std::string& args, std::string* out = nullptr) { return vj::test::run_vjsynth(args, out, "vj_harm"); }
fs::path scratch(const std::string& name) { return vj::test::scratch_dir("vj_harm", name); }

// A copy of /dev/null's node (character device 1, 3): writing into it is harmless, replacing it
// is what the issue measured.
bool make_null_node(const fs::path& p) { return ::mknod(p.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0; }

bool is_char_device(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

// Every command that writes a file, with `%s` where its output path goes.
std::vector<std::string> writers(const fs::path& d) {
  const std::string g = (d / "a2.json").string();
  return {"init -o %s", "geometry P2P2 -o %s", "eval " + g + " --no-reachable --profile %s", "export " + g + " --dxf %s",
          "draw " + g + " -o %s"};
}

std::string at(std::string cmd, const fs::path& p) { return cmd.replace(cmd.find("%s"), 2, p.string()); }

}  // namespace

TEST(HarmNothing, ADeviceAFifoAndALinkAtAnOutputPathAreRefusedAndLeftAsTheyWere) {
  const fs::path d = scratch("special");
  ASSERT_EQ(run("geometry P2P2 -o " + (d / "a2.json").string()), 0);
  const bool root = ::geteuid() == 0;
  if (root) ASSERT_TRUE(make_null_node(d / "null"));
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0644), 0);
  { std::ofstream(d / "mine.txt") << "the user's own words\n"; }
  fs::create_symlink("mine.txt", d / "link");
  for (const std::string& w : writers(d)) {
    std::string out;
    if (root) {
      EXPECT_EQ(run(at(w, d / "null"), &out), 2) << w << "\n" << out;
      EXPECT_NE(out.find("is a character device; expected a regular file or a new name"), std::string::npos) << w << "\n" << out;
      EXPECT_TRUE(is_char_device(d / "null")) << w;
    }
    EXPECT_EQ(run(at(w, d / "fifo"), &out), 2) << w << "\n" << out;
    EXPECT_NE(out.find(" is a FIFO; expected a regular file"), std::string::npos) << w << "\n" << out;
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(d / "fifo"))) << w;
    EXPECT_EQ(run(at(w, d / "link"), &out), 2) << w << "\n" << out;
    EXPECT_NE(out.find(" is a symbolic link; expected a regular file"), std::string::npos) << w << "\n" << out;
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "link"))) << w;
    EXPECT_EQ(vj::test::read_text(d / "mine.txt"), "the user's own words\n") << w;
  }
  // Nothing else appeared beside them: no temporary, no file.
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(d)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names.size(), root ? 5u : 4u) << ::testing::PrintToString(names);
}

TEST(HarmNothing, ForceWritesThroughALinkAndIntoADeviceWithoutReplacingEither) {
  const fs::path d = scratch("force");
  ASSERT_EQ(run("geometry P2P2 -o " + (d / "a2.json").string()), 0);
  const bool root = ::geteuid() == 0;
  if (root) ASSERT_TRUE(make_null_node(d / "null"));
  for (const std::string& w : writers(d)) {
    { std::ofstream(d / "target.out") << "old\n"; }
    fs::remove(d / "link");
    fs::create_symlink("target.out", d / "link");
    std::string out;
    EXPECT_EQ(run(at(w, d / "link") + " --force", &out), 0) << w << "\n" << out;
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "link"))) << w;
    EXPECT_GT(fs::file_size(d / "target.out"), 4u) << w;  // the link's target got the output
    if (root) {
      EXPECT_EQ(run(at(w, d / "null") + " --force", &out), 0) << w << "\n" << out;
      EXPECT_TRUE(is_char_device(d / "null")) << w;
    }
  }
}

TEST(HarmNothing, InitKeepsAnExistingSpecUnlessForced) {
  const fs::path d = scratch("init");
  { std::ofstream(d / "my.json") << "{\"mine\": true}\n"; }
  std::string out;
  EXPECT_EQ(run("init -o " + (d / "my.json").string(), &out), 2);
  EXPECT_NE(out.find("my.json exists; expected a new file name (--force replaces it)"), std::string::npos) << out;
  EXPECT_EQ(vj::test::read_text(d / "my.json"), "{\"mine\": true}\n");
  ::chmod((d / "my.json").c_str(), 0600);
  EXPECT_EQ(run("init -o " + (d / "my.json").string() + " --force", &out), 0) << out;
  EXPECT_NE(vj::test::read_text(d / "my.json").find("\"theta_deg\""), std::string::npos);
  EXPECT_EQ(fs::status(d / "my.json").permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
}

TEST(HarmNothing, SynthRefusesALinkAmongItsOutputsBeforeAnyWork) {
  const fs::path d = scratch("synth");
  fs::create_directories(d / "o" / "P2P2");
  { std::ofstream(d / "mine.txt") << "mine\n"; }
  fs::create_symlink(d / "mine.txt", d / "o" / "P2P2" / "summary.json");
  std::string spec = vj::test::read_text(fs::path(VJ_SPECS) / "default.json");
  spec.replace(spec.find("\"types\": [\"P1P1\", \"P1P2\", \"P2P2\"]"), 33, "\"types\": [\"P2P2\"]");
  { std::ofstream(d / "s.json") << spec; }
  for (const char* cmd : {"synth", "compare"}) {
    std::string out;
    EXPECT_EQ(run(std::string(cmd) + " " + (d / "s.json").string() + " -q -o " + (d / "o").string(), &out), 2) << out;
    EXPECT_NE(out.find("summary.json is a symbolic link"), std::string::npos) << out;
    EXPECT_EQ(out.find("P2P2 "), std::string::npos) << "no synthesis table: refused before the work\n" << out;
    EXPECT_EQ(vj::test::read_text(d / "mine.txt"), "mine\n");
    EXPECT_FALSE(fs::exists(d / "o" / "P2P2" / "geometry.json"));
  }
}

TEST(HarmNothing, TheCleanUpRemovesOnlyItsOwnTemporariesAndOnlyWhereItWrites) {
  const fs::path d = scratch("cleanup");
  const fs::path o = d / "o";
  // Names a user picks, which main's clean-up deleted (issue 21).
  for (const fs::path& p : {o / "notes" / "backup.tmp.2024", o / "notes" / "deep" / "run.tmp.123456789", o / "draft.json.tmp.77",
                            o / "P2P2" / "geometry.json.tmp.1"}) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "user data\n";
  }
  // vjsynth's own temporaries of a run that was killed: the process is gone.
  const pid_t gone = ::fork();
  ASSERT_GE(gone, 0);
  if (gone == 0) std::_Exit(0);
  ASSERT_EQ(::waitpid(gone, nullptr, 0), gone);
  const std::string stale = ".summary.json.vjsynth-tmp." + std::to_string(gone) + ".0123abcd";
  std::ofstream(o / "P2P2" / stale) << "{";
  std::ofstream(o / "notes" / stale) << "{";  // not where a set writes: kept
  fs::create_symlink(d / "elsewhere", o / ("." + stale.substr(1, 12) + ".vjsynth-tmp." + std::to_string(gone) + ".89abcdef"));
  std::string spec = vj::test::read_text(fs::path(VJ_SPECS) / "default.json");
  spec.replace(spec.find("\"types\": [\"P1P1\", \"P1P2\", \"P2P2\"]"), 33, "\"types\": [\"P2P2\"]");
  spec.replace(spec.find("\"max_evaluations\": 240"), 22, "\"max_evaluations\": 10");
  { std::ofstream(d / "s.json") << spec; }
  std::string out;
  ASSERT_EQ(run("synth " + (d / "s.json").string() + " -q -o " + o.string(), &out), 0) << out;
  for (const fs::path& p : {o / "notes" / "backup.tmp.2024", o / "notes" / "deep" / "run.tmp.123456789", o / "draft.json.tmp.77",
                            o / "P2P2" / "geometry.json.tmp.1", o / "notes" / fs::path(stale)})
    EXPECT_TRUE(fs::exists(p)) << p << " was deleted";
  EXPECT_FALSE(fs::exists(o / "P2P2" / stale)) << "the killed run's temporary is still there";
  std::size_t links = 0;
  for (const auto& e : fs::directory_iterator(o)) links += fs::is_symlink(e.symlink_status());
  EXPECT_EQ(links, 1u) << "a link of the temporaries' pattern is not a file vjsynth made";
}

TEST(HarmNothing, TemporaryNamesAreOfOnePatternNoUserPicks) {
  long pid = 0;
  const std::string t = fs::path(temporary_name("/x/geometry.json")).filename().string();
  EXPECT_TRUE(parse_temporary_name(t, pid)) << t;
  EXPECT_EQ(pid, static_cast<long>(::getpid()));
  EXPECT_EQ(t.rfind(".geometry.json.vjsynth-tmp.", 0), 0u) << t;
  for (const char* user : {"backup.tmp.2024", "run.tmp.123456789", "geometry.json.tmp.12", ".x.vjsynth-tmp.12.0123abc",
                           ".x.vjsynth-tmp.12.0123abcg", ".x.vjsynth-tmp..0123abcd", "x.vjsynth-tmp.12.0123abcd",
                           ".x.vjsynth-tmp.12345678901.0123abcd"})
    EXPECT_FALSE(parse_temporary_name(user, pid)) << user;
}

// Issue 21, item 5: the command work limit stops any command, in any thread, with exit 1 and
// nothing written; the limit can be lowered (for this test) but never raised.
TEST(HarmNothing, TheWorkLimitStopsACommandAndNothingIsWritten) {
  const fs::path d = scratch("work");
  ASSERT_EQ(run("geometry P2P2 -o " + (d / "a2.json").string()), 0);
  std::string spec = vj::test::read_text(fs::path(VJ_SPECS) / "default.json");
  { std::ofstream(d / "s.json") << spec; }
  const std::string low = "VJSYNTH_WORK_LIMIT=20000 ";
  struct Case { std::string args; fs::path output; };
  const std::vector<Case> cases = {
      {"eval " + (d / "a2.json").string() + " --profile " + (d / "p.csv").string(), d / "p.csv"},
      {"synth " + (d / "s.json").string() + " -q -o " + (d / "o").string(), d / "o"},
      {"compare " + (d / "s.json").string() + " -q -o " + (d / "c").string(), d / "c"},
      {"sweep " + (d / "s.json").string() + " --vary radius=0.5:2.5:40 -j 4 -q -o " + (d / "w").string(), d / "w"}};
  for (const Case& c : cases) {
    std::string out;
    const int status = std::system((low + VJ_BINARY + " " + c.args + " >" + (d / "log.txt").string() + " 2>&1").c_str());
    out = vj::test::read_text(d / "log.txt");
    ASSERT_TRUE(WIFEXITED(status)) << c.args << ": killed by a signal\n" << out;
    EXPECT_EQ(WEXITSTATUS(status), 1) << c.args << "\n" << out;
    EXPECT_NE(out.find("error: the command reached vjsynth's work limit of 20000 contact-edge tests"), std::string::npos)
        << c.args << "\n" << out;
    EXPECT_FALSE(fs::exists(c.output) && !fs::is_directory(c.output)) << c.args;
    if (fs::is_directory(c.output)) EXPECT_FALSE(fs::exists(c.output / "manifest.json")) << c.args;
  }
  // The tolerance study's threads (sensitivities, the two worst-case searches, Monte-Carlo) at
  // limits that stop it in each phase: an error, never std::terminate (which 2e6 and 2e7 met).
  { std::ofstream(d / "a2.tolerances.json") << R"({"tolerances": {"bands": {"position": 0.002, "radius": 0.001, "offset": 0.002, "angle_deg": 0.05}, "samples": 200}})"; }
  int stopped = 0;
  for (const char* limit : {"200000", "2000000", "20000000", "200000000"}) {
    const fs::path o = d / ("t" + std::string(limit));
    const int status = std::system(("VJSYNTH_WORK_LIMIT=" + std::string(limit) + " " + VJ_BINARY + " tolerance " + (d / "a2.json").string() +
                                    " -j 2 -o " + o.string() + " >" + (d / "log.txt").string() + " 2>&1").c_str());
    const std::string out = vj::test::read_text(d / "log.txt");
    ASSERT_TRUE(WIFEXITED(status)) << limit << ": killed by a signal\n" << out;
    const int code = WEXITSTATUS(status);
    EXPECT_TRUE(code == 0 || code == 1) << limit << "\n" << out;
    if (code == 1) {
      ++stopped;
      EXPECT_NE(out.find("error: the command reached vjsynth's work limit of"), std::string::npos) << limit << "\n" << out;
      EXPECT_FALSE(fs::exists(o / "tolerance.json")) << limit;
    }
  }
  EXPECT_GE(stopped, 2) << "the limits are meant to stop the study in more than one phase";
  // The same commands under the built-in limit finish (the eval, the quickest of them).
  EXPECT_EQ(run("eval " + (d / "a2.json").string() + " --profile " + (d / "p.csv").string()), 0);
  std::string out;
  EXPECT_EQ(std::system(("VJSYNTH_WORK_LIMIT=1e15 " + std::string(VJ_BINARY) + " eval " + (d / "a2.json").string() + " >/dev/null 2>" +
                         (d / "log.txt").string()).c_str()) >> 8, 2);
  EXPECT_NE(vj::test::read_text(d / "log.txt").find("VJSYNTH_WORK_LIMIT: expected a whole number from 1 to"), std::string::npos);
}

// Issue 21, item 3: a thread the system cannot start (here: address space for its stack refused,
// ulimit -v) is an error with exit 1 and a message, never std::terminate's abort.
TEST(HarmNothing, AThreadThatCannotStartIsAnErrorNotAnAbort) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "AddressSanitizer's shadow memory needs more address space than this test leaves the command";
#endif
  const fs::path d = scratch("threads");
  const std::string spec = (fs::path(VJ_SPECS) / "default.json").string();
  std::string out;
  EXPECT_EQ(run("sweep " + spec + " --vary radius=0.5:1:2 --types P2P2 -j 100000 -q -o " + (d / "a").string(), &out), 2) << out;
  EXPECT_NE(out.find("--threads: expected 1 to 64, got 100000"), std::string::npos) << out;
  const std::string cmd = "ulimit -v 300000; " + std::string(VJ_BINARY) + " sweep " + spec +
                          " --vary radius=0.5:2.5:64 --types P2P2 -j 64 -q -o " + (d / "b").string() + " >" + (d / "log").string() + " 2>&1";
  const int status = std::system(("bash -c '" + cmd + "'").c_str());
  out = vj::test::read_text(d / "log");
  ASSERT_TRUE(WIFEXITED(status)) << out;
  const int code = WEXITSTATUS(status);
  EXPECT_EQ(code, 1) << "64 threads of 8 MiB stacks do not fit in 300 MB of address space\n" << out;
  // Which runs out first, a thread's stack or a started thread's memory (glibc reserves an arena
  // per thread), depends on timing: either is an error that says so (the CI machine saw the second,
  // as std::terminate, before run_on_threads).
  EXPECT_TRUE(out.find("error: cannot start sweep thread") != std::string::npos ||
              out.find("error: out of memory (std::bad_alloc)") != std::string::npos)
      << out;
  EXPECT_EQ(out.find("terminate called"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "b" / "sweep.csv"));
}
