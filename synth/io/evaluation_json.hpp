// How an Evaluation leaves the program: the JSON object of `vjsynth eval --json`, the profile
// CSV, and the short summary for people. Radians inside; degrees added at this edge.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "objectives/evaluation.hpp"
#include "objectives/joint.hpp"
#include "objectives/play_probe.hpp"
#include "objectives/reachable.hpp"

namespace vj {

nlohmann::json evaluation_to_json(const Joint& j, const Evaluation& ev);

// The reachable-rotation fields of `vjsynth eval --json`, to merge into the evaluation's object.
nlohmann::json reachable_to_json(const ReachOptions& opt, const ReachResult& rr, const RotationMeasures& m);
std::string reachable_summary(const ReachOptions& opt, const ReachResult& rr, const RotationMeasures& m);
// The degeneracy check's object ("play_probe" in `eval --json`) and its line for people.
nlohmann::json play_probe_to_json(const PlayProbe& p);
std::string play_probe_summary(const PlayProbe& p, const std::string& unit);
std::string profile_csv(const Evaluation& ev);
// The summary for people; lengths in `unit` ("joint units" when the file states none).
std::string evaluation_summary(const Joint& j, const Evaluation& ev, const std::string& unit = "joint units");

}  // namespace vj
