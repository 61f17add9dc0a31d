// The files one run writes into an output directory, marked complete by `manifest.json`, written
// last (README, "Interrupted runs"). Opening a set removes the old manifest first, so a directory
// whose run was interrupted has no manifest (or one from no run at all): files without a manifest
// beside them are not a complete set. Opening also removes temporaries that interrupted runs left
// ("*.tmp.<pid>" of processes no longer running).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vj {

class OutputSet {
 public:
  // Prepares `dir` (created when missing): the old manifest and stale temporaries removed.
  explicit OutputSet(std::string dir);
  const std::string& dir() const { return dir_; }
  // Writes dir/relative atomically and lists it.
  void write(const std::string& relative, const std::string& content);
  // Lists a file written by other means (the DXF writer), which must exist.
  void record(const std::string& relative);
  // Writes manifest.json last: {"complete": true, "command", "files": [paths, in writing order]}.
  void finish(const std::string& command);

 private:
  std::string dir_;
  std::vector<std::string> files_;
};

// Removes, under `dir` (recursively), every "*.tmp.<pid>" whose process is not running or is this
// one; returns how many.
int remove_stale_temporaries(const std::string& dir);

}  // namespace vj
