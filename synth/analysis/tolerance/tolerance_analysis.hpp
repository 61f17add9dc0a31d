// The tolerance study behind the analysis extension point (synth/analysis/analysis.hpp): its
// request is the `tolerances` object (tolerance_request.hpp), its document tolerance.json.
#pragma once
#include <memory>

#include "synth/analysis/analysis.hpp"
#include "synth/analysis/tolerance/tolerance_study.hpp"

namespace vj {

std::unique_ptr<Analysis> make_tolerance_analysis();

// What the analysis studies: the nominal joint with its evaluation window fixed (as made, a
// part's default window would move with its contacts), and its parameters with their bands.
struct TolerancePlan {
  Joint nominal;
  std::vector<ToleranceParameter> parameters;
  ToleranceRequest request;
  EvalOptions options;
};
// Every problem (request, bands, evaluation settings) or the plan.
std::vector<std::string> plan_tolerance_study(const AnalysisInput& in, TolerancePlan& plan);

}  // namespace vj
