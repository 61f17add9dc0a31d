// What a tolerance study is asked (the `tolerances` object of a spec or of a geometry file's
// sidecar; docs/tolerance.md): where each parameter's band comes from, and how the study samples.
//   class                  ISO 2768-1 general tolerance class "f", "m", "c" or "v" (needs a stated unit)
//   bands                  by kind, each optional: position, radius, offset [the geometry's length
//                          unit], angle_deg [deg]; over the class
//   parameters             by parameter name (synth/analysis/tolerance/tolerance_params.hpp), over
//                          both: "c1.x": 0.01, "wall0.face1.angle_deg": 0.1 (an angle's name takes _deg)
//   distribution           "uniform" (default) or "normal"
//   sigmas_per_band        normal only: the band is this many standard deviations (default 3)
//   samples                Monte-Carlo parts, 0 to 100,000 (default 1,000)
//   seed                   the samples' seed (default 1); sample i depends on (seed, i) alone
//   worst_case_evaluations each worst-case search's budget, 0 to 20,000 (default 200)
//   worst_case_algorithm   the search's strategy, one of synthesis's (synth/optimize/optimizer.hpp;
//                          default "crs2+sbplx": DYCORS's surrogate costs more than the evaluations here)
//   histogram_bins         1 to 200 (default 20)
//   objective              what synthesis minimizes: "nominal" (default: the joint as drawn), "p95"
//                          or "worst" rotation as made, over `rating_samples` parts (the same parts,
//                          by index, for every design: common random numbers)
//   require                constraints synthesis keeps over those parts: "never_blocked",
//                          "never_escapes"
//   rating_samples         1 to 1,000 (default 32)
// A band of 0 holds that parameter exact. Bands must be smaller than the part: a radius band
// below the radius, a length band below the joint's size, an angle band below 10 deg.
#pragma once
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "synth/analysis/tolerance/tolerance_params.hpp"
#include "synth/io/json_check.hpp"

namespace vj {

constexpr int kMaxToleranceSamples = 100000;
constexpr int kMaxWorstCaseEvaluations = 20000;
constexpr double kMaxAngleBandDeg = 10.0;

struct ToleranceRequest {
  std::string iso_class;                   // "" none
  std::map<std::string, double> by_kind;   // "position", "radius", "offset" [length], "angle" [rad]
  std::map<std::string, double> by_name;   // parameter name -> band [length, or rad for an angle]
  std::string distribution = "uniform";
  double sigmas_per_band = 3.0;
  int samples = 1000;
  unsigned seed = 1;
  int worst_case_evaluations = 200;
  std::string worst_case_algorithm = "crs2+sbplx";
  int histogram_bins = 20;
  std::string objective = "nominal";
  bool never_blocked = false, never_escapes = false;
  int rating_samples = 32;
  bool rates_designs() const { return objective != "nominal" || never_blocked || never_escapes; }
};

// The object at `path` ("tolerances"), every problem recorded in ck.
ToleranceRequest parse_tolerance_request(const nlohmann::json& section, const std::string& path, JsonCheck& ck);

// Each parameter's band and where it came from, for a joint in `length_unit` ("" none). Problems:
// a parameter with no band, an override naming no parameter, a class without a stated unit, a
// size the class has no value for, a band larger than the part.
std::vector<std::string> assign_bands(std::vector<ToleranceParameter>& params, const ToleranceRequest& r,
                                      const Joint& j, const std::string& length_unit, const std::string& path);

// An override's key: the name, with "_deg" for an angle.
std::string override_key(const ToleranceParameter& p);

}  // namespace vj
