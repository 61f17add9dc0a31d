// Bad input: every problem found, each naming the field (a JSON path), the value and what was
// expected. Commands print them all and exit with status 2, writing nothing.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace vj {

class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<std::string> problems)
      : std::runtime_error(join(problems)), problems_(std::move(problems)) {}
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& p : v) s += (s.empty() ? "" : "\n") + p;
    return s;
  }
  std::vector<std::string> problems_;
};

}  // namespace vj
