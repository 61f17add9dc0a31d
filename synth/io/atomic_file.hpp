// Writing output without harming anything vjsynth did not make (README, "Your files").
//  - Only regular files are written. A path that names a symbolic link, a device, a FIFO or a
//    socket is refused (InputError, exit 2) unless the command was given --force, which writes
//    through it: a link's final target is written (atomically when that is a regular file), a
//    device or FIFO is opened and written in place, never replaced.
//  - A regular file is written to a temporary sibling, then renamed over the target (rename is
//    atomic on POSIX file systems), so no file under its final name is ever half-written. The
//    temporary is created exclusively (O_EXCL | O_NOFOLLOW) under a name no user picks:
//    ".<name>.vjsynth-tmp.<pid>.<8 hex>"; a replaced file keeps its permission bits.
//  - `init` (WritePolicy::keep_existing) never replaces an existing file without --force.
#pragma once
#include <string>

namespace vj {

struct WritePolicy {
  bool force = false;          // --force: write through links, devices and FIFOs; replace what keep_existing keeps
  bool keep_existing = false;  // an existing regular file is refused (init's spec) unless force
};

// What a path names now, without following a final symbolic link (lstat).
enum class PathKind { absent, regular, directory, symlink, char_device, block_device, fifo, socket, other };
PathKind path_kind(const std::string& path);
const char* path_kind_words(PathKind k);  // "a symbolic link", "a character device", ...

// The temporary sibling a write of `path` goes through, and whether a file name is one of them
// (and so the pid of the process that made it, for the clean-up of killed runs).
std::string temporary_name(const std::string& path);
bool parse_temporary_name(const std::string& filename, long& pid);

// While a temporary exists it is listed, so that SIGINT, SIGTERM or SIGHUP removes it before the
// process ends (install_signal_cleanup, once, in main). SIGKILL cannot be caught: the next run's
// OutputSet removes what such a run left (synth/io/output_set.hpp).
void install_signal_cleanup();
void register_temporary(const std::string& tmp);
void unregister_temporary(const std::string& tmp);

// Writes `content` to `path` under `policy`; creates missing parent directories. InputError for a
// path the policy refuses (a race with a check made before the work), std::runtime_error naming
// the path for any other failure.
void write_file_atomic(const std::string& path, const std::string& content, WritePolicy policy = {});

// Checks, before any work, that `path` (given by `option`) may be written under `policy`: not a
// directory, not a link, device, FIFO or socket without force, not an existing file kept by
// keep_existing, and no existing file where a parent directory must go. InputError otherwise.
void check_output_file(const std::string& path, const std::string& option, WritePolicy policy = {});
// The same for an output directory: a directory or nothing (a link to a directory is followed:
// the user made it to point somewhere).
void check_output_dir(const std::string& path, const std::string& option);

// A command's single output: standard output when `path` is empty or "-", else the file.
void write_output(const std::string& path, const std::string& content, WritePolicy policy = {});

}  // namespace vj
