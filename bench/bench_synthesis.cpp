// Synthesis of each joint type for the default spec (specs/default.json), one type per benchmark,
// with the objective's evaluations per second. `vjsynth synth specs/default.json` runs the three
// in parallel (one thread per type) and prints its own wall time.
#include <benchmark/benchmark.h>

#include "synth/spec.hpp"
#include "synth/synthesize.hpp"

namespace {
const vj::Spec& spec() {
  static const vj::Spec s = vj::read_spec_file(VJ_SPECS "/default.json");
  return s;
}

void BM_Synthesize(benchmark::State& state, const char* type) {
  vj::SynthResult r;
  for (auto _ : state) r = vj::synthesize(spec(), type);
  state.counters["evaluations"] = r.evaluations;
  state.counters["evals_per_s"] = r.evaluations / r.seconds;
  state.counters["result_deg"] = r.objective * 57.29577951308232;
  state.counters["nominal_deg"] = r.nominal_objective * 57.29577951308232;
}
BENCHMARK_CAPTURE(BM_Synthesize, P1P1, "P1P1")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Synthesize, P1P2, "P1P2")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Synthesize, P2P2, "P2P2")->Unit(benchmark::kSecond)->Iterations(1);
}  // namespace

BENCHMARK_MAIN();
