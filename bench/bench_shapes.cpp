// Contacts that are not circles (issue 24, item 7): the A.2 joint's four pins (radius 0.1) replaced
// by regular n-gons of circumradius 0.002 rounded by 0.098 (each within the pin's circle, so the
// joint and its motion stay nearly A.2's, and only the shape's vertex count changes), against A.2
// itself, in one run: the slice measure, and the full evaluation (slice measure and reachable
// bracket to 1e-3 deg), and synthesis with each family's pins against circular ones. The closing
// lines give each n-gon's time as a ratio to the circles' and to n (the aim: about n), and
// each family's synthesis time as a ratio to the circles' (the aim: within 3).
//   ./build/bench/vj_bench_shapes
#include <benchmark/benchmark.h>

#include "bench/ratio_reporter.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "geometry/angles.hpp"
#include "objectives/evaluate.hpp"
#include "objectives/reachable.hpp"
#include "synth/joints/p2p2.hpp"
#include "synth/search/synthesize.hpp"
#include "synth/spec_file/read_spec.hpp"

namespace {

// n = 0: A.2's circles; n >= 1: regular n-gons of circumradius 0.002 rounded by 0.098 (one vertex:
// a circle of 0.098 about a point 0.002 off the center).
vj::Joint shaped_a2(int n) {
  vj::Joint j = vj::make_p2p2(vj::a2_params()).joint;
  for (vj::Contact& c : j.contacts) {
    if (n == 0) continue;
    vj::RoundedPolygon p{{}, 0.098};
    for (int k = 0; k < n; ++k) p.polygon.push_back({0.002 * std::cos(2.0 * vj::kPi * k / n + 0.3), 0.002 * std::sin(2.0 * vj::kPi * k / n + 0.3)});
    c.shape = p;
  }
  return j;
}

void slice(benchmark::State& state) {
  const vj::Joint j = shaped_a2(static_cast<int>(state.range(0)));
  double deg = 0.0;
  for (auto _ : state) deg = vj::evaluate_exact(j).max_rotation / vj::kDegToRad;
  state.counters["slice_deg"] = deg;
}
void full(benchmark::State& state) {
  const vj::Joint j = shaped_a2(static_cast<int>(state.range(0)));
  vj::ReachResult rr;
  for (auto _ : state) {
    const vj::Evaluation ev = vj::evaluate_exact(j);
    rr = vj::reachable_rotation(j, ev);
  }
  state.counters["lo_deg"] = rr.rotation() / vj::kDegToRad;
  state.counters["hi_deg"] = rr.rotation_upper() / vj::kDegToRad;
  state.counters["tight"] = rr.tight;
}
// Synthesis on the default spec, P2P2 alone, its budget, with every pin of one family (sizes 0.5 to
// 6 mm searched): "circle" is the reference. The aim: within 3 times the circles.
void synthesis(benchmark::State& state, const char* kind) {
  vj::Spec spec = vj::read_spec_file(VJ_SPECS "/default.json");
  spec.types = {"P2P2"};
  if (std::string(kind) != "circle") spec.contact_shape = vj::ContactShapeSpec{kind, {0.5, 6.0}, 0.0, {}};
  double deg = 0.0;
  for (auto _ : state) deg = vj::synthesize(spec, "P2P2").objective / vj::kDegToRad;
  state.counters["objective_deg"] = deg;
}
BENCHMARK_CAPTURE(synthesis, circle, "circle")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(synthesis, capsule, "capsule")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(synthesis, triangle, "triangle")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(synthesis, square, "square")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(synthesis, crescent, "crescent")->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK(slice)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->Arg(6)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(full)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->Arg(6)->Arg(8)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  vj::bench::RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  for (const char* what : {"slice", "full"}) {
    const auto base = rep.ms.find(std::string(what) + "/0");
    if (base == rep.ms.end()) continue;
    for (int n : {1, 2, 3, 4, 6, 8}) {
      const auto it = rep.ms.find(std::string(what) + "/" + std::to_string(n));
      if (it == rep.ms.end()) continue;
      const double ratio = it->second / base->second;
      std::printf("%s, %d-gon / circles time ratio: %.2f (%.2f n)\n", what, n, ratio, ratio / n);
    }
  }
  const auto circles = rep.ms.find("synthesis/circle/iterations:1");
  for (const char* kind : {"capsule", "triangle", "square", "crescent"}) {
    const auto it = rep.ms.find(std::string("synthesis/") + kind + "/iterations:1");
    if (circles != rep.ms.end() && it != rep.ms.end())
      std::printf("synthesis, %s pins / circles time ratio: %.2f\n", kind, it->second / circles->second);
  }
  benchmark::Shutdown();
  return 0;
}
