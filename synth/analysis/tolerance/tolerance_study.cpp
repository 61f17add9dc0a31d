#include "synth/analysis/tolerance/tolerance_study.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "objectives/worker_threads.hpp"
#include "synth/optimize/optimizer.hpp"

namespace vj {

PartMeasure measure_part(const Joint& j, const EvalOptions& opt) {
  const Evaluation ev = evaluate_exact(j, opt);
  PartMeasure m;
  m.blocked = ev.blocked;
  if (m.blocked) return m;
  m.escapes = ev.rotation_unbounded || ev.translation_unbounded;
  m.rotation = ev.rotation_unbounded ? ev.psi_limit : ev.max_rotation;
  m.translation = ev.translation_unbounded ? 0.0 : ev.max_translation;
  return m;
}

namespace {

std::uint64_t splitmix64(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
// A double in (0, 1): 53 random bits, never 0.
double unit_open(std::uint64_t& s) { return (static_cast<double>(splitmix64(s) >> 11) + 0.5) * 0x1.0p-53; }

bool measurable(const PartMeasure& m) { return !m.blocked && !m.escapes; }

SideValue side(const Joint& nominal, const std::vector<ToleranceParameter>& p, std::size_t i, double d,
               const PartMeasure& at0, const EvalOptions& opt) {
  std::vector<double> dev(p.size(), 0.0);
  dev[i] = d;
  SideValue s;
  s.at = measure_part(perturbed_joint(nominal, p, dev), opt);
  if (measurable(s.at) && measurable(at0)) {
    s.slope_rotation = (s.at.rotation - at0.rotation) / d;
    s.slope_translation = (s.at.translation - at0.translation) / d;
  }
  return s;
}

// The change a side makes, for ranking: a side that blocks or escapes counts as infinite.
double change(const PartMeasure& m, const PartMeasure& at0, bool rotation) {
  if (!measurable(m) || !measurable(at0)) return INFINITY;
  return std::fabs(rotation ? m.rotation - at0.rotation : m.translation - at0.translation);
}

// The largest rotation (rotation == true) or translation over the box, from `start`.
WorstCase search_worst(const Joint& nominal, const std::vector<ToleranceParameter>& p, const std::vector<double>& start,
                       const ToleranceRequest& r, const EvalOptions& opt, bool rotation, bool& blocked_found,
                       bool& escape_found, long long& evaluations) {
  WorstCase w;
  w.deviation = start;
  w.measure = measure_part(perturbed_joint(nominal, p, start), opt);
  ++evaluations;
  blocked_found |= w.measure.blocked;
  escape_found |= w.measure.escapes;
  w.evaluations = 1;
  w.termination = "the corner only";
  auto worse = [&](const PartMeasure& a, const PartMeasure& b) {  // a worse than b
    if (a.blocked != b.blocked) return !a.blocked;
    if (a.escapes != b.escapes) return a.escapes;
    return rotation ? a.rotation > b.rotation : a.translation > b.translation;
  };
  // Only the parameters with a band are searched.
  std::vector<std::size_t> free;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i].band > 0.0) free.push_back(i);
  if (free.empty() || r.worst_case_evaluations <= 1) return w;
  OptimizationProblem prob;
  for (std::size_t i : free) {
    prob.lower.push_back(-p[i].band);
    prob.upper.push_back(p[i].band);
  }
  prob.rate = [&](const std::vector<double>& x) {
    std::vector<double> dev(p.size(), 0.0);
    for (std::size_t k = 0; k < free.size(); ++k) dev[free[k]] = std::clamp(x[k], -p[free[k]].band, p[free[k]].band);
    const PartMeasure m = measure_part(perturbed_joint(nominal, p, dev), opt);
    ++evaluations;
    ++w.evaluations;
    blocked_found |= m.blocked;
    escape_found |= m.escapes;
    if (worse(m, w.measure)) {
      w.measure = m;
      w.deviation = dev;
    }
    Trial t;
    if (m.blocked) t.violation = 1.0;
    else t.value = m.escapes ? -1e9 : -(rotation ? m.rotation : m.translation);
    return t;
  };
  std::vector<double> x0;
  for (std::size_t i : free) x0.push_back(start[i]);
  const Strategy s = make_strategy(r.worst_case_algorithm);
  const int budget = r.worst_case_evaluations - 1;
  const int global_budget = s.global ? static_cast<int>(budget * s.global_share) : 0;
  std::vector<double> best = x0;
  if (s.global && global_budget > 0) {
    const OptimizerSummary g = s.global->minimize(prob, x0, {global_budget, 1e-4, r.seed});
    if (!g.x.empty()) best = g.x;
    w.termination = termination_name(g.termination);
  }
  if (budget - global_budget > 0) {
    const OptimizerSummary l = s.local->minimize(prob, best, {budget - global_budget, 1e-6, r.seed});
    w.termination = termination_name(l.termination);
  }
  return w;
}

}  // namespace

