// Option values of the form LO:HI, shared by the subcommands.
#include <cmath>
#include <cstdlib>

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

}  // namespace vj::cli
