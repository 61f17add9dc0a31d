// Detailed profiles against A.2's sharp one (issue 26, item 4), in one run: the slice measure on
// A.2's plates with their corners filleted (rho 0.01, flattened at the default chord tolerance and
// at 1e-7, and as true arcs; with parabolic spline fillets, as certified arcs and as chords), with a channel wall made wavy where the pins run (110 and 1,009 points), and with 4,000
// points far from the pins; each with the walls' broad phase (/1) and without (/0), and some with a
// column at every sample x (_Unpruned: objectives/x_pruning.hpp off). The closing lines give each
// time as a ratio to the sharp joint's.
//   ./build/bench/vj_bench_profiles            (about half a minute)
//   ./build/bench/vj_bench_profiles --large    (also 19,000 points, wavy and far: a few minutes)
#include <benchmark/benchmark.h>

#include "bench/ratio_reporter.hpp"

#include <cstdio>
#include <map>
#include <string>

#include "geometry/angles.hpp"
#include "objectives/evaluate.hpp"
#include "tests/detailed_profiles.hpp"

namespace {
using vj::test::a2_with_far_detail;
using vj::test::filleted_a2;
using vj::test::wavy_a2;

std::size_t points(const vj::Joint& j) {
  std::size_t n = 0;
  for (const vj::Wall& w : j.walls) n += w.points.size();
  return n;
}

void run(benchmark::State& state, const vj::Joint& j, bool index, bool prune = true, bool translation = true) {
  vj::EvalOptions o;
  o.wall_index = index;
  o.prune_samples = prune;
  o.translation = translation;  // false: the rotation alone, as synthesis's search asks
  vj::Evaluation ev;
  for (auto _ : state) ev = vj::evaluate_exact(j, o);
  state.counters["wall_points"] = static_cast<double>(points(j));
  state.counters["slices"] = static_cast<double>(ev.work);
  state.counters["max_rot_deg"] = ev.max_rotation * vj::kRadToDeg;
  state.counters["skipped"] = static_cast<double>(ev.samples_skipped);
}

const vj::Joint& sharp() { static const vj::Joint j = vj::make_p2p2(vj::a2_params()).joint; return j; }
const vj::Joint& fillet_default() { static const vj::Joint j = filleted_a2(0.01, 1e-4 * vj::joint_scale(sharp())); return j; }
const vj::Joint& fillet_fine() { static const vj::Joint j = filleted_a2(0.01, 1e-7); return j; }
const vj::Joint& fillet_arcs() { static const vj::Joint j = vj::test::filleted_a2_arcs(0.01); return j; }  // each fillet one arc
// Parabolic SPLINE fillets, t = 0.01 (issue 26, item 3), at the default chord tolerance and at
// 1e-7: as certified arcs, and as chords.
const vj::Joint& spline_arcs() { static const vj::Joint j = vj::test::spline_filleted_a2(0.01, 1e-4 * vj::joint_scale(sharp()), true); return j; }
const vj::Joint& spline_chords() { static const vj::Joint j = vj::test::spline_filleted_a2(0.01, 1e-4 * vj::joint_scale(sharp()), false); return j; }
const vj::Joint& spline_arcs_fine() { static const vj::Joint j = vj::test::spline_filleted_a2(0.01, 1e-7, true); return j; }
const vj::Joint& spline_chords_fine() { static const vj::Joint j = vj::test::spline_filleted_a2(0.01, 1e-7, false); return j; }
const vj::Joint& wavy(int n) {
  static std::map<int, vj::Joint> m;
  auto it = m.find(n);
  if (it == m.end()) it = m.emplace(n, wavy_a2(n)).first;
  return it->second;
}
const vj::Joint& far(int n) {
  static std::map<int, vj::Joint> m;
  auto it = m.find(n);
  if (it == m.end()) it = m.emplace(n, a2_with_far_detail(n)).first;
  return it->second;
}

void BM_Sharp_A2(benchmark::State& s) { run(s, sharp(), true); }
void BM_Fillet_DefaultTol(benchmark::State& s) { run(s, fillet_default(), s.range(0) != 0); }
void BM_Fillet_1e7(benchmark::State& s) { run(s, fillet_fine(), s.range(0) != 0); }
void BM_Fillet_Arcs(benchmark::State& s) { run(s, fillet_arcs(), s.range(0) != 0); }
void BM_SplineFillet_Arcs(benchmark::State& s) { run(s, spline_arcs(), true); }
void BM_SplineFillet_Chords(benchmark::State& s) { run(s, spline_chords(), true); }
void BM_SplineFillet_Arcs_1e7(benchmark::State& s) { run(s, spline_arcs_fine(), true); }
void BM_SplineFillet_Chords_1e7(benchmark::State& s) { run(s, spline_chords_fine(), true); }
void BM_Wavy(benchmark::State& s) { run(s, wavy(static_cast<int>(s.range(0))), s.range(1) != 0); }
void BM_Far(benchmark::State& s) { run(s, far(static_cast<int>(s.range(0))), s.range(1) != 0); }
// The same with a column at every sample x (objectives/x_pruning.hpp off), the broad phase on.
void BM_Fillet_1e7_Unpruned(benchmark::State& s) { run(s, fillet_fine(), true, false); }
void BM_Wavy_Unpruned(benchmark::State& s) { run(s, wavy(static_cast<int>(s.range(0))), true, false); }
void BM_Far_Unpruned(benchmark::State& s) { run(s, far(static_cast<int>(s.range(0))), true, false); }

BENCHMARK(BM_Sharp_A2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fillet_DefaultTol)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fillet_1e7)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Fillet_Arcs)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SplineFillet_Arcs)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SplineFillet_Chords)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SplineFillet_Arcs_1e7)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SplineFillet_Chords_1e7)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Wavy)->Args({110, 1})->Args({110, 0})->Args({1009, 1})->Args({1009, 0})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Far)->Args({4000, 1})->Args({4000, 0})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Fillet_1e7_Unpruned)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Wavy_Unpruned)->Arg(110)->Arg(1009)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Far_Unpruned)->Arg(4000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  bool large = false;
  for (int k = 1; k < argc; ++k)
    if (std::string(argv[k]) == "--large") {
      large = true;
      for (int i = k; i + 1 < argc; ++i) argv[i] = argv[i + 1];
      --argc;
      break;
    }
  if (large) {
    benchmark::RegisterBenchmark("BM_Wavy/19000/1", [](benchmark::State& s) { run(s, wavy(19000), true); })->Unit(benchmark::kMillisecond)->Iterations(1);
    benchmark::RegisterBenchmark("BM_Wavy_RotationOnly/19000", [](benchmark::State& s) { run(s, wavy(19000), true, true, false); })
        ->Unit(benchmark::kMillisecond)->Iterations(1);
    benchmark::RegisterBenchmark("BM_Far/19000/1", [](benchmark::State& s) { run(s, far(19000), true); })->Unit(benchmark::kMillisecond)->Iterations(1);
    benchmark::RegisterBenchmark("BM_Far/19000/0", [](benchmark::State& s) { run(s, far(19000), false); })->Unit(benchmark::kMillisecond)->Iterations(1);
  }
  benchmark::Initialize(&argc, argv);
  vj::bench::RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  const auto base = rep.ms.find("BM_Sharp_A2");
  if (base != rep.ms.end())
    for (const auto& [name, ms] : rep.ms)
      if (name != base->first) std::printf("%s / BM_Sharp_A2 time ratio: %.1f\n", name.c_str(), ms / base->second);
  benchmark::Shutdown();
  return 0;
}
