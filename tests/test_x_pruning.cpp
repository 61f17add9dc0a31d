// Issue 26, item 4 (in part): the slice measure's samples pruned by a bound (objectives/x_pruning.hpp).
// The bound's claim is checked against the columns themselves; the branch and bound against a
// function whose maximum is known; the pruned evaluation against the full one on detailed profiles.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/contact_shape.hpp"
#include "objectives/evaluate.hpp"
#include "objectives/rotation_extent.hpp"
#include "objectives/x_pruning.hpp"
#include "synth/joints/registry.hpp"
#include "detailed_profiles.hpp"

using namespace vj;

namespace {

// psi_plus and -psi_minus at x, each accurate to eo.psi_tol.
std::pair<double, double> column_extent(const Joint& j, double x, const ExtentOptions& eo) {
  const std::vector<Interval> start = desired_intervals(j, x, eo.slice);
  if (start.empty()) return {0.0, 0.0};
  return {rotation_extent(j, x, start, +1, eo).psi, -rotation_extent(j, x, start, -1, eo).psi};
}

JointParams params(double theta_deg, double clearance) {
  JointParams p;
  p.theta = theta_deg * kPi / 180.0;
  p.radius = 0.1;
  p.clearance = clearance;
  return p;
}

// A thin wavy wall far above the joint (y = 8), where no contact goes: many corner events.
Joint with_far_wall(Joint j) {
  Wall far{{}, false};
  for (int k = 0; k < 3000; ++k) far.points.push_back({-3.0 + 6.0 * k / 2999, 8.0 + 0.001 * std::sin(k)});
  j.walls.push_back(far);
  return j;
}

}  // namespace

