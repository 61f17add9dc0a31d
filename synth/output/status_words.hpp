// A synthesis result's status for people (the synth table, the report): "ok" (the search
// converged, or had nothing to search), "budget used" (it stopped at max_evaluations), "cannot be
// built", or "infeasible: <the first broken check>". summary.json keeps the machine's words.
#pragma once
#include <string>

#include "synth/search/synthesize.hpp"

namespace vj {

inline std::string status_words(const SynthResult& r) {
  if (!r.buildable) return "cannot be built";
  if (!r.ok) {
    for (const ConstraintCheck& c : r.constraints)
      if (!c.satisfied) return "infeasible: " + c.name;
    return "infeasible";
  }
  if (r.status == "maxeval reached") return "budget used";
  if (r.status == "success" || r.status == "xtol reached" || r.status == "stopval reached") return "ok";
  return r.status;
}

}  // namespace vj
