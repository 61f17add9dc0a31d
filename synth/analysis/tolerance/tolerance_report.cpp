#include "synth/analysis/tolerance/tolerance_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "geometry/angles.hpp"
#include "synth/io/number_text.hpp"

namespace vj {

using nlohmann::json;

double shown_value(const ToleranceParameter& p, double v) { return p.kind == ToleranceKind::angle ? v * kRadToDeg : v; }

std::string shown_unit(const ToleranceParameter& p, const std::string& length_unit) {
  if (p.kind == ToleranceKind::angle) return "deg";
  return length_unit.empty() ? "joint units" : length_unit;
}

namespace {

json part_json(const PartMeasure& m) {
  json j;
  j["blocked"] = m.blocked;
  j["escapes"] = m.escapes;
  j["max_undesired_rotation_deg"] = m.blocked ? json(nullptr) : json(m.rotation * kRadToDeg);
  j["max_undesired_translation"] = m.blocked || m.escapes ? json(nullptr) : json(m.translation);
  return j;
}

json slope(const SideValue& s, bool rotation) {
  if (s.at.blocked || s.at.escapes) return nullptr;
  return rotation ? s.slope_rotation * kRadToDeg : s.slope_translation;
}

// Taken over the values in the unit shown (degrees), so that numpy over the samples' CSV or
// Python rows gives these numbers to the last bit.
json stats(const std::vector<double>& sorted, double k) {
  json j;
  if (sorted.empty()) return nullptr;
  std::vector<double> v;
  for (double x : sorted) v.push_back(x * k);
  double sum = 0.0;
  for (double x : v) sum += x;
  j["mean"] = sum / static_cast<double>(v.size());
  for (auto [name, q] : {std::pair{"p50", 0.5}, {"p90", 0.9}, {"p95", 0.95}, {"p99", 0.99}}) j[name] = percentile(v, q);
  j["max"] = v.back();
  return j;
}

json worst_json(const WorstCase& w, const std::vector<ToleranceParameter>& p) {
  json j = part_json(w.measure);
  j["kind"] = "found: a lower bound on the worst case over the tolerance box, not a certified bound";
  j["evaluations"] = w.evaluations;
  j["termination"] = w.termination;
  j["from_sample"] = w.from_sample >= 0 ? json(w.from_sample) : json(nullptr);
  json d = json::object();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i].band > 0.0) d[p[i].name] = shown_value(p[i], w.deviation[i]);
  j["deviations"] = d;
  return j;
}

}  // namespace

