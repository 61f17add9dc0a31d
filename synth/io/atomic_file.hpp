// Writing output so that an interrupted run leaves no half file: write a temporary sibling,
// then rename it over the target (rename is atomic on POSIX file systems).
#pragma once
#include <string>

namespace vj {

// The temporary sibling a write goes through: "<path>.tmp.<pid>".
std::string temporary_name(const std::string& path);

// While a temporary exists it is listed, so that SIGINT, SIGTERM or SIGHUP removes it before the
// process ends (install_signal_cleanup, once, in main). SIGKILL cannot be caught: the next run's
// OutputSet removes what such a run left (synth/io/output_set.hpp).
void install_signal_cleanup();
void register_temporary(const std::string& tmp);
void unregister_temporary(const std::string& tmp);

// Writes `content` to `path` atomically; creates missing parent directories. Throws
// std::runtime_error naming the path on failure.
void write_file_atomic(const std::string& path, const std::string& content);

// Checks, before any work, that `path` (given by `option`) can name an output file: not an
// existing directory, and no existing file where a parent directory must go. InputError otherwise.
void check_output_file(const std::string& path, const std::string& option);
// The same for an output directory: not an existing file.
void check_output_dir(const std::string& path, const std::string& option);

// A command's single output: standard output when `path` is empty or "-", else the file, atomically.
void write_output(const std::string& path, const std::string& content);

}  // namespace vj
