#include "synth/io/bounded_read.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "synth/io/input_error.hpp"

namespace vj {

namespace {
std::string mib(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

std::string kind_of(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}
}  // namespace

std::string read_input_file(const std::string& path, std::size_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw InputError({path + ": cannot open file: " + std::strerror(errno)});
  if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode))
    throw InputError({path + ": is " + kind_of(st.st_mode) + "; expected a regular file to read"});
  if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > max_bytes)
    throw InputError({path + ": " + std::to_string(st.st_size) + " bytes; expected at most " + mib(max_bytes) +
                      " (vjsynth's limit for this kind of file)"});
  // O_NONBLOCK: opening a FIFO with no writer returns at once (and reads as empty) instead of waiting.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) throw InputError({path + ": cannot open file: " + std::strerror(errno)});
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::string text;
  char buf[1 << 16];
  for (;;) {  // ends at EOF, on an error, or past max_bytes: each pass reads at least a byte or stops
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw InputError({path + ": cannot read it: " + std::strerror(e)});
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      ::close(fd);
      throw InputError({path + ": more than " + mib(max_bytes) + "; expected at most that (vjsynth's limit for this kind of file)"});
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

}  // namespace vj
