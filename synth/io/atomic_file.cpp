#include "synth/io/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <random>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "synth/io/input_error.hpp"

namespace vj {

namespace fs = std::filesystem;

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

constexpr const char* kTempMark = ".vjsynth-tmp.";
constexpr int kLinkHops = 40;  // as the kernel's own limit on a path's symbolic links (ELOOP)

std::string errno_text(int e) { return std::strerror(e); }

bool special(PathKind k) { return k != PathKind::absent && k != PathKind::regular && k != PathKind::directory; }

std::string refusal(const std::string& option, const std::string& path, PathKind k) {
  return (option.empty() ? "" : option + ": ") + path + " is " + path_kind_words(k) +
         "; expected a regular file or a new name (vjsynth writes only regular files; --force writes through it)";
}

// The path a chain of symbolic links ends at (which may not exist yet).
fs::path follow_links(fs::path p) {
  for (int hop = 0; hop < kLinkHops; ++hop) {
    if (path_kind(p.string()) != PathKind::symlink) return p;
    std::error_code ec;
    const fs::path t = fs::read_symlink(p, ec);
    if (ec) throw std::runtime_error("cannot read the link " + p.string() + ": " + ec.message());
    p = t.is_absolute() ? t : p.parent_path() / t;
  }
  throw std::runtime_error(p.string() + ": more than 40 symbolic links in a chain");
}

void write_all(int fd, const std::string& content, const std::string& what) {
  const char* at = content.data();
  std::size_t left = content.size();
  while (left > 0) {  // bounded by the content's size: every pass writes at least a byte or fails
    const ssize_t n = ::write(fd, at, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("failed writing " + what + ": " + errno_text(n < 0 ? errno : EIO));
    at += n;
    left -= static_cast<std::size_t>(n);
  }
}

// --force onto a device or FIFO: opened and written in place, never replaced.
void write_in_place(const std::string& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    const int e = errno;
    throw std::runtime_error("cannot open " + path + " for writing: " +
                             (e == ENXIO ? std::string("no process reads that FIFO") : errno_text(e)));
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);  // open did not wait for a reader; writes may
  try {
    write_all(fd, content, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) throw std::runtime_error("failed writing " + path + ": " + errno_text(errno));
}

void write_replacing(const std::string& path, const std::string& content) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec) throw std::runtime_error("cannot create directory " + target.parent_path().string() + ": " + ec.message());
  struct stat old {};
  const bool replacing = ::lstat(path.c_str(), &old) == 0 && S_ISREG(old.st_mode);
  const std::string tmp = temporary_name(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) throw std::runtime_error("cannot write " + tmp + ": " + errno_text(errno));
  register_temporary(tmp);
  struct Unlist {
    std::string p;
    ~Unlist() { unregister_temporary(p); }
  } unlist{tmp};
  try {
    if (replacing) ::fchmod(fd, old.st_mode & 07777);  // the replaced file's permission bits, as install(1) keeps them
    write_all(fd, content, tmp);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (::close(fd) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error("failed writing " + tmp + ": " + errno_text(e));
  }
  // The check before the work may be old: the target must still be no link, device or FIFO.
  if (const PathKind now = path_kind(path); special(now) || now == PathKind::directory) {
    ::unlink(tmp.c_str());
    if (now == PathKind::directory) throw std::runtime_error(path + " is a directory; expected a file to write");
    throw InputError({refusal("", path, now)});
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot rename into " + path + ": " + errno_text(e));
  }
}

// The nearest existing ancestor of p must be a directory.
void check_parents(const fs::path& p, const std::string& option) {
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

PathKind path_kind(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return PathKind::absent;
  if (S_ISREG(st.st_mode)) return PathKind::regular;
  if (S_ISDIR(st.st_mode)) return PathKind::directory;
  if (S_ISLNK(st.st_mode)) return PathKind::symlink;
  if (S_ISCHR(st.st_mode)) return PathKind::char_device;
  if (S_ISBLK(st.st_mode)) return PathKind::block_device;
  if (S_ISFIFO(st.st_mode)) return PathKind::fifo;
  if (S_ISSOCK(st.st_mode)) return PathKind::socket;
  return PathKind::other;
}

const char* path_kind_words(PathKind k) {
  switch (k) {
    case PathKind::absent: return "absent";
    case PathKind::regular: return "a regular file";
    case PathKind::directory: return "a directory";
    case PathKind::symlink: return "a symbolic link";
    case PathKind::char_device: return "a character device";
    case PathKind::block_device: return "a block device";
    case PathKind::fifo: return "a FIFO";
    case PathKind::socket: return "a socket";
    case PathKind::other: break;
  }
  return "not a regular file";
}

std::string temporary_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  static const unsigned salt = std::random_device{}();
  char tag[16];
  std::snprintf(tag, sizeof tag, "%08x", (salt ^ (counter++ * 2654435761u)));
  const fs::path p(path);
  return (p.parent_path() / ("." + p.filename().string() + kTempMark + std::to_string(::getpid()) + "." + tag)).string();
}

bool parse_temporary_name(const std::string& name, long& pid) {
  // ".<name>.vjsynth-tmp.<1 to 10 digits>.<8 lowercase hex>", exactly.
  const std::size_t mark = name.rfind(kTempMark);
  if (name.size() < 2 || name[0] != '.' || mark == std::string::npos || mark < 2) return false;
  const std::string rest = name.substr(mark + std::strlen(kTempMark));
  const std::size_t dot = rest.find('.');
  if (dot == std::string::npos || dot == 0 || dot > 10 || rest.size() - dot - 1 != 8) return false;
  const std::string digits = rest.substr(0, dot), hex = rest.substr(dot + 1);
  if (digits.find_first_not_of("0123456789") != std::string::npos || hex.find_first_not_of("0123456789abcdef") != std::string::npos)
    return false;
  pid = std::stol(digits);
  return true;
}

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

void write_file_atomic(const std::string& path, const std::string& content, WritePolicy policy) {
  fs::path p(path);
  PathKind k = path_kind(path);
  if (k == PathKind::symlink) {
    if (!policy.force) throw InputError({refusal("", path, k)});
    p = follow_links(p);  // --force: the link's final target is what gets written
    k = path_kind(p.string());
  }
  if (k == PathKind::directory) throw std::runtime_error(p.string() + " is a directory; expected a file to write");
  if (k == PathKind::socket || k == PathKind::other) throw InputError({refusal("", p.string(), k)});
  if (special(k)) {
    if (!policy.force) throw InputError({refusal("", p.string(), k)});
    write_in_place(p.string(), content);
    return;
  }
  if (k == PathKind::regular && policy.keep_existing && !policy.force)
    throw InputError({p.string() + " exists; expected a new file name (--force replaces it)"});
  write_replacing(p.string(), content);
}

void check_output_file(const std::string& path, const std::string& option, WritePolicy policy) {
  if (path.empty() || path == "-") return;  // standard output
  PathKind k = path_kind(path);
  fs::path p(path);
  if (k == PathKind::symlink && policy.force) {
    p = follow_links(p);
    k = path_kind(p.string());
  }
  if (k == PathKind::directory) throw InputError({option + ": " + path + " is a directory; expected a file to write"});
  if (k == PathKind::socket || k == PathKind::other || (special(k) && !policy.force)) throw InputError({refusal(option, p.string(), k)});
  if (k == PathKind::regular && policy.keep_existing && !policy.force)
    throw InputError({option + ": " + path + " exists; expected a new file name (--force replaces it)"});
  check_parents(p, option);
}

void check_output_dir(const std::string& path, const std::string& option) {
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec))
    throw InputError({option + ": " + path + " is a file; expected a directory to write into"});
  if (path_kind(path) == PathKind::symlink && !fs::exists(path, ec))
    throw InputError({option + ": " + path + " is a symbolic link to nothing; expected a directory to write into"});
  check_parents(fs::path(path), option);
}

void write_output(const std::string& path, const std::string& content, WritePolicy policy) {
  if (path.empty() || path == "-") std::fwrite(content.data(), 1, content.size(), stdout);
  else write_file_atomic(path, content, policy);
}

}  // namespace vj
