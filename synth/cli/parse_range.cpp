// Option values of the form LO:HI and number lists, and the progress printer, shared by the subcommands.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <unistd.h>

#include "synth/cli/commands.hpp"
#include "synth/io/input_error.hpp"

namespace vj::cli {

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

std::pair<double, double> parse_range(const std::string& text, const std::string& option) {
  const auto colon = text.find(':');
  double lo = 0, hi = 0;
  if (colon == std::string::npos || !parse_number(text.substr(0, colon), lo) ||
      !parse_number(text.substr(colon + 1), hi) || !(lo < hi))
    throw InputError({option + ": expected LO:HI with finite numbers and LO < HI, got \"" + text + "\""});
  return {lo, hi};
}

void add_force_flag(CLI::App* c, bool& force) {
  c->add_flag("--force", force,
              "write through a symbolic link, a device or a FIFO at an output path (never replacing it), and replace an "
              "existing file that would be kept; without it vjsynth writes only regular files");
}

std::function<void(const std::string&)> progress_printer(bool quiet) {
  if (quiet || !::isatty(STDERR_FILENO)) return [](const std::string&) {};
  return [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
}

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    double v = 0;
    if (!parse_number(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start), v))
      throw InputError({option + ": expected a comma-separated list of numbers, got \"" + text + "\""});
    out.push_back(v);
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

}  // namespace vj::cli
