// The files written for one synthesized joint type, by `vjsynth synth` and `vjsynth compare`:
// DIR/<type>/geometry.json (reads back with `vjsynth eval`), summary.json, profile.csv and
// drawing.svg, each written atomically.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "synth/io/output_set.hpp"
#include "synth/spec/spec.hpp"
#include "synth/search/synthesize.hpp"

namespace vj {

// summary.json: status, message, evaluations, seconds, nominal and final rotation [rad], every
// constraint {name, value, sense, bound, satisfied}, per contact its radius [mm], peak normal
// force [N] and peak pressure [MPa], the design vector, and the outcome: "outcome", "status_words",
// "finding", "least_violation" and "advice" (issue 27). For a type where no design was rated (none
// exists, or none can be built) only what synthesis found, with no measurement fields.
nlohmann::json summary_json(const SynthResult& r, const Spec& s);

// The four files' paths under <set>/<type>/, and the spec's analyses' (for the checks before any work).
std::vector<std::string> type_output_files(const std::string& type, const Spec& s);

// Writes <set>/<r.type>/summary.json alone: for a type with no valid design (what it breaks, the
// advice), where no geometry is written.
void write_type_summary(OutputSet& out, const SynthResult& r, const Spec& s);

// Writes the four files under <set>/<r.type>/ and the analyses' (<name>.json and their own), listed in the set. Call only for a result whose
// constraints hold.
void write_type_outputs(OutputSet& out, const SynthResult& r, const Spec& s);

}  // namespace vj
