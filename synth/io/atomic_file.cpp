#include "synth/io/atomic_file.hpp"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include "synth/io/input_error.hpp"

namespace vj {

namespace {
// In-flight temporaries, for the signal handler: fixed slots (no allocation in the handler; unlink
// is async-signal-safe).
constexpr int kSlots = 16;
constexpr std::size_t kPathMax = 4096;
char g_paths[kSlots][kPathMax];
volatile std::sig_atomic_t g_used[kSlots];
std::mutex g_lock;

extern "C" void remove_temporaries_and_die(int sig) {
  for (int k = 0; k < kSlots; ++k)
    if (g_used[k]) ::unlink(g_paths[k]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}
}  // namespace

std::string temporary_name(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

void install_signal_cleanup() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, remove_temporaries_and_die);
}

void register_temporary(const std::string& tmp) {
  std::lock_guard<std::mutex> g(g_lock);
  if (tmp.size() >= kPathMax) return;  // too long to list: the next run's clean-up removes it
  for (int k = 0; k < kSlots; ++k)
    if (!g_used[k]) {
      std::memcpy(g_paths[k], tmp.c_str(), tmp.size() + 1);
      g_used[k] = 1;
      return;
    }
}

void unregister_temporary(const std::string& tmp) {
  std::lock_guard<std::mutex> g(g_lock);
  for (int k = 0; k < kSlots; ++k)
    if (g_used[k] && tmp == g_paths[k]) {
      g_used[k] = 0;
      return;
    }
}

void write_file_atomic(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec) throw std::runtime_error("cannot create directory " + target.parent_path().string() + ": " + ec.message());
  const fs::path tmp = temporary_name(target.string());
  register_temporary(tmp.string());
  struct Unlist {
    std::string p;
    ~Unlist() { unregister_temporary(p); }
  } unlist{tmp.string()};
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
