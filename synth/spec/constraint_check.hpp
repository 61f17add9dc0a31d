// One constraint of a synthesis problem, checked on a design: `value sense bound` must hold.
// Families (synth/joints/) add their own (Eq. 5.1, Eq. 6.1); synthesis adds the spec's (loads,
// sizes). Reported in summary.json and the report, never folded into a rotation.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>

namespace vj {

struct ConstraintCheck {
  std::string name;   // what is checked, for people, with its unit
  double value = 0.0;
  double bound = 0.0;
  std::string sense;  // "<=" or ">=": value sense bound must hold
  bool satisfied = false;
};

// The check `value sense bound`, with a relative slack of 1e-12 for the rounding of the last step.
inline ConstraintCheck check(const std::string& name, double value, const std::string& sense, double bound) {
  const double slack = 1e-12 * std::max(1.0, std::fabs(bound));
  const bool ok = sense == "<=" ? value <= bound + slack : value >= bound - slack;
  return {name, value, bound, sense, ok};
}

}  // namespace vj
