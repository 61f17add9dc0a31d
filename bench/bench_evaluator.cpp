// The exact evaluator against the thesis's grid method, on the A.2 joint (P2P2, ch1 = ch2 = 1,
// theta = 76 deg, r = .1), in one run. Each benchmark reports its answer and its error against
// the exact answer; the closing line gives the speed ratio.
//   ./build/bench/vj_bench                       (both; the grid takes ~10 s an iteration)
//   ./build/bench/vj_bench --benchmark_filter=Exact
#include <benchmark/benchmark.h>

#include "bench/ratio_reporter.hpp"

#include <cstdio>
#include <map>
#include <string>

#include "geometry/angles.hpp"
#include "objectives/culled_evaluation.hpp"
#include "objectives/evaluate.hpp"
#include "objectives/grid_method.hpp"
#include "objectives/reachable.hpp"
#include "synth/io/eval_settings.hpp"
#include "synth/io/geometry_file.hpp"
#include "synth/joints/p2p2.hpp"
#include "tests/worlds.hpp"

namespace {
constexpr double kDeg = vj::kDegToRad;

const vj::Joint& a2_joint() {
  static const vj::Joint j = vj::make_p2p2(vj::a2_params()).joint;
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

// The full evaluation a user gets from `vjsynth eval`: the slice measure, then the reachable
// rotation bracketed to the tolerance (1e-3 deg by default; the argument is in 1e-6 deg).
void BM_Full_A2(benchmark::State& state) {
  vj::ReachOptions ro;
  ro.tol = static_cast<double>(state.range(0)) * 1e-6 * kDeg;
  vj::ReachResult rr;
  for (auto _ : state) {
    const vj::Evaluation ev = vj::evaluate_exact(a2_joint());
    rr = vj::reachable_rotation(a2_joint(), ev, ro);
  }
  state.counters["lo_deg"] = rr.rotation() / kDeg;
  state.counters["hi_deg"] = rr.rotation_upper() / kDeg;
  state.counters["tight"] = rr.tight;
  state.counters["work"] = static_cast<double>(rr.nodes + rr.cells + rr.trials);
}
BENCHMARK(BM_Full_A2)->Arg(1000)->Arg(100)->Unit(benchmark::kMillisecond);

// The same joint with every wall edge cut into 1000 collinear pieces, read from its file (which
// merges them), then the full evaluation: issue 10 asks for within 3 times the plain joint's time.
void BM_Full_A2_Collinear1000(benchmark::State& state) {
  vj::GeometryFile cut = vj::make_p2p2(vj::a2_params());
  cut.joint = vj::test::cut_into_collinear_pieces(cut.joint, 1000);
  const std::string text = vj::geometry_to_json(cut).dump();
  vj::ReachResult rr;
  for (auto _ : state) {
    const vj::GeometryFile g = vj::parse_geometry(text, "cut.json");
    const vj::Evaluation ev = vj::evaluate_exact(g.joint);
    rr = vj::reachable_rotation(g.joint, ev);
  }
  state.counters["hi_deg"] = rr.rotation_upper() / kDeg;
  state.counters["file_kB"] = static_cast<double>(text.size()) / 1e3;
}
BENCHMARK(BM_Full_A2_Collinear1000)->Unit(benchmark::kMillisecond);

// The full evaluation over the window -40:10 (issue 10 asks for within 2 times A.2's window).
void BM_Full_A2_Window_m40_10(benchmark::State& state) {
  vj::EvalOptions eo;
  eo.window = vj::Interval{-40.0, 10.0};
  vj::ReachResult rr;
  for (auto _ : state) {
    const vj::Evaluation ev = vj::evaluate_exact(a2_joint(), eo);
    rr = vj::reachable_rotation(a2_joint(), ev);
  }
  state.counters["hi_deg"] = rr.rotation_upper() / kDeg;
  state.counters["tight"] = rr.tight;
}
BENCHMARK(BM_Full_A2_Window_m40_10)->Unit(benchmark::kMillisecond);

// A.2 with 124 more contacts that never touch (issue 10 asks for within 3 times the 4-contact
// time): radius 0.01 on a 2 x 62 grid across the link's middle, |x| <= 0.25, |y| <= 0.05, at least
// 0.45 from every wall along the path. The answer must stay A.2's (hi_deg, err_deg).
const vj::Joint& a2_plus_idle() {
  static const vj::Joint j = [] {
    vj::Joint k = a2_joint();
    for (int row = 0; row < 2; ++row)
      for (int i = 0; i < 62; ++i)
        k.contacts.push_back({"idle" + std::to_string(row * 62 + i), {-0.25 + 0.5 * i / 61.0, row == 0 ? -0.05 : 0.05}, vj::Circle{0.01}});
    return k;
  }();
  return j;
}
void BM_Full_A2_Plus124Idle(benchmark::State& state) {
  vj::ReachResult rr;
  double deg = 0.0;
  for (auto _ : state) {
    const vj::Evaluation ev = vj::evaluate_exact(a2_plus_idle());
    rr = vj::reachable_rotation(a2_plus_idle(), ev);
    deg = ev.max_rotation / kDeg;
  }
  state.counters["contacts"] = static_cast<double>(a2_plus_idle().contacts.size());
  state.counters["err_deg"] = deg - exact_deg();
  state.counters["hi_deg"] = rr.rotation_upper() / kDeg;
}
BENCHMARK(BM_Full_A2_Plus124Idle)->Unit(benchmark::kMillisecond);

// The same through evaluate_culled: the 124 left out once proved clear over the component.
void BM_Culled_A2_Plus124Idle(benchmark::State& state) {
  vj::CulledRun r;
  for (auto _ : state) r = vj::evaluate_culled(a2_plus_idle(), vj::EvalOptions{}, vj::ReachOptions{});
  state.counters["culled"] = r.culled;
  state.counters["used"] = static_cast<double>(r.used.size());
  state.counters["err_deg"] = r.slice.max_rotation / kDeg - exact_deg();
  state.counters["hi_deg"] = r.reach.rotation_upper() / kDeg;
}
BENCHMARK(BM_Culled_A2_Plus124Idle)->Unit(benchmark::kMillisecond);

// What `vjsynth eval` does by default (synth/io/eval_settings.hpp: the culled slice measure and
// reachable bracket, then the play probe), against the same without the probe: issue 27 asks
// that the probe cost at most a tenth of the evaluation it checks.
void eval_with_probe(benchmark::State& state, double probe, const vj::Joint& j) {
  vj::EvalSettings s;
  s.play_probe = probe;
  vj::EvalRun run;
  for (auto _ : state) run = vj::run_evaluation(j, s, vj::FieldStyle::cli);
  state.counters["probe_seconds_share"] = run.play_probe.checked ? run.play_probe.seconds / (run.slice.seconds + run.reach.seconds) : 0.0;
  state.counters["degenerate"] = run.play_probe.degenerate;
}
void BM_Eval_A2(benchmark::State& state) { eval_with_probe(state, 1e-9, a2_joint()); }
void BM_Eval_A2_NoProbe(benchmark::State& state) { eval_with_probe(state, 0.0, a2_joint()); }
void BM_Eval_A2_Plus124Idle(benchmark::State& state) { eval_with_probe(state, 1e-9, a2_plus_idle()); }
void BM_Eval_A2_Plus124Idle_NoProbe(benchmark::State& state) { eval_with_probe(state, 0.0, a2_plus_idle()); }
// The reference: the probe as it was, one more evaluation of the whole joint at full accuracy.
void eval_with_full_probe(benchmark::State& state, const vj::Joint& j) {
  vj::EvalSettings s;
  s.play_probe = 0.0;
  for (auto _ : state) {
    const vj::EvalRun run = vj::run_evaluation(j, s, vj::FieldStyle::cli);
    vj::EvalOptions eo = s.eval_options();
    eo.tol_rel += 1e-9;
    benchmark::DoNotOptimize(vj::evaluate_exact(j, eo).max_rotation - run.slice.max_rotation);
  }
}
void BM_Eval_A2_FullProbe(benchmark::State& state) { eval_with_full_probe(state, a2_joint()); }
void BM_Eval_A2_Plus124Idle_FullProbe(benchmark::State& state) { eval_with_full_probe(state, a2_plus_idle()); }
BENCHMARK(BM_Eval_A2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Eval_A2_FullProbe)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Eval_A2_Plus124Idle_FullProbe)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Eval_A2_NoProbe)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Eval_A2_Plus124Idle)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Eval_A2_Plus124Idle_NoProbe)->Unit(benchmark::kMillisecond);

