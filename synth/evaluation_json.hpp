// How an Evaluation leaves the program: the JSON object of `vjsynth eval --json`, the profile
// CSV, and the short summary for people. Radians inside; degrees added at this edge.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "objectives/evaluation.hpp"
#include "objectives/joint.hpp"

namespace vj {

nlohmann::json evaluation_to_json(const Joint& j, const Evaluation& ev);
std::string profile_csv(const Evaluation& ev);
std::string evaluation_summary(const Joint& j, const Evaluation& ev);

}  // namespace vj
