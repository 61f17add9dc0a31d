// The files one run writes into an output directory, marked complete by `manifest.json`, written
// last (README, "Interrupted runs"). Opening a set removes the old manifest first, so a directory
// whose run was interrupted has no manifest (or one from no run at all): files without a manifest
// beside them are not a complete set. Each directory the set writes into is cleaned, once, of the
// temporaries that killed runs of vjsynth left there: names of temporary_name()'s pattern only,
// regular files owned by this user, of processes no longer running, directly in that directory
// (never below it, never a file a user named).
#pragma once
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "synth/io/atomic_file.hpp"

namespace vj {

class OutputSet {
 public:
  // Prepares `dir` (created when missing): the old manifest and its stale temporaries removed.
  explicit OutputSet(std::string dir, WritePolicy policy = {});
  const std::string& dir() const { return dir_; }
  // Writes dir/relative atomically and lists it.
  void write(const std::string& relative, const std::string& content);
  // Writes manifest.json last: {"complete": true, "command", "files": [paths, in writing order]}.
  void finish(const std::string& command);

 private:
  void clean(const std::string& subdir);
  std::string dir_;
  WritePolicy policy_;
  std::vector<std::string> files_;
  std::set<std::string> cleaned_;
};

// Checks, before any work, every file a set will write under `dir` (paths relative to it):
// check_output_file for each, as `option` DIR/relative. The manifest is always among them.
void check_output_set(const std::string& dir, const std::vector<std::string>& relative, const std::string& option,
                      WritePolicy policy);

// Removes, directly in `dir`, every temporary of temporary_name()'s pattern that is a regular
// file owned by this user, made by a process that is not running (or by this one); returns how
// many.
int remove_stale_temporaries(const std::string& dir);

}  // namespace vj
