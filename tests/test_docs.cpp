// Documentation that cannot drift (issue 13): the examples the docs print are run and compared.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {
std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
// The lines of `text` without their last whitespace-separated field (a timing) and trailing space.
std::vector<std::string> without_last_field(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto end = line.find_last_not_of(' ');
    if (end == std::string::npos) continue;
    line.resize(end + 1);
    const auto sp = line.find_last_of(' ');
    out.push_back(line.substr(0, sp == std::string::npos ? 0 : sp));
  }
  return out;
}
}  // namespace

TEST(Docs, SynthTableInSpecsReadme) {
  const fs::path specs(VJ_SPECS);
  const std::string doc = read(specs / "README.md");
  const std::string intro = "`build/vjsynth synth specs/default.json -q` prints";
  const auto at = doc.find(intro);
  ASSERT_NE(at, std::string::npos);
  const auto b = doc.find("```\n", at) + 4, e = doc.find("```", b);
  const std::string block = doc.substr(b, e - b);
  const fs::path dir = fs::temp_directory_path() / ("vj_docs_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string out = (dir / "table.txt").string();
  const int status = std::system((std::string(VJ_BINARY) + " synth " + (specs / "default.json").string() + " -q -o " +
                                  (dir / "o").string() + " > " + out + " 2>/dev/null").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);  // P1P1 and P1P2 have no valid design, as the doc says
  std::string printed = read(out);
  printed = printed.substr(0, printed.find("wrote "));  // the table only
  EXPECT_EQ(without_last_field(printed), without_last_field(block)) << "printed:\n" << printed << "documented:\n" << block;
  fs::remove_all(dir);
}
