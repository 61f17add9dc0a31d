// A tolerance study of one joint (issue 22, item 2; docs/tolerance.md): each part as made is the
// nominal joint with every parameter off by a deviation within its band, evaluated exactly
// (objectives/evaluate.hpp: the slice measure, its translation, blocked, escapes).
//   sensitivities  per parameter: one-sided slopes at the nominal (steps of a hundredth of the
//                  band each way; where they differ the measure has a kink there, and both are
//                  given) and the change at each end of the band, ranked by that change;
//   worst case     the largest rotation (and, searched apart, translation) found over the
//                  tolerance box: from the corner the band ends' changes point to, a global search
//                  (one of synthesis's strategies, synth/optimize) within a budget; a Monte-Carlo
//                  sample that beats it takes its place. A found value: a lower bound on the
//                  true worst case, never called certified;
//   Monte Carlo    N parts drawn (uniform in each band, or normal with sigma = band / k), seeded
//                  per sample so the answer does not depend on the threads or on how the samples
//                  are split (a Dask study of shards gives the same numbers).
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "objectives/evaluate.hpp"
#include "synth/analysis/tolerance/tolerance_params.hpp"
#include "synth/analysis/tolerance/tolerance_request.hpp"

namespace vj {

// One part as made, measured.
struct PartMeasure {
  bool blocked = false;       // the desired path is blocked
  bool escapes = false;       // the link turns to the rotation limit, or its y is unbounded
  double rotation = 0.0;      // the slice measure [rad] (the limit when it escapes; 0 when blocked)
  double translation = 0.0;   // the largest translation [length] (0 when blocked or unbounded)
};

PartMeasure measure_part(const Joint& j, const EvalOptions& opt);

struct SideValue {
  PartMeasure at;       // the part with the parameter at this deviation alone
  double slope_rotation = 0.0;     // [rad per unit], when neither blocked nor escaped
  double slope_translation = 0.0;  // [length per unit]
};

struct Sensitivity {
  std::size_t parameter = 0;
  SideValue local_plus, local_minus;  // at +- band / 100: the one-sided slopes at the nominal
  SideValue end_plus, end_minus;      // at +- band: the slopes are the secants
  bool kink = false;                  // the one-sided rotation slopes differ (by more than 10 % and 1e-6 rad per band)
  double effect_rotation = 0.0;       // max |rotation change| at the band's ends [rad]
  double effect_translation = 0.0;    // [length]
};

struct WorstCase {
  std::vector<double> deviation;  // the part found [per parameter]
  PartMeasure measure;
  int evaluations = 0;
  std::string termination;        // the search's last termination, in summary words
  int from_sample = -1;           // >= 0: a Monte-Carlo sample beat the search; this one
};

struct MonteCarlo {
  int samples = 0, blocked = 0, escapes = 0;
  std::vector<double> rotation;     // the parts that neither block nor escape, sorted [rad]
  std::vector<double> translation;  // the same parts, sorted [length]
  std::vector<PartMeasure> parts;   // every sample, in index order
  std::vector<std::vector<double>> deviations;  // every sample's deviations, when kept
};

struct ToleranceStudy {
  std::vector<ToleranceParameter> parameters;
  PartMeasure nominal;
  std::vector<Sensitivity> sensitivities;  // ranked: blocking first, then by effect_rotation
  WorstCase worst_rotation, worst_translation;
  bool blocked_found = false;              // some part the study evaluated blocks
  bool escape_found = false;
  MonteCarlo monte_carlo;
  double seconds = 0.0;                 // the whole study's wall time
  double seconds_sensitivities = 0.0, seconds_worst_case = 0.0, seconds_monte_carlo = 0.0;
  long long evaluations = 0;
};

// Sample i's deviations: a function of (seed, i) only.
std::vector<double> sample_deviations(const std::vector<ToleranceParameter>& p, const ToleranceRequest& r, std::uint64_t i);

// Samples [first, first + count) measured on `threads` threads (0: every core).
MonteCarlo monte_carlo(const Joint& nominal, const std::vector<ToleranceParameter>& p, const ToleranceRequest& r,
                       const EvalOptions& opt, std::uint64_t first, int count, int threads, bool keep_deviations);

// The whole study. `nominal` should carry its window (the study fixes it for every part).
ToleranceStudy run_tolerance_study(const Joint& nominal, std::vector<ToleranceParameter> p, const ToleranceRequest& r,
                                   const EvalOptions& opt, int threads, bool keep_deviations);

// How a design rates as made, for synthesis (ToleranceRequest::objective, require): parts
// 0 .. rating_samples - 1 (the same indices for every design); "worst" also takes the corner the
// band ends point to (2 parts a parameter). Blocked parts are left out of the rotation's
// distribution (they are what "never_blocked" counts); an escaping part counts at the limit.
struct DesignRating {
  double p95 = 0.0, worst = 0.0;   // [rad]; the limit when every part binds
  int parts = 0, blocked = 0, escapes = 0;
};
DesignRating rate_design(const Joint& nominal, const std::vector<ToleranceParameter>& p, const ToleranceRequest& r,
                         const EvalOptions& opt, int threads);

// Percentile q in [0, 1] of sorted values, linear between order statistics as numpy's default
// (bit for bit); 0 when empty.
double percentile(const std::vector<double>& sorted, double q);

}  // namespace vj