json tolerance_json(const ToleranceStudy& st, const ToleranceRequest& r, const std::string& length_unit) {
  json doc;
  doc["analysis"] = "tolerance";
  doc["units"] = {{"length", length_unit.empty() ? json(nullptr) : json(length_unit)}, {"angle", "deg"}};
  json req;
  req["class"] = r.iso_class.empty() ? json(nullptr) : json(r.iso_class);
  req["distribution"] = r.distribution;
  if (r.distribution == "normal") req["sigmas_per_band"] = r.sigmas_per_band;
  req["samples"] = r.samples;
  req["seed"] = r.seed;
  req["worst_case_evaluations"] = r.worst_case_evaluations;
  req["worst_case_algorithm"] = r.worst_case_algorithm;
  doc["request"] = req;
  doc["nominal"] = part_json(st.nominal);
  json params = json::array();
  for (const ToleranceParameter& p : st.parameters)
    params.push_back({{"name", p.name}, {"kind", kind_name(p.kind)}, {"unit", shown_unit(p, length_unit)},
                      {"nominal", shown_value(p, p.nominal)}, {"band", shown_value(p, p.band)},
                      {"band_from", p.band_from.empty() ? json(nullptr) : json(p.band_from)},
                      {"size", p.size}});
  doc["parameters"] = params;
  json sens = json::array();
  for (const Sensitivity& s : st.sensitivities) {
    const ToleranceParameter& p = st.parameters[s.parameter];
    json e;
    e["name"] = p.name;
    e["unit"] = shown_unit(p, length_unit);
    e["band"] = shown_value(p, p.band);
    const double per = p.kind == ToleranceKind::angle ? kDegToRad : 1.0;  // slopes per degree for an angle
    auto scaled = [&](json v) { return v.is_null() ? v : json(v.get<double>() * per); };
    e["rotation_deg_per_unit"] = {{"plus", scaled(slope(s.local_plus, true))}, {"minus", scaled(slope(s.local_minus, true))}};
    e["translation_per_unit"] = {{"plus", scaled(slope(s.local_plus, false))}, {"minus", scaled(slope(s.local_minus, false))}};
    e["kink"] = s.kink;
    e["at_band_plus"] = part_json(s.end_plus.at);
    e["at_band_minus"] = part_json(s.end_minus.at);
    e["rotation_change_deg"] = std::isinf(s.effect_rotation) ? json(nullptr) : json(s.effect_rotation * kRadToDeg);
    e["translation_change"] = std::isinf(s.effect_translation) ? json(nullptr) : json(s.effect_translation);
    sens.push_back(e);
  }
  doc["sensitivities"] = sens;
  doc["worst_case"] = {{"rotation", worst_json(st.worst_rotation, st.parameters)},
                       {"translation", worst_json(st.worst_translation, st.parameters)},
                       {"blocked_found", st.blocked_found},
                       {"escape_found", st.escape_found}};
  const MonteCarlo& mc = st.monte_carlo;
  json m;
  m["samples"] = mc.samples;
  m["blocked_fraction"] = mc.samples ? static_cast<double>(mc.blocked) / mc.samples : 0.0;
  m["escape_fraction"] = mc.samples ? static_cast<double>(mc.escapes) / mc.samples : 0.0;
  m["max_undesired_rotation_deg"] = stats(mc.rotation, kRadToDeg);
  m["max_undesired_translation"] = stats(mc.translation, 1.0);
  if (!mc.rotation.empty()) {
    const int bins = r.histogram_bins;
    const double lo = mc.rotation.front(), hi = mc.rotation.back();
    std::vector<int> counts(bins, 0);
    for (double v : mc.rotation) {
      int b = hi > lo ? static_cast<int>((v - lo) / (hi - lo) * bins) : 0;
      counts[std::clamp(b, 0, bins - 1)]++;
    }
    m["histogram"] = {{"measure", "max_undesired_rotation_deg"}, {"lo", lo * kRadToDeg}, {"hi", hi * kRadToDeg}, {"counts", counts}};
  }
  doc["monte_carlo"] = m;
  doc["notes"] = tolerance_notes(st);
  doc["evaluations"] = st.evaluations;
  doc["seconds"] = st.seconds;
  doc["seconds_by_stage"] = {{"sensitivities", st.seconds_sensitivities}, {"worst_case", st.seconds_worst_case},
                             {"monte_carlo", st.seconds_monte_carlo}};
  tidy_zeros(doc);
  return doc;
}

std::vector<std::string> tolerance_notes(const ToleranceStudy& st) {
  std::vector<std::string> n;
  const MonteCarlo& mc = st.monte_carlo;
  if (mc.samples > 0 && 2 * mc.blocked > mc.samples)
    n.push_back("most parts bind (" + std::to_string(mc.blocked) + " of " + std::to_string(mc.samples) +
                "): the joint has less play than its tolerances take; give it clearance (vjsynth geometry --clearance, "
                "a spec's clearance) of about the bands on the pins and faces that bind");
  if (mc.samples > 0 && mc.escapes > 0)
    n.push_back(std::to_string(mc.escapes) + " of " + std::to_string(mc.samples) + " parts let the link escape");
  return n;
}