std::vector<double> sample_deviations(const std::vector<ToleranceParameter>& p, const ToleranceRequest& r, std::uint64_t i) {
  std::uint64_t s = (static_cast<std::uint64_t>(r.seed) << 32) ^ (i * 0xd1b54a32d192ed03ULL);
  splitmix64(s);
  std::vector<double> d(p.size(), 0.0);
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double u = unit_open(s), v = unit_open(s);  // two draws per parameter either way
    if (p[k].band == 0.0) continue;
    if (r.distribution == "normal")
      d[k] = p[k].band / r.sigmas_per_band * std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * kPi * v);
    else
      d[k] = p[k].band * (2.0 * u - 1.0);
  }
  return d;
}

MonteCarlo monte_carlo(const Joint& nominal, const std::vector<ToleranceParameter>& p, const ToleranceRequest& r,
                       const EvalOptions& opt, std::uint64_t first, int count, int threads, bool keep_deviations) {
  MonteCarlo mc;
  mc.samples = std::max(count, 0);
  mc.parts.resize(mc.samples);
  if (keep_deviations) mc.deviations.resize(mc.samples);
  const int n_threads = std::max(1, std::min(threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency()),
                                             std::max(mc.samples, 1)));
  std::atomic<int> next{0};
  auto work = [&] {
    for (int i = next++; i < mc.samples; i = next++) {
      std::vector<double> d = sample_deviations(p, r, first + static_cast<std::uint64_t>(i));
      mc.parts[i] = measure_part(perturbed_joint(nominal, p, d), opt);
      if (keep_deviations) mc.deviations[i] = std::move(d);
    }
  };
  run_on_threads(n_threads, "Monte-Carlo", work, [&] { next = mc.samples; });
  for (const PartMeasure& m : mc.parts) {
    mc.blocked += m.blocked;
    mc.escapes += !m.blocked && m.escapes;
    if (measurable(m)) {
      mc.rotation.push_back(m.rotation);
      mc.translation.push_back(m.translation);
    }
  }
  std::sort(mc.rotation.begin(), mc.rotation.end());
  std::sort(mc.translation.begin(), mc.translation.end());
  return mc;
}