// The grid at the thesis's resolution and window (A.2).
void BM_Grid_A2_300x300x200(benchmark::State& state) {
  double deg = 0.0;
  for (auto _ : state) deg = vj::evaluate_grid(a2_joint(), vj::GridOptions{}).max_rotation / kDeg;
  state.counters["max_rot_deg"] = deg;
  state.counters["err_deg"] = deg - exact_deg();
}
BENCHMARK(BM_Grid_A2_300x300x200)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  vj::bench::RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  auto e = rep.ms.find("BM_Exact_A2"), g = rep.ms.find("BM_Grid_A2_300x300x200/iterations:1");
  if (e != rep.ms.end() && g != rep.ms.end())
    std::printf("grid / exact time ratio: %.0f (exact %.3f ms, grid %.0f ms); exact answer %.6f deg\n",
                g->second / e->second, e->second, g->second, exact_deg());
  auto f = rep.ms.find("BM_Full_A2/1000");
  if (f != rep.ms.end() && g != rep.ms.end())
    std::printf("grid / full (slice + reachable bracket to 1e-3 deg) time ratio: %.0f (full %.3f ms)\n",
                g->second / f->second, f->second);
  for (const char* other : {"BM_Full_A2_Collinear1000", "BM_Full_A2_Window_m40_10", "BM_Full_A2_Plus124Idle", "BM_Culled_A2_Plus124Idle"}) {
    auto o = rep.ms.find(other);
    if (f != rep.ms.end() && o != rep.ms.end())
      std::printf("%s / BM_Full_A2/1000 time ratio: %.2f\n", other, o->second / f->second);
  }
  for (const char* with : {"BM_Eval_A2", "BM_Eval_A2_Plus124Idle"}) {
    auto a = rep.ms.find(with), b = rep.ms.find(std::string(with) + "_NoProbe");
    if (a != rep.ms.end() && b != rep.ms.end())
      std::printf("%s: with the play probe / without time ratio: %.3f (%.3f ms / %.3f ms)\n", with, a->second / b->second, a->second,
                  b->second);
    auto c = rep.ms.find(std::string(with) + "_FullProbe");
    if (c != rep.ms.end() && b != rep.ms.end())
      std::printf("%s: with the full-accuracy probe of the whole joint (the probe before issue 27) / without: %.3f\n", with,
                  c->second / b->second);
  }
  benchmark::Shutdown();
  return 0;
}
