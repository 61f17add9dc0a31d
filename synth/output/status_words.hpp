// A synthesis result's status for people (the synth table, the report), naming the finding
// (issue 27, item 4): "ok" (the search converged, or had nothing to search), "budget used" (it
// stopped at max_evaluations), "no valid design found: <what the least violating design breaks>",
// "no valid design exists: <why>", "cannot be built". summary.json keeps the machine's words.
#pragma once
#include <string>

#include "synth/search/synthesize.hpp"

namespace vj {

// The first finding, and how many more (the table's column; SynthResult::finding has them all).
inline std::string first_finding(const SynthResult& r) {
  if (r.findings.empty()) return r.finding;
  return r.findings.front() + (r.findings.size() > 1 ? " and " + std::to_string(r.findings.size() - 1) + " more" : "");
}

inline std::string status_words(const SynthResult& r) {
  switch (r.outcome) {
    case Outcome::cannot_be_built: return "cannot be built";
    case Outcome::none_exists: return "no valid design exists: " + first_finding(r);
    case Outcome::none_found: return "no valid design found: " + first_finding(r);
    case Outcome::valid: break;
  }
  return r.termination == Termination::budget_used ? "budget used" : "ok";
}

}  // namespace vj