DesignRating rate_design(const Joint& nominal, const std::vector<ToleranceParameter>& p, const ToleranceRequest& r,
                         const EvalOptions& opt, int threads) {
  DesignRating d;
  const MonteCarlo mc = monte_carlo(nominal, p, r, opt, 0, r.rating_samples, threads, false);
  d.parts = mc.samples;
  d.blocked = mc.blocked;
  d.escapes = mc.escapes;
  std::vector<double> rot;
  for (const PartMeasure& m : mc.parts)
    if (!m.blocked) rot.push_back(m.rotation);  // an escaping part at the limit
  std::sort(rot.begin(), rot.end());
  d.p95 = rot.empty() ? opt.psi_limit : percentile(rot, 0.95);
  d.worst = rot.empty() ? opt.psi_limit : rot.back();
  if (r.objective == "worst") {
    // The corner the band ends point to: each parameter at the end that turns the link more.
    const PartMeasure at0 = measure_part(nominal, opt);
    std::vector<double> corner(p.size(), 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p[i].band == 0.0) continue;
      const SideValue hi = side(nominal, p, i, p[i].band, at0, opt), lo = side(nominal, p, i, -p[i].band, at0, opt);
      const double up = hi.at.blocked ? -1.0 : lo.at.blocked ? 1.0 : hi.at.rotation - lo.at.rotation;
      corner[i] = up > 0.0 ? p[i].band : up < 0.0 ? -p[i].band : 0.0;
    }
    const PartMeasure c = measure_part(perturbed_joint(nominal, p, corner), opt);
    ++d.parts;
    if (c.blocked) ++d.blocked;
    else {
      d.escapes += c.escapes;
      d.worst = std::max(rot.empty() ? 0.0 : d.worst, c.rotation);
    }
  }
  return d;
}

double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  // numpy's linear rule to the last bit (its _lerp), so a study summed up from shards in numpy
  // gives the very numbers tolerance.json does.
  const double t = pos - static_cast<double>(lo), a = sorted[lo], b = sorted[hi];
  return t >= 0.5 ? b - (b - a) * (1.0 - t) : a + (b - a) * t;
}

