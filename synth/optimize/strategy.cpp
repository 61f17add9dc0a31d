// The registered strategies: the spec's optimizer.algorithm names.
#include <stdexcept>

#include "synth/optimize/dycors_optimizer.hpp"
#include "synth/optimize/nlopt_optimizer.hpp"
#include "synth/optimize/optimizer.hpp"

namespace vj {

std::string termination_name(Termination t) {
  switch (t) {
    case Termination::converged: return "xtol reached";
    case Termination::budget_used: return "maxeval reached";
    case Termination::stop_value: return "stopval reached";
    case Termination::roundoff_limited: return "roundoff limited";
    case Termination::forced_stop: return "forced stop";
    case Termination::invalid_arguments: return "invalid arguments";
    case Termination::out_of_memory: return "out of memory";
    case Termination::failure: return "failure";
  }
  return "failure";
}

const std::vector<std::string>& strategy_names() {
  static const std::vector<std::string> names = {"auto", "dycors+sbplx", "crs2+sbplx", "isres+cobyla", "direct+sbplx", "sbplx", "cobyla"};
  return names;
}

Strategy make_strategy(const std::string& name) {
  auto nl = [](NloptAlgorithm a) { return std::make_unique<NloptOptimizer>(a); };
  Strategy s;
  s.name = name;
  if (name == "auto" || name == "dycors+sbplx") {
    // DYCORS stops itself when converged (its steps below the smallest width); sbplx polishes.
    // Half a round each: with the loads shared elastically the best P2P2 designs lie in a valley
    // along ch2 that sbplx walks down, and at 0.8 it had 24 evaluations for it (seeds 11 to 30 of
    // three specs, with the faces' probe: 54 of 60 within 0.02 deg at 0.8, 56 at 0.5;
    // docs/synthesis.md, "The seed table").
    s.global = std::make_unique<DycorsOptimizer>();
    s.local = nl(NloptAlgorithm::sbplx);
    s.global_share = 0.5;
  } else if (name == "crs2+sbplx") {
    s.global = nl(NloptAlgorithm::crs2_lm);
    s.local = nl(NloptAlgorithm::sbplx);
  } else if (name == "isres+cobyla") {
    s.global = nl(NloptAlgorithm::isres);
    s.local = nl(NloptAlgorithm::cobyla);
  } else if (name == "direct+sbplx") {
    s.global = nl(NloptAlgorithm::direct_l);
    s.local = nl(NloptAlgorithm::sbplx);
  } else if (name == "sbplx") {
    s.local = nl(NloptAlgorithm::sbplx);
  } else if (name == "cobyla") {
    s.local = nl(NloptAlgorithm::cobyla);
  } else {
    throw std::invalid_argument("make_strategy: unknown strategy \"" + name + "\"");
  }
  return s;
}

}  // namespace vj
