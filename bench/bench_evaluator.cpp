// The exact evaluator against the thesis's grid method, on the A.2 joint (P2P2, ch1 = ch2 = 1,
// theta = 76 deg, r = .1), in one run. Each benchmark reports its answer and its error against
// the exact answer; the closing line gives the speed ratio.
//   ./build/bench/vj_bench                       (both; the grid takes ~10 s an iteration)
//   ./build/bench/vj_bench --benchmark_filter=Exact
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>

#include "geometry/angles.hpp"
#include "objectives/evaluate.hpp"
#include "objectives/grid_method.hpp"
#include "objectives/reachable.hpp"
#include "synth/joints/p2p2.hpp"

namespace {
constexpr double kDeg = vj::kDegToRad;

const vj::Joint& a2_joint() {
  static const vj::Joint j = vj::make_p2p2(vj::P2P2Params{}).joint;
  return j;
}
double exact_deg() {
  static const double v = vj::evaluate_exact(a2_joint()).max_rotation / kDeg;
  return v;
}

void BM_Exact_A2(benchmark::State& state) {
  double deg = 0.0;
  for (auto _ : state) {
    const vj::Evaluation ev = vj::evaluate_exact(a2_joint());
    deg = ev.max_rotation / kDeg;
    state.counters["slices"] = static_cast<double>(ev.work);
  }
  state.counters["max_rot_deg"] = deg;
  state.counters["err_deg"] = deg - exact_deg();
}
BENCHMARK(BM_Exact_A2)->Unit(benchmark::kMillisecond);

// The reachable rotation in (x, y, psi) at its default grid (400 columns x 0.05 degree rows), and
// finer, beside the slice measure above.
void BM_Reachable_A2(benchmark::State& state) {
  vj::ReachOptions ro;
  ro.x_cells = static_cast<int>(state.range(0));
  ro.dpsi = 0.05 * kDeg * 400.0 / state.range(0);
  vj::ReachResult rr;
  for (auto _ : state) rr = vj::reachable_rotation(a2_joint(), ro);
  state.counters["up_lo_deg"] = rr.up_lo / kDeg;
  state.counters["up_hi_deg"] = rr.up_hi / kDeg;
  state.counters["down_lo_deg"] = rr.down_lo / kDeg;
  state.counters["down_hi_deg"] = rr.down_hi / kDeg;
  state.counters["nodes"] = static_cast<double>(rr.nodes + rr.cells);
}
BENCHMARK(BM_Reachable_A2)->Arg(400)->Arg(800)->Arg(1600)->Unit(benchmark::kMillisecond);

// The grid at the thesis's resolution and window (A.2).
void BM_Grid_A2_300x300x200(benchmark::State& state) {
  double deg = 0.0;
  for (auto _ : state) deg = vj::evaluate_grid(a2_joint(), vj::GridOptions{}).max_rotation / kDeg;
  state.counters["max_rot_deg"] = deg;
  state.counters["err_deg"] = deg - exact_deg();
}
BENCHMARK(BM_Grid_A2_300x300x200)->Unit(benchmark::kMillisecond)->Iterations(1);

// Collects real times to print the ratio at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ms;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) ms[r.benchmark_name()] = r.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
};
}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  auto e = rep.ms.find("BM_Exact_A2"), g = rep.ms.find("BM_Grid_A2_300x300x200/iterations:1");
  if (e != rep.ms.end() && g != rep.ms.end())
    std::printf("grid / exact time ratio: %.0f (exact %.3f ms, grid %.0f ms); exact answer %.6f deg\n",
                g->second / e->second, e->second, g->second, exact_deg());
  benchmark::Shutdown();
  return 0;
}
