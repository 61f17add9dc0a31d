#include "synth/io/output_set.hpp"

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <signal.h>
#include <unistd.h>

#include "synth/io/atomic_file.hpp"

namespace vj {

namespace fs = std::filesystem;

int remove_stale_temporaries(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return 0;
  int removed = 0;
  std::vector<fs::path> stale;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const std::string name = it->path().filename().string();
    const auto at = name.rfind(".tmp.");
    if (at == std::string::npos) continue;
    const std::string digits = name.substr(at + 5);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
    const long pid = std::strtol(digits.c_str(), nullptr, 10);
    const bool running = pid != ::getpid() && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
    if (!running) stale.push_back(it->path());
  }
  for (const fs::path& p : stale) removed += fs::remove(p, ec) ? 1 : 0;
  return removed;
}

OutputSet::OutputSet(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cannot create directory " + dir_ + ": " + ec.message());
  fs::remove(fs::path(dir_) / "manifest.json", ec);  // the set is incomplete until finish()
  remove_stale_temporaries(dir_);
}

void OutputSet::write(const std::string& relative, const std::string& content) {
  write_file_atomic((fs::path(dir_) / relative).string(), content);
  files_.push_back(relative);
}

void OutputSet::record(const std::string& relative) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::path(dir_) / relative, ec)) throw std::logic_error("OutputSet::record: no file " + relative);
  files_.push_back(relative);
}

void OutputSet::finish(const std::string& command) {
  const nlohmann::json m = {{"complete", true}, {"command", command}, {"files", files_}};
  write_file_atomic((fs::path(dir_) / "manifest.json").string(), m.dump(2) + "\n");
}

}  // namespace vj
