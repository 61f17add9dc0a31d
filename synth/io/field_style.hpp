// How an edge spells a request's fields in its messages: the CLI's options ("--psi-limit-deg")
// or Python's keywords ("psi_limit_deg"). One checker per request serves both edges.
#pragma once
#include <string>

namespace vj {

enum class FieldStyle { cli, python };

// "psi_limit_deg" as the edge spells it: "--psi-limit-deg" (cli) or itself (python).
inline std::string field_name(const std::string& snake, FieldStyle style) {
  if (style == FieldStyle::python) return snake;
  std::string s = "--" + snake;
  for (char& c : s)
    if (c == '_') c = '-';
  return s;
}

}  // namespace vj
