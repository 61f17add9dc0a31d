#include "synth/io/atomic_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include "synth/io/input_error.hpp"

namespace vj {

void write_file_atomic(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec) throw std::runtime_error("cannot create directory " + target.parent_path().string() + ": " + ec.message());
  const fs::path tmp = target.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << content;
    out.flush();
    if (!out) {
      fs::remove(tmp, ec);
      throw std::runtime_error("failed writing " + tmp.string());
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    const std::string why = ec.message();  // before remove() reuses ec
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot rename into " + path + ": " + why);
  }
}

namespace {
// The nearest existing ancestor of p must be a directory.
void check_parents(const std::filesystem::path& p, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (fs::path a = p.parent_path(); !a.empty(); a = a.parent_path()) {
    if (fs::exists(a, ec)) {
      if (!fs::is_directory(a, ec))
        throw InputError({option + ": " + p.string() + ": " + a.string() + " is a file; expected a directory there"});
      return;
    }
    if (a == a.parent_path()) return;
  }
}
}  // namespace

void check_output_file(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  if (path.empty() || path == "-") return;  // standard output
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw InputError({option + ": " + path + " is a directory; expected a file to write"});
  check_parents(fs::path(path), option);
}

void check_output_dir(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec))
    throw InputError({option + ": " + path + " is a file; expected a directory to write into"});
  check_parents(fs::path(path), option);
}

void write_output(const std::string& path, const std::string& content) {
  if (path.empty() || path == "-") std::fwrite(content.data(), 1, content.size(), stdout);
  else write_file_atomic(path, content);
}

}  // namespace vj
