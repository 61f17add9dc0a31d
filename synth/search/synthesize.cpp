#include "synth/search/synthesize.hpp"

#include <chrono>
#include <future>
#include <mutex>

#include "geometry/angles.hpp"
#include "synth/io/input_error.hpp"
#include "synth/joints/registry.hpp"
#include "synth/search/spec_analyses.hpp"
#include "synth/search/start_thread.hpp"
#include "synth/search/synthesis_steps.hpp"

namespace vj {

// The steps, in order: a certificate that no design exists (then no search), the nominal start,
// the search, the result re-checked from its file, and what it breaks when it breaks something.
SynthResult synthesize(const Spec& spec, const std::string& type, const Progress& progress) {
  using namespace synthesis;
  const auto t0 = std::chrono::steady_clock::now();
  const JointFamily& family = joint_family(type, "type");
  if (!family.synthesizable()) throw InputError({"type: " + type + " is not synthesized; expected one of " + synthesizable_names()});
  if (auto p = spec_analysis_problems(spec, family); !p.empty()) throw InputError(p);  // before any work
  const Say say = [&](const std::string& s) { if (progress) progress(type + ": " + s); };
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  SynthResult res;
  res.type = type;
  res.variation = family.synthesis_variation;
  if (const std::optional<NoDesign> none = proved_impossible(spec, family)) {
    res.outcome = Outcome::none_exists;
    res.status = "error: no valid design exists";
    res.finding = none->reason;
    res.findings = {none->reason};
    res.advice = none->advice;
    res.message = "no valid design exists: " + none->reason;
    res.seconds = elapsed();
    say(res.message);
    return res;
  }
  const Start start = nominal_start(spec, family);
  res.nominal_objective = start.nominal.trial.value;
  res.nominal_slice = start.nominal.slice;
  for (const ConstraintCheck& c : start.nominal.checks)
    if (!c.satisfied) res.nominal_violations.push_back(c.name);
  say("nominal design: " + objective_words(start.nominal.trial));

  int evaluations = 1;  // the nominal design
  const Chain best = search_chains(spec, family, start, evaluations, say);
  res.termination = best.termination;
  res.search_objective = best.best.value;
  res.evaluations = evaluations;
  res.design = best.best_x;
  for (const DesignVariable& v : start.vars) res.design_names.push_back(v.name());

  Assessment a;
  std::optional<GeometryFile> zero_play;  // the same design made with no play, when it has play
  if (!recheck(spec, family, family.params(spec, start.vars, best.best_x), res, a, zero_play)) {
    res.seconds = elapsed();
    say("no design can be built: " + res.message);
    return res;
  }
  res.status = res.ok ? (best.searched ? termination_name(best.termination) : "success") : "error: the result violates a constraint";
  res.message = best.message;
  while (res.message.size() >= 2 && res.message.compare(res.message.size() - 2, 2, "; ") == 0) res.message.resize(res.message.size() - 2);
  if (!res.ok) {
    const std::string v = violated_words(a.checks);
    res.message += (res.message.empty() || v.empty() ? "" : "; ") + v;
    explain_none_found(spec, family, start, best.best_x, a, res);
  } else {
    res.outcome = Outcome::valid;
  }
  if (res.ok && !spec.analysis_requests.empty()) {
    say("the joint as synthesized: its analyses (" + std::to_string(spec.analysis_requests.size()) + ") ...");
    res.analyses = run_spec_analyses(spec, res.geometry, zero_play ? &*zero_play : nullptr);
  }
  res.seconds = elapsed();
  say("re-evaluated from geometry.json: " + objective_words(a.trial) + " (slice measure " +
      std::to_string(res.eval.max_rotation * kRadToDeg) + " deg); " + (res.ok ? "all constraints hold" : "CONSTRAINT VIOLATED"));
  return res;
}

std::vector<SynthResult> synthesize_all(const Spec& spec, const Progress& progress) {
  using synthesis::start_thread;
  std::mutex print;
  Progress locked;
  if (progress) locked = [&print, &progress](const std::string& line) { std::lock_guard<std::mutex> g(print); progress(line); };
  std::vector<std::future<SynthResult>> jobs;
  for (const std::string& type : spec.types)
    jobs.push_back(start_thread([&spec, type, &locked] { return synthesize(spec, type, locked); }));
  std::vector<SynthResult> results;
  for (auto& j : jobs) results.push_back(j.get());
  return results;
}

}  // namespace vj
