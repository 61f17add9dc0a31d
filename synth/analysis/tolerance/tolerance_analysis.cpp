#include "synth/analysis/tolerance/tolerance_analysis.hpp"

#include <cmath>
#include <cstdio>

#include "geometry/angles.hpp"
#include "synth/analysis/tolerance/tolerance_report.hpp"
#include "synth/io/input_error.hpp"

namespace vj {

std::vector<std::string> plan_tolerance_study(const AnalysisInput& in, TolerancePlan& plan) {
  std::vector<std::string> problems = in.eval.problems(in.style);
  if (in.geometry == nullptr) return {in.request_path + ": no joint to study"};
  JsonCheck ck;
  plan.request = parse_tolerance_request(in.request, in.request_path, ck);
  problems.insert(problems.end(), ck.problems.begin(), ck.problems.end());
  plan.nominal = in.geometry->joint;
  plan.nominal.wall_index.reset();
  plan.options = in.eval.eval_options();
  plan.nominal.window = resolve_window(plan.nominal, plan.options.window, nullptr);
  plan.options.window.reset();
  plan.parameters = tolerance_parameters(plan.nominal);
  if (ck.problems.empty()) {
    const std::vector<std::string> b = assign_bands(plan.parameters, plan.request, plan.nominal,
                                                    in.geometry->length_unit, in.request_path);
    problems.insert(problems.end(), b.begin(), b.end());
  }
  return problems;
}

namespace {

class ToleranceAnalysis final : public Analysis {
 public:
  std::string name() const override { return "tolerance"; }
  std::string spec_key() const override { return "tolerances"; }
  std::string description() const override {
    return "the joint as made: worst case, Monte-Carlo distribution and sensitivities over its tolerance bands (docs/tolerance.md)";
  }
  std::vector<std::string> problems(const AnalysisInput& in) const override {
    TolerancePlan plan;
    return plan_tolerance_study(in, plan);
  }
  bool rates_designs(const AnalysisInput& in) const override {
    JsonCheck ck;
    return parse_tolerance_request(in.request, in.request_path, ck).rates_designs() && ck.problems.empty();
  }
  bool replaces_objective(const AnalysisInput& in) const override {
    JsonCheck ck;
    return parse_tolerance_request(in.request, in.request_path, ck).objective != "nominal" && ck.problems.empty();
  }
  std::optional<AsMadeRating> rate_as_made(const AnalysisInput& in) const override {
    TolerancePlan plan;
    if (!plan_tolerance_study(in, plan).empty() || !plan.request.rates_designs()) return std::nullopt;
    const ToleranceRequest& r = plan.request;
    const DesignRating d = rate_design(plan.nominal, plan.parameters, r, plan.options, in.threads);
    AsMadeRating a;
    const std::string parts = " (" + std::to_string(d.parts) + " parts)";
    if (r.objective != "nominal") {
      a.replaces_objective = true;
      a.value = r.objective == "p95" ? d.p95 : d.worst;
      a.objective_name = r.objective + " rotation as made" + parts;
    }
    if (r.never_blocked)
      a.requirements.push_back({"as made: never blocked" + parts, d.blocked == 0, static_cast<double>(d.blocked) / d.parts});
    if (r.never_escapes)
      a.requirements.push_back({"as made: never escapes" + parts, d.escapes == 0, static_cast<double>(d.escapes) / d.parts});
    return a;
  }
  std::vector<std::string> output_files(const AnalysisInput& in) const override {
    if (in.keep_samples) return {"tolerance_samples.csv", "tolerance_worst.json"};
    return {"tolerance_worst.json"};
  }
  AnalysisReport run(const AnalysisInput& in) const override {
    TolerancePlan plan;
    if (auto p = plan_tolerance_study(in, plan); !p.empty()) throw InputError(p);
    const std::string unit = in.geometry->length_unit;
    const ToleranceStudy st =
        run_tolerance_study(plan.nominal, plan.parameters, plan.request, plan.options, in.threads, in.keep_samples);
    AnalysisReport rep;
    rep.analysis = name();
    rep.document = tolerance_json(st, plan.request, unit);
    rep.summary = tolerance_summary(st, plan.request, unit_words(*in.geometry));
    const MonteCarlo& mc = st.monte_carlo;
    if (!st.worst_rotation.measure.blocked)
      rep.headlines.push_back({"worst_rotation_found_deg", "worst rotation found as made", "deg",
                               st.worst_rotation.measure.rotation * kRadToDeg});
    if (!mc.rotation.empty())
      rep.headlines.push_back({"p95_rotation_deg", "p95 rotation as made", "deg", percentile(mc.rotation, 0.95) * kRadToDeg});
    if (mc.samples > 0) {
      rep.headlines.push_back({"blocked_percent", "parts that bind", "%", 100.0 * mc.blocked / mc.samples});
      rep.headlines.push_back({"escape_percent", "parts that escape", "%", 100.0 * mc.escapes / mc.samples});
    }
    BarChart sens{"Rotation change at the ends of each band (the ten largest; a bar at its cap blocks or escapes)", "deg", {}, {}};
    double cap = 0.0;
    for (const Sensitivity& s : st.sensitivities)
      if (!std::isinf(s.effect_rotation)) cap = std::max(cap, s.effect_rotation * kRadToDeg);
    for (const Sensitivity& s : st.sensitivities) {
      if (sens.labels.size() >= 10) break;
      const ToleranceParameter& p = st.parameters[s.parameter];
      char b[96];
      std::snprintf(b, sizeof b, "%s +-%.4g %s", p.name.c_str(), shown_value(p, p.band), shown_unit(p, unit).c_str());
      sens.labels.push_back(b);
      sens.values.push_back(std::isinf(s.effect_rotation) ? cap : s.effect_rotation * kRadToDeg);
    }
    rep.charts.push_back(sens);
    if (rep.document["monte_carlo"].contains("histogram")) {
      const auto& h = rep.document["monte_carlo"]["histogram"];
      BarChart hist{"Monte Carlo: how many parts turn how far (the " + std::to_string(mc.rotation.size()) +
                        " that neither bind nor escape), by the middle of each bin",
                    "", {}, {}};
      const double lo = h["lo"].get<double>(), hi = h["hi"].get<double>();
      const auto counts = h["counts"].get<std::vector<int>>();
      for (std::size_t k = 0; k < counts.size(); ++k) {
        char b[64];
        std::snprintf(b, sizeof b, "%.4f deg", lo + (hi - lo) * (k + 0.5) / counts.size());
        hist.labels.push_back(b);
        hist.values.push_back(counts[k]);
      }
      rep.charts.push_back(hist);
    }
    if (in.keep_samples) rep.files.push_back({"tolerance_samples.csv", tolerance_samples_csv(st, unit)});
    GeometryFile worst = *in.geometry;
    worst.joint = perturbed_joint(plan.nominal, st.parameters, st.worst_rotation.deviation);
    worst.generator = {{"type", "tolerance worst case found"},
                       {"source", "vjsynth tolerance: the nominal joint with the deviations in tolerance.json's worst_case.rotation"}};
    rep.files.push_back({"tolerance_worst.json", geometry_to_json(worst).dump(2) + "\n"});
    return rep;
  }
};

}  // namespace

std::unique_ptr<Analysis> make_tolerance_analysis() { return std::make_unique<ToleranceAnalysis>(); }

}  // namespace vj