ToleranceStudy run_tolerance_study(const Joint& nominal, std::vector<ToleranceParameter> p, const ToleranceRequest& r,
                                   const EvalOptions& opt, int threads, bool keep_deviations) {
  const auto t0 = std::chrono::steady_clock::now();
  ToleranceStudy st;
  st.parameters = std::move(p);
  const std::vector<ToleranceParameter>& P = st.parameters;
  st.nominal = measure_part(nominal, opt);
  st.evaluations = 1;
  // Sensitivities: four parts per parameter with a band, on the threads.
  std::vector<std::size_t> banded;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P[i].band > 0.0) banded.push_back(i);
  st.sensitivities.resize(banded.size());
  {
    std::atomic<std::size_t> next{0};
    auto work = [&] {
      for (std::size_t k = next++; k < banded.size(); k = next++) {
        const std::size_t i = banded[k];
        const double b = P[i].band;
        Sensitivity& s = st.sensitivities[k];
        s.parameter = i;
        s.local_plus = side(nominal, P, i, b / 100.0, st.nominal, opt);
        s.local_minus = side(nominal, P, i, -b / 100.0, st.nominal, opt);
        s.end_plus = side(nominal, P, i, b, st.nominal, opt);
        s.end_minus = side(nominal, P, i, -b, st.nominal, opt);
        const double f = s.local_plus.slope_rotation, g = s.local_minus.slope_rotation;
        s.kink = measurable(s.local_plus.at) && measurable(s.local_minus.at) &&
                 std::fabs(f - g) > 0.1 * std::max(std::fabs(f), std::fabs(g)) && std::fabs(f - g) * b > 1e-6;
        s.effect_rotation = std::max(change(s.end_plus.at, st.nominal, true), change(s.end_minus.at, st.nominal, true));
        s.effect_translation =
            std::max(change(s.end_plus.at, st.nominal, false), change(s.end_minus.at, st.nominal, false));
      }
    };
    const int n = std::max(1, threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency()));
    run_on_threads(n, "sensitivity", work, [&] { next = banded.size(); });
  }
  st.evaluations += 4 * static_cast<long long>(banded.size());
  const auto t1 = std::chrono::steady_clock::now();
  st.seconds_sensitivities = std::chrono::duration<double>(t1 - t0).count();
  for (const Sensitivity& s : st.sensitivities)
    for (const SideValue* v : {&s.local_plus, &s.local_minus, &s.end_plus, &s.end_minus}) {
      st.blocked_found |= v->at.blocked;
      st.escape_found |= v->at.escapes;
    }
  // The corners the band ends point to: each parameter at the end that raised the measure more.
  auto corner = [&](bool rotation) {
    std::vector<double> c(P.size(), 0.0);
    for (const Sensitivity& s : st.sensitivities) {
      const PartMeasure &hi = s.end_plus.at, &lo = s.end_minus.at;
      double up = 0.0;
      if (measurable(hi) && measurable(lo)) up = rotation ? hi.rotation - lo.rotation : hi.translation - lo.translation;
      else if (measurable(hi)) up = 1.0;  // the other end blocks or escapes: stay on this side
      else if (measurable(lo)) up = -1.0;
      c[s.parameter] = up > 0.0 ? P[s.parameter].band : up < 0.0 ? -P[s.parameter].band : 0.0;
    }
    return c;
  };
  // The two searches are sequential each, so they run side by side.
  bool blocked2 = false, escape2 = false;
  long long evaluations2 = 0;
  const std::vector<double> corner_r = corner(true), corner_t = corner(false);
  std::atomic<int> search{0};
  run_on_threads(
      2, "worst-case search",
      [&] {
        for (int k; (k = search++) < 2;) {
          if (k == 0)
            st.worst_rotation = search_worst(nominal, P, corner_r, r, opt, true, st.blocked_found, st.escape_found, st.evaluations);
          else
            st.worst_translation = search_worst(nominal, P, corner_t, r, opt, false, blocked2, escape2, evaluations2);
        }
      },
      [&] { search = 2; });
  st.blocked_found |= blocked2;
  st.escape_found |= escape2;
  st.evaluations += evaluations2;
  // Each search's part counts for the other measure too: the worst found is over every part.
  auto worse_for = [](const PartMeasure& a, const PartMeasure& b, bool rotation) {
    if (a.blocked) return false;
    if (b.blocked) return true;
    if (a.escapes != b.escapes) return a.escapes;
    return rotation ? a.rotation > b.rotation : a.translation > b.translation;
  };
  const WorstCase by_rotation = st.worst_rotation, by_translation = st.worst_translation;
  if (worse_for(by_translation.measure, by_rotation.measure, true)) {
    st.worst_rotation.measure = by_translation.measure;
    st.worst_rotation.deviation = by_translation.deviation;
  }
  if (worse_for(by_rotation.measure, by_translation.measure, false)) {
    st.worst_translation.measure = by_rotation.measure;
    st.worst_translation.deviation = by_rotation.deviation;
  }
  const auto t2 = std::chrono::steady_clock::now();
  st.seconds_worst_case = std::chrono::duration<double>(t2 - t1).count();
  st.monte_carlo = monte_carlo(nominal, P, r, opt, 0, r.samples, threads, keep_deviations);
  st.evaluations += st.monte_carlo.samples;
  st.blocked_found |= st.monte_carlo.blocked > 0;
  // A sample worse than the searches found is the worst found (its deviations drawn again: sample
  // i depends on (seed, i) alone).
  for (int i = 0; i < st.monte_carlo.samples; ++i) {
    const PartMeasure& m = st.monte_carlo.parts[i];
    if (m.blocked) continue;
    for (auto [w, rotation] : {std::pair{&st.worst_rotation, true}, {&st.worst_translation, false}}) {
      if (worse_for(m, w->measure, rotation)) {
        w->measure = m;
        w->deviation = sample_deviations(P, r, static_cast<std::uint64_t>(i));
        w->from_sample = i;
      }
    }
  }
  st.escape_found |= st.monte_carlo.escapes > 0;
  std::stable_sort(st.sensitivities.begin(), st.sensitivities.end(), [](const Sensitivity& a, const Sensitivity& b) {
    return a.effect_rotation > b.effect_rotation;
  });
  const auto t3 = std::chrono::steady_clock::now();
  st.seconds_monte_carlo = std::chrono::duration<double>(t3 - t2).count();
  st.seconds = std::chrono::duration<double>(t3 - t0).count();
  return st;
}

}  // namespace vj
