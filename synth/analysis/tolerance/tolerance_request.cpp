#include "synth/analysis/tolerance/tolerance_request.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "geometry/angles.hpp"
#include "synth/analysis/tolerance/iso2768.hpp"
#include "synth/io/length_units.hpp"
#include "synth/io/number_text.hpp"
#include "synth/optimize/optimizer.hpp"

namespace vj {

using nlohmann::json;

namespace {

std::optional<double> band_value(JsonCheck& ck, const json* v, const std::string& path, bool angle) {
  const std::optional<double> b = ck.number(v, path);
  if (!b) return std::nullopt;
  const double hi = angle ? kMaxAngleBandDeg : 1e5;
  if (!(*b >= 0.0 && *b <= hi)) {
    ck.fail(path, angle ? "a band from 0 to 10 deg" : "a band from 0 up (a length in the geometry's unit)", v);
    return std::nullopt;
  }
  return angle ? *b * kDegToRad : *b;
}

}  // namespace

std::string override_key(const ToleranceParameter& p) {
  return p.kind == ToleranceKind::angle ? p.name + "_deg" : p.name;
}

ToleranceRequest parse_tolerance_request(const json& section, const std::string& path, JsonCheck& ck) {
  ToleranceRequest r;
  if (!section.is_object()) {
    ck.fail(path, "an object", &section);
    return r;
  }
  ck.only(section, path, {"class", "bands", "parameters", "distribution", "sigmas_per_band", "samples", "seed",
                          "worst_case_evaluations", "worst_case_algorithm", "histogram_bins", "objective", "require",
                          "rating_samples"});
  const std::string p = path + ".";
  if (const json* c = ck.member(section, path, "class", false)) {
    if (const auto s = ck.string(c, p + "class")) {
      if (is_iso2768_class(*s)) r.iso_class = *s;
      else ck.fail(p + "class", "an ISO 2768-1 class: \"f\", \"m\", \"c\" or \"v\"", c);
    }
  }
  if (const json* b = ck.member(section, path, "bands", false)) {
    if (!b->is_object()) ck.fail(p + "bands", "an object", b);
    else {
      ck.only(*b, p + "bands", {"position", "radius", "offset", "angle_deg"});
      for (const char* k : {"position", "radius", "offset", "angle_deg"})
        if (const json* v = ck.member(*b, p + "bands", k, false)) {
          const bool angle = std::string(k) == "angle_deg";
          if (const auto x = band_value(ck, v, p + "bands." + k, angle)) r.by_kind[angle ? "angle" : k] = *x;
        }
    }
  }
  if (const json* o = ck.member(section, path, "parameters", false)) {
    if (!o->is_object()) ck.fail(p + "parameters", "an object of parameter name: band", o);
    else
      for (auto it = o->begin(); it != o->end(); ++it) {
        if (!it.key().empty() && it.key()[0] == '_') continue;
        const bool angle = it.key().size() > 4 && it.key().compare(it.key().size() - 4, 4, "_deg") == 0;
        if (const auto x = band_value(ck, &it.value(), p + "parameters." + it.key(), angle)) r.by_name[it.key()] = *x;
      }
  }
  if (const json* d = ck.member(section, path, "distribution", false)) {
    if (const auto s = ck.string(d, p + "distribution")) {
      if (*s == "uniform" || *s == "normal") r.distribution = *s;
      else ck.fail(p + "distribution", "\"uniform\" or \"normal\"", d);
    }
  }
  if (const json* s = ck.member(section, path, "sigmas_per_band", false)) {
    if (const auto k = ck.number(s, p + "sigmas_per_band")) {
      if (*k >= 0.5 && *k <= 10.0) r.sigmas_per_band = *k;
      else ck.fail(p + "sigmas_per_band", "a number from 0.5 to 10", s);
    }
    if (r.distribution != "normal") ck.fail(p + "sigmas_per_band", "only with \"distribution\": \"normal\"", s);
  }
  if (const json* s = ck.member(section, path, "samples", false))
    if (const auto n = ck.whole(s, p + "samples", 0, kMaxToleranceSamples)) r.samples = *n;
  if (const json* s = ck.member(section, path, "seed", false))
    if (const auto n = ck.whole(s, p + "seed", 0, 2147483647)) r.seed = static_cast<unsigned>(*n);
  if (const json* s = ck.member(section, path, "worst_case_evaluations", false))
    if (const auto n = ck.whole(s, p + "worst_case_evaluations", 0, kMaxWorstCaseEvaluations)) r.worst_case_evaluations = *n;
  if (const json* a = ck.member(section, path, "worst_case_algorithm", false))
    if (const auto s = ck.string(a, p + "worst_case_algorithm")) {
      const auto& names = strategy_names();
      if (std::find(names.begin(), names.end(), *s) != names.end()) r.worst_case_algorithm = *s;
      else {
        std::string all;
        for (const std::string& n : names) all += (all.empty() ? "" : ", ") + n;
        ck.fail(p + "worst_case_algorithm", "one of " + all, a);
      }
    }
  if (const json* o = ck.member(section, path, "objective", false))
    if (const auto s = ck.string(o, p + "objective")) {
      if (*s == "nominal" || *s == "p95" || *s == "worst") r.objective = *s;
      else ck.fail(p + "objective", "\"nominal\", \"p95\" or \"worst\"", o);
    }
  if (const json* q = ck.member(section, path, "require", false)) {
    if (!q->is_array()) ck.fail(p + "require", "an array of \"never_blocked\", \"never_escapes\"", q);
    else
      for (std::size_t k = 0; k < q->size(); ++k) {
        const std::string at = p + "require[" + std::to_string(k) + "]";
        const auto s = ck.string(&(*q)[k], at);
        if (!s) continue;
        bool& flag = *s == "never_blocked" ? r.never_blocked : r.never_escapes;
        if (*s != "never_blocked" && *s != "never_escapes") ck.fail(at, "\"never_blocked\" or \"never_escapes\"", &(*q)[k]);
        else if (flag) ck.fail(at, "each requirement once", &(*q)[k]);
        else flag = true;
      }
  }
  if (const json* s = ck.member(section, path, "rating_samples", false))
    if (const auto n = ck.whole(s, p + "rating_samples", 1, 1000)) r.rating_samples = *n;
  if (const json* s = ck.member(section, path, "histogram_bins", false))
    if (const auto n = ck.whole(s, p + "histogram_bins", 1, 200)) r.histogram_bins = *n;
  return r;
}

std::vector<std::string> assign_bands(std::vector<ToleranceParameter>& params, const ToleranceRequest& r, const Joint& j,
                                      const std::string& length_unit, const std::string& path) {
  std::vector<std::string> problems;
  const double mm = mm_per_unit(length_unit);
  if (!r.iso_class.empty() && mm == 0.0)
    problems.push_back(path + ".class: a general tolerance class needs the geometry's length unit; this joint states none "
                       "(give \"bands\" in its units instead)");
  std::set<std::string> keys;
  for (const ToleranceParameter& p : params) keys.insert(override_key(p));
  for (const auto& [name, band] : r.by_name)
    if (!keys.count(name)) {
      std::string some;
      int n = 0;
      for (const ToleranceParameter& p : params)
        if (n++ < 6) some += (some.empty() ? "" : ", ") + override_key(p);
      problems.push_back(path + ".parameters." + name + ": no such parameter in this joint (it has " +
                         std::to_string(params.size()) + ": " + some + (params.size() > 6 ? ", ..." : "") +
                         "; `vjsynth tolerance --list` names them all)");
    }
  const double scale = joint_scale(j);
  std::map<std::string, std::vector<std::string>> missing;  // by the `bands` field that would give them one
  for (ToleranceParameter& p : params) {
    const std::string kind = kind_name(p.kind);
    if (auto it = r.by_name.find(override_key(p)); it != r.by_name.end()) {
      p.band = it->second;
      p.band_from = "parameters";
    } else if (auto k = r.by_kind.find(kind); k != r.by_kind.end()) {
      p.band = k->second;
      p.band_from = "bands." + std::string(p.kind == ToleranceKind::angle ? "angle_deg" : kind);
    } else if (!r.iso_class.empty() && mm > 0.0) {
      const double size_mm = p.size * mm;
      const std::optional<double> dev = p.kind == ToleranceKind::angle ? iso2768_angular_rad(r.iso_class, size_mm)
                                                                        : iso2768_linear_mm(r.iso_class, size_mm);
      if (!dev) {
        problems.push_back(path + ".class: ISO 2768-" + r.iso_class + " gives no tolerance for " + p.name + " (" +
                           (p.kind == ToleranceKind::angle ? "leg " : "size ") + format_number(size_mm) +
                           " mm; the standard starts at 0.5 mm): give it a band in \"bands\" or \"parameters\"");
        continue;
      }
      // A diameter's deviation is shared by the radius's two sides.
      p.band = p.kind == ToleranceKind::angle ? *dev : *dev / mm * (p.kind == ToleranceKind::radius ? 0.5 : 1.0);
      p.band_from = "class " + r.iso_class;
    } else {
      if (r.iso_class.empty()) missing[p.kind == ToleranceKind::angle ? "angle_deg" : kind].push_back(override_key(p));
      continue;  // (a class that cannot apply is said once, above)
    }
    if (p.kind == ToleranceKind::radius && !(p.band < p.nominal))
      problems.push_back(path + ": " + p.name + "'s band " + format_number(p.band) + " is not smaller than the radius " +
                         format_number(p.nominal) + " (the pin would vanish)");
    if ((p.kind == ToleranceKind::position || p.kind == ToleranceKind::offset) && !(p.band < scale))
      problems.push_back(path + ": " + p.name + "'s band " + format_number(p.band) + " is not smaller than the joint's size " +
                         format_number(scale));
  }
  for (const auto& [field, names] : missing) {
    std::string some;
    for (std::size_t k = 0; k < names.size() && k < 6; ++k) some += (k ? ", " : "") + names[k];
    problems.push_back(path + ": " + std::to_string(names.size()) + " parameter" + (names.size() > 1 ? "s have" : " has") +
                       " no band (" + some + (names.size() > 6 ? ", ..." : "") + "): give a \"class\", \"bands\"." + field +
                       " or each in \"parameters\"");
  }
  return problems;
}

}  // namespace vj
