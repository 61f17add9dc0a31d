// The tolerance study's speed (issue 22, item 5), as ratios to one nominal evaluation in the same
// run and in seconds: worst case (200 parts a measure) plus a 1,000-part Monte Carlo and the
// sensitivities of the thesis's A.2 joint with its 20 parameters (4 pins x, y, radius; 4 working
// faces offset, angle), and with 100 (each working face drawn as 11 collinear pieces, each made on
// its own: 44 faces). Bands: 0.002 positions and offsets, 0.001 radii, 0.05 deg angles; every core.
//   ./build/bench/vj_bench_tolerance     (about half a minute on 2 cores)
#include <benchmark/benchmark.h>

#include "bench/ratio_reporter.hpp"

#include <cstdio>

#include "objectives/evaluate.hpp"
#include "synth/analysis/tolerance/tolerance_study.hpp"
#include "synth/joints/p2p2.hpp"

namespace {

vj::Joint a2() {
  vj::Joint j = vj::make_p2p2(vj::a2_params()).joint;
  j.window = vj::resolve_window(j, std::nullopt, nullptr);
  return j;
}

// A.2 with each working face split into `pieces` collinear edges across its working stretch's
// middle half (where every piece is within the contacts' reach).
vj::Joint a2_split(int pieces) {
  vj::Joint j = a2();
  const std::vector<vj::WorkingFace> faces = vj::working_faces(j);
  for (auto f = faces.rbegin(); f != faces.rend(); ++f) {  // from the back: indices before stay valid
    vj::Wall& w = j.walls[f->wall];
    const vj::Vec2 a = w.edge_start(f->face), b = w.edge_end(f->face);
    const vj::Vec2 u = (b - a) * (1.0 / vj::norm(b - a));
    const vj::Vec2 s0 = f->pivot - u * (0.25 * f->length);  // across the stretch's middle half
    std::vector<vj::Vec2> inner;
    for (int k = 1; k < pieces; ++k) inner.push_back(s0 + u * (0.5 * f->length * k / pieces));
    w.points.insert(w.points.begin() + static_cast<long>(f->face) + 1, inner.begin(), inner.end());
  }
  return j;
}

vj::ToleranceRequest request() {
  vj::ToleranceRequest r;
  r.by_kind = {{"position", 0.002}, {"radius", 0.001}, {"offset", 0.002}, {"angle", 0.05 * vj::kDegToRad}};
  r.samples = 1000;
  return r;
}

std::vector<vj::ToleranceParameter> banded(const vj::Joint& j) {
  std::vector<vj::ToleranceParameter> p = vj::tolerance_parameters(j);
  vj::assign_bands(p, request(), j, "", "bench");
  return p;
}

void BM_Nominal_A2(benchmark::State& s) {
  const vj::Joint j = a2();
  for (auto _ : s) benchmark::DoNotOptimize(vj::evaluate_exact(j));
}

void study(benchmark::State& s, const vj::Joint& j) {
  const std::vector<vj::ToleranceParameter> p = banded(j);
  vj::ToleranceStudy st;
  for (auto _ : s) st = vj::run_tolerance_study(j, p, request(), vj::EvalOptions{}, 0, false);
  s.counters["parameters"] = static_cast<double>(p.size());
  s.counters["evaluations"] = static_cast<double>(st.evaluations);
  s.counters["worst_deg"] = st.worst_rotation.measure.rotation * vj::kRadToDeg;
  s.counters["blocked_pct"] = 100.0 * st.monte_carlo.blocked / st.monte_carlo.samples;
}

void BM_Study_A2_20(benchmark::State& s) { study(s, a2()); }
void BM_Study_A2_100(benchmark::State& s) { study(s, a2_split(11)); }

BENCHMARK(BM_Nominal_A2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Study_A2_20)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_Study_A2_100)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  vj::bench::RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  const auto base = rep.ms.find("BM_Nominal_A2");
  if (base != rep.ms.end())
    for (const auto& [name, ms] : rep.ms)
      if (name != base->first)
        std::printf("%s: %.2f s, %.0f nominal evaluations' time\n", name.c_str(), ms / 1000.0, ms / base->second);
  benchmark::Shutdown();
  return 0;
}
