#include "synth/search/doe.hpp"
#include "geometry/angles.hpp"

#include <algorithm>

#include "objectives/evaluate.hpp"
#include "synth/io/input_error.hpp"
#include "synth/joints/registry.hpp"

namespace vj {

namespace {

void apply(JointParams& p, const std::string& name, double v) {
  if (name == "radius") p.radius = v;
  else if (name == "theta_deg") p.theta = v * kDegToRad;
  else if (name == "ratio") { p.ch1 = v; p.ch2 = 1.0; }
  else throw InputError({"factor: expected radius, theta_deg or ratio, got \"" + name + "\""});
}
}  // namespace

DoeResult run_doe(const std::string& type, int variation, const std::vector<DoeFactor>& factors, JointParams base) {
  DoeResult out{type, variation, factors, {}, {}, {}};
  std::vector<std::size_t> idx(factors.size(), 0);
  while (true) {
    DoeRun run;
    JointParams p = base;
    for (std::size_t f = 0; f < factors.size(); ++f) {
      run.levels.push_back(factors[f].levels[idx[f]]);
      apply(p, factors[f].name, run.levels.back());
    }
    try {
      const GeometryFile g = make_joint(type, variation, p);
      const Evaluation ev = evaluate_exact(g.joint);
      run.valid = !ev.blocked && !ev.rotation_unbounded;
      run.max_rotation_deg = ev.max_rotation / kDegToRad;
    } catch (const InputError&) {
      run.valid = false;
    }
    out.runs.push_back(run);
    std::size_t f = 0;
    while (f < factors.size() && ++idx[f] == factors[f].levels.size()) idx[f++] = 0;
    if (f == factors.size()) break;
  }
  for (std::size_t f = 0; f < factors.size(); ++f) {
    std::vector<double> means;
    for (double level : factors[f].levels) {
      double sum = 0.0;
      int n = 0;
      for (const DoeRun& r : out.runs)
        if (r.valid && r.levels[f] == level) { sum += r.max_rotation_deg; ++n; }
      means.push_back(n ? sum / n : 0.0);
    }
    out.main_effect.push_back(*std::max_element(means.begin(), means.end()) - *std::min_element(means.begin(), means.end()));
    out.level_means.push_back(means);
  }
  return out;
}

}  // namespace vj