std::string tolerance_samples_csv(const ToleranceStudy& st, const std::string& length_unit) {
  std::ostringstream o;
  o.precision(12);
  const std::string u = length_unit.empty() ? "" : "_" + length_unit;
  o << "sample,blocked,escapes,max_undesired_rotation_deg,max_undesired_translation" << u;
  for (const ToleranceParameter& p : st.parameters)
    if (p.band > 0.0) o << "," << p.name << (p.kind == ToleranceKind::angle ? "_deg" : u);
  o << "\n";
  const MonteCarlo& mc = st.monte_carlo;
  for (int i = 0; i < mc.samples; ++i) {
    const PartMeasure& m = mc.parts[i];
    o << i << "," << m.blocked << "," << m.escapes << ",";
    if (!m.blocked) o << m.rotation * kRadToDeg;
    o << ",";
    if (!m.blocked && !m.escapes) o << m.translation;
    if (!mc.deviations.empty())
      for (std::size_t k = 0; k < st.parameters.size(); ++k)
        if (st.parameters[k].band > 0.0) o << "," << shown_value(st.parameters[k], mc.deviations[i][k]);
    o << "\n";
  }
  return o.str();
}

std::string tolerance_summary(const ToleranceStudy& st, const ToleranceRequest& r, const std::string& unit_words) {
  std::ostringstream o;
  char b[256];
  auto part = [&](const PartMeasure& m) {
    if (m.blocked) return std::string("BLOCKED");
    if (m.escapes) return std::string("ESCAPES");
    std::snprintf(b, sizeof b, "%.5f deg, translation %.6g %s", m.rotation * kRadToDeg, m.translation, unit_words.c_str());
    return std::string(b);
  };
  int banded = 0;
  for (const ToleranceParameter& p : st.parameters) banded += p.band > 0.0;
  o << "tolerance study: " << banded << " of " << st.parameters.size() << " parameters with a band ("
    << (r.iso_class.empty() ? std::string("bands as given") : "ISO 2768-" + r.iso_class + " and the bands given") << ")\n";
  o << "  nominal:                " << part(st.nominal) << "\n";
  o << "  worst rotation found:   " << part(st.worst_rotation.measure) << " (" << st.worst_rotation.evaluations
    << " parts; a lower bound on the worst case)\n";
  o << "  worst translation found: " << part(st.worst_translation.measure) << "\n";
  const MonteCarlo& mc = st.monte_carlo;
  if (mc.samples > 0) {
    std::snprintf(b, sizeof b, "  Monte Carlo, %d parts (%s, seed %u): blocked %.2f %%, escapes %.2f %%\n", mc.samples,
                  r.distribution.c_str(), r.seed, 100.0 * mc.blocked / mc.samples, 100.0 * mc.escapes / mc.samples);
    o << b;
    if (!mc.rotation.empty()) {
      std::snprintf(b, sizeof b, "    rotation p50 %.5f, p95 %.5f, p99 %.5f, max %.5f deg\n", percentile(mc.rotation, 0.5) * kRadToDeg,
                    percentile(mc.rotation, 0.95) * kRadToDeg, percentile(mc.rotation, 0.99) * kRadToDeg,
                    mc.rotation.back() * kRadToDeg);
      o << b;
    }
  }
  o << "  most sensitive (rotation change at the band's ends):\n";
  int shown = 0;
  for (const Sensitivity& s : st.sensitivities) {
    if (shown++ >= 5) break;
    const ToleranceParameter& p = st.parameters[s.parameter];
    std::string what;
    if (std::isinf(s.effect_rotation)) {
      what = std::string(s.end_plus.at.blocked || s.end_minus.at.blocked ? "blocks" : "escapes") + " at an end of its band";
    } else {
      std::snprintf(b, sizeof b, "%.5f deg", s.effect_rotation * kRadToDeg);
      what = b;
    }
    std::snprintf(b, sizeof b, "    %-22s +-%-10.4g %-11s %s%s\n", p.name.c_str(), shown_value(p, p.band),
                  shown_unit(p, unit_words == "joint units" ? "" : unit_words).c_str(), what.c_str(), s.kink ? " (kink at nominal)" : "");
    o << b;
  }
  for (const std::string& n : tolerance_notes(st)) o << "  note: " << n << "\n";
  o << "  " << st.evaluations << " evaluations, " << format_number(st.seconds) << " s\n";
  return o.str();
}

}  // namespace vj
