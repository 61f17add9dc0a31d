// A tolerance study as files and text: tolerance.json (docs/tolerance.md lists every field), the
// samples' CSV, and the lines `vjsynth tolerance` prints. Angles in degrees, lengths in the
// geometry's unit (the document's "units" says which).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "synth/analysis/tolerance/tolerance_study.hpp"

namespace vj {

nlohmann::json tolerance_json(const ToleranceStudy& st, const ToleranceRequest& r, const std::string& length_unit);
// Sentences for a designer about what the study found (most parts bind: give play; ...).
std::vector<std::string> tolerance_notes(const ToleranceStudy& st);
std::string tolerance_samples_csv(const ToleranceStudy& st, const std::string& length_unit);
std::string tolerance_summary(const ToleranceStudy& st, const ToleranceRequest& r, const std::string& unit_words);

// A parameter's value for people and files: degrees for an angle, else as is.
double shown_value(const ToleranceParameter& p, double v);
std::string shown_unit(const ToleranceParameter& p, const std::string& length_unit);

}  // namespace vj
