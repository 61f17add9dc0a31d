#include "synth/io/output_set.hpp"

#include <cerrno>
#include <filesystem>
#include <stdexcept>

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace vj {

namespace fs = std::filesystem;

int remove_stale_temporaries(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return 0;
  std::vector<fs::path> stale;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    long pid = 0;
    if (!parse_temporary_name(it->path().filename().string(), pid)) continue;
    struct stat st {};
    if (::lstat(it->path().c_str(), &st) != 0 || !S_ISREG(st.st_mode) || st.st_uid != ::geteuid()) continue;
    const bool running = pid != ::getpid() && pid > 0 && pid <= 0x7fffffffL &&
                         (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
    if (!running) stale.push_back(it->path());
  }
  int removed = 0;
  for (const fs::path& p : stale) removed += ::unlink(p.c_str()) == 0 ? 1 : 0;
  return removed;
}

void check_output_set(const std::string& dir, const std::vector<std::string>& relative, const std::string& option,
                      WritePolicy policy) {
  check_output_dir(dir, option);
  check_output_file((fs::path(dir) / "manifest.json").string(), option, policy);
  for (const std::string& r : relative) check_output_file((fs::path(dir) / r).string(), option, policy);
}

OutputSet::OutputSet(std::string dir, WritePolicy policy) : dir_(std::move(dir)), policy_(policy) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cannot create directory " + dir_ + ": " + ec.message());
  const fs::path manifest = fs::path(dir_) / "manifest.json";
  if (path_kind(manifest.string()) == PathKind::regular) ::unlink(manifest.c_str());  // incomplete until finish()
  clean(".");
}

void OutputSet::clean(const std::string& subdir) {
  if (!cleaned_.insert(subdir).second) return;
  remove_stale_temporaries((fs::path(dir_) / subdir).string());
}

void OutputSet::write(const std::string& relative, const std::string& content) {
  const fs::path at = fs::path(dir_) / relative;
  write_file_atomic(at.string(), content, policy_);
  clean(fs::path(relative).has_parent_path() ? fs::path(relative).parent_path().string() : ".");
  files_.push_back(relative);
}

void OutputSet::finish(const std::string& command) {
  const nlohmann::json m = {{"complete", true}, {"command", command}, {"files", files_}};
  write_file_atomic((fs::path(dir_) / "manifest.json").string(), m.dump(2) + "\n", policy_);
}

}  // namespace vj
