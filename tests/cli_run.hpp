// Running the vjsynth command from a test as a user would, and a fresh scratch folder (the tests
// of bad input and of the user's files share them).
#pragma once
#include <cstdlib>
#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "text_file.hpp"

namespace vj::test {

// `vjsynth ARGS` with no standard input; its exit status, or -1 when a signal killed it; both
// output streams in *out. `tag` names the capture file.
inline int run_vjsynth(const std::string& args, std::string* out, const std::string& tag) {
  static int calls = 0;
  const std::string capture = (std::filesystem::temp_directory_path() /
                               (tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(++calls) + ".txt"))
                                  .string();
  const int status = std::system((std::string(VJ_BINARY) + " " + args + " >" + capture + " 2>&1 </dev/null").c_str());
  if (out) *out = read_text(capture);
  std::filesystem::remove(capture);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// An empty folder of its own for one test.
inline std::filesystem::path scratch_dir(const std::string& tag, const std::string& name) {
  std::filesystem::path d = std::filesystem::temp_directory_path() / (tag + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace vj::test