// The proof's claim: every column within h of m turns no further than the joint with every
// contact shrunk by h turns at m (plus the columns' accuracy): `shrunk_column`, the bound the
// evaluator prunes with. Random gaps over two detailed profiles (a wavy channel wall, fillets as
// chords) with play and without. Without the shrink it fails: the same m unshrunk is exceeded
// (counted here; and checked by taking the shrink out of shrunk_column).
TEST(XPruning, TheShrunkColumnAtAGapsMiddleBoundsEveryColumnInIt) {
  std::mt19937 rng(26);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int exceeded_unshrunk = 0, checked = 0;
  for (const bool play : {false, true}) {
    for (Joint j : {vj::test::wavy_a2(110), vj::test::filleted_a2(0.05, 1e-4)}) {
      if (play)
        for (Contact& c : j.contacts) c.shape = Circle{0.095};
      ExtentOptions eo;
      eo.slice.tol = kTouchingTolRel * joint_scale(j);
      eo.psi_tol = 1e-7;
      for (int t = 0; t < 40; ++t) {
        const double m = -0.3 + 0.4 * unit(rng), h = std::pow(10.0, -3.5 + 2.0 * unit(rng));
        Joint scratch = j;
        long long work = 0;
        const std::optional<ColumnValue> bound = shrunk_column(j, scratch, m, h, eo, false, work);
        if (!bound || !bound->bounded) continue;  // the shrunk link turns to the limit: no bound (the pruning then splits the gap)
        const auto [up_m, down_m] = column_extent(j, m, eo);
        for (int i = 0; i < 3; ++i) {
          const double x = m + h * (2.0 * unit(rng) - 1.0);
          const auto [up, down] = column_extent(j, x, eo);
          EXPECT_LE(std::max(up, down), bound->peak) << "m " << m << " h " << h << " x " << x;
          if (up > up_m + eo.psi_tol || down > down_m + eo.psi_tol) ++exceeded_unshrunk;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 300) << "most gaps have a bound";
  EXPECT_GT(exceeded_unshrunk, checked / 10) << "the unshrunk middle is no bound: the test must be able to tell";
}

// The branch and bound finds the maximum of a function with one narrow spike among many wiggles,
// skipping only gaps whose bound (the function's value at the middle plus its Lipschitz constant
// times the half width) is below the best sample; with the bound's width term taken out it
// skips the spike (checked).
TEST(XPruning, TheBranchAndBoundKeepsTheSampleAtTheMaximum) {
  auto f = [](double x) { return 0.05 * std::sin(50.0 * x) + std::max(0.0, 1.0 - 40.0 * std::fabs(x - 0.6180339)); };
  std::vector<double> xs;
  for (int k = 0; k < 5000; ++k) xs.push_back(-1.0 + 2.0 * k / 4999.0);
  std::size_t best = 0;
  for (std::size_t k = 0; k < xs.size(); ++k)
    if (f(xs[k]) > f(xs[best])) best = k;
  XPruning p;
  std::vector<char> seen(xs.size(), 0);
  p.column = [&](std::size_t k) {
    seen[k] = 1;
    return ColumnValue{f(xs[k]), 0.0, true};
  };
  const double lipschitz = 0.05 * 50.0 + 40.0;  // |f'| at most
  p.bound = [&](double m, double h, bool) -> std::optional<ColumnValue> { return ColumnValue{f(m) + lipschitz * h, 0.0, true}; };
  p.desired_shift = [](double, double) { return 0.0; };
  p.translation = false;
  const XPruningResult r = prune_samples(xs, p);
  EXPECT_TRUE(seen[best]) << "the maximum's sample has its column";
  EXPECT_GT(r.skipped_samples, xs.size() / 2) << "most samples are skipped";
  std::size_t evaluated = 0;
  for (char s : seen) evaluated += s;
  EXPECT_EQ(evaluated + r.skipped_samples, xs.size()) << "every sample is evaluated or skipped, once";
  for (const auto& [a, b] : r.skipped) {
    for (std::size_t k = 0; k < xs.size(); ++k)
      if (xs[k] > a && xs[k] < b) EXPECT_LT(f(xs[k]), f(xs[best]));
  }
  std::printf("[ %zu of %zu samples evaluated, %zu bounds ]\n", evaluated, xs.size(), r.bounds);
}

// The pruned evaluation gives the full one's answers on detailed profiles: the same peak, where,
// and the same largest translation, from fewer columns.
TEST(XPruning, APrunedEvaluationEqualsTheFullOne) {
  struct Case {
    const char* name;
    Joint joint;
    bool skips;  // the bounds skip samples here
  };
  const std::vector<Case> cases = {
      {"wavy channel wall, 110 points", vj::test::wavy_a2(110), true},
      {"wavy channel wall, 500 points", vj::test::wavy_a2(500), true},
      {"wavy channel wall, 500 points, play", [] {
         Joint j = vj::test::wavy_a2(500);
         for (Contact& c : j.contacts) c.shape = Circle{0.095};
         return j;
       }(), true},
      {"fillets as chords within 1e-6", vj::test::filleted_a2(0.01, 1e-6), true},
      {"4,000 points far from the pins", vj::test::a2_with_far_detail(4000), true},
      // The translation peaks away from the rotation, and close to its largest along much of the
      // window: its rule keeps every sample (with the rule taken out of prune_samples it reads
      // 0.0183503 for 0.0202971: checked), and the bounds stop after 64 that skip nothing.
      {"P1P1 v3 at 60 deg, a far thin wall of 3,000 points", with_far_wall(make_joint("P1P1", 3, params(60.0, 0.0)).joint), false},
  };
  long long pruned_work = 0, full_work = 0;
  for (const Case& c : cases) {
    EvalOptions full_o, pruned_o;
    full_o.prune_samples = false;
    const Evaluation full = evaluate_exact(c.joint, full_o), pruned = evaluate_exact(c.joint, pruned_o);
    if (c.skips) EXPECT_GT(pruned.samples_skipped, 0u) << c.name;
    EXPECT_NEAR(pruned.max_rotation, full.max_rotation, 1e-9) << c.name;
    EXPECT_NEAR(pruned.argmax_x, full.argmax_x, 1e-6) << c.name;
    EXPECT_NEAR(pruned.max_translation, full.max_translation, 1e-9) << c.name;
    EXPECT_LE(pruned.work, 1.05 * full.work) << c.name << ": the bounds cost little where they skip little";
    if (c.skips) {
      pruned_work += pruned.work;
      full_work += full.work;
    }
    std::printf("[ %s: %.10f rad, %.10f from %lld slices (%zu samples skipped, %zu bounds), full %.10f rad, %.10f from %lld ]\n", c.name,
                pruned.max_rotation, pruned.max_translation, pruned.work, pruned.samples_skipped, pruned.sample_bounds, full.max_rotation,
                full.max_translation, full.work);
  }
  EXPECT_LT(pruned_work, full_work / 3) << "over the profiles with skips the pruning saves most of the slices";
}
