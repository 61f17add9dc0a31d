// Input files are read whole, within a stated size, before any parsing (README, "Limits"): the
// size is checked with stat before the read and again while reading (a file may grow, and /proc
// files state 0). Regular files and pipes are read (a pipe, `<(...)`, only up to the limit);
// a directory, a device or a socket is refused, so /dev/zero or /dev/stdin on a terminal can
// neither fill memory nor wait for ever.
#pragma once
#include <cstddef>
#include <string>

namespace vj {

constexpr std::size_t kMaxJsonFileBytes = std::size_t{16} << 20;  // a spec or a geometry file (20,000 points take 1 MB)
constexpr std::size_t kMaxCsvFileBytes = std::size_t{256} << 20;  // a sweep shard (a row is about 150 bytes)
constexpr std::size_t kMaxDxfFileBytes = std::size_t{64} << 20;   // a DXF drawing

// The file's bytes; InputError naming the file and what was expected otherwise.
std::string read_input_file(const std::string& path, std::size_t max_bytes = kMaxJsonFileBytes);

}  // namespace vj
