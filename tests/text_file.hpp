// The whole of a text file, for tests that compare what a command wrote ("" when it is missing).
#pragma once
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace vj::test {
inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace vj::test
