#include "synth/search/advice.hpp"

#include <algorithm>
#include <cmath>

#include "synth/io/number_text.hpp"

namespace vj {

namespace {

// One candidate change: the field, its new value, and how to apply it to a spec; `regrow`: checked
// on the design with its short radii placed again under the changed spec (radius.max), not on
// the design as found.
struct Change {
  Advice advice;
  std::function<void(Spec&)> apply;
  bool regrow = false;
};

Change change(const std::string& field, double from, double to, const std::string& unit, std::function<void(Spec&)> apply) {
  Advice a;
  a.field = field;
  a.from = from;
  a.to = to;
  a.words = field + " " + format_number(to) + (unit.empty() ? "" : " " + unit) + " (now " + format_number(from) + ")";
  return {a, std::move(apply)};
}

}  // namespace

std::vector<Advice> advise(const Spec& spec, const std::vector<ConstraintCheck>& checks,
                           const std::function<bool(const Spec&)>& valid_with,
                           const std::function<bool(const Spec&)>& valid_regrown) {
  std::vector<Change> tried;
  // The largest factor by which a contact's radius falls short of its load-derived minimum.
  double short_by = 1.0;
  // The largest need of a contact already at the spec's largest radius.
  double need_at_max = 0.0;
  // The largest factor by which a flat face's pressure passes the allowable.
  double face_by = 1.0;
  for (const ConstraintCheck& c : checks) {
    if (c.satisfied) continue;
    if (c.id == "extent") {
      const double to = round_up3(c.value * (1.0 + 1e-9));
      tried.push_back(change("max_size", spec.max_size, to, "mm", [to](Spec& s) { s.max_size = to; }));
    } else if (c.id == "load_radius" && c.value > 0.0) {
      short_by = std::max(short_by, c.bound / c.value);
      if (!spec.radius.fixed() && c.value >= spec.radius.hi * (1.0 - 1e-9)) need_at_max = std::max(need_at_max, c.bound);
    } else if (c.id == "face_pressure" && c.bound > 0.0) {
      face_by = std::max(face_by, c.value / c.bound);
    }
  }
  if (need_at_max > 0.0 && valid_regrown) {
    // A radius the spec's range stops short of its need: a larger maximum, with the margin
    // synthesis keeps above each minimum and a little more, since a larger pin moves the contacts
    // and so its own loads.
    const double to = round_up3(need_at_max * 1.01);
    Change c = change("radius.max", spec.radius.hi, to, "mm", [to](Spec& s) { s.radius.hi = to; });
    c.advice.words += " and the pins short of their loads grown to them";
    c.regrow = true;
    tried.push_back(std::move(c));
  }
  if (short_by > 1.0 || face_by > 1.0) {
    // Hertz's radius need goes as 1 / thickness and 1 / pressure^2, a flat face's pressure as
    // 1 / thickness: the factor each asks, with the margin synthesis keeps above each minimum.
    const double k = short_by * (1.0 + 1e-3), kf = face_by * (1.0 + 1e-3);
    const double t = round_up3(spec.thickness * std::max(k, kf));
    tried.push_back(change("thickness", spec.thickness, t, "mm", [t](Spec& s) { s.thickness = t; }));
    const double kp = std::max(std::sqrt(k), kf);
    const double pl = round_up3(spec.link.allowable_pressure * kp), pp = round_up3(spec.pin.allowable_pressure * kp);
    tried.push_back(change("materials.link.allowable_pressure", spec.link.allowable_pressure, pl, "MPa",
                           [pl](Spec& s) { s.link.allowable_pressure = pl; }));
    tried.push_back(change("materials.pin.allowable_pressure", spec.pin.allowable_pressure, pp, "MPa",
                           [pp](Spec& s) { s.pin.allowable_pressure = pp; }));
    if (spec.pin.allowable_shear > 0.0 && short_by > 1.0) {
      const double sh = round_up3(spec.pin.allowable_shear * k * k);
      tried.push_back(change("materials.pin.allowable_shear", spec.pin.allowable_shear, sh, "MPa",
                             [sh](Spec& s) { s.pin.allowable_shear = sh; }));
    }
  }
  // A change the spec's own limits would refuse is no advice (README, "Limits").
  tried.erase(std::remove_if(tried.begin(), tried.end(),
                             [](const Change& c) {
                               const bool length = c.advice.field == "max_size" || c.advice.field == "thickness";
                               return !std::isfinite(c.advice.to) || !(c.advice.to > 0.0) || (length && c.advice.to > kMaxSpecLength);
                             }),
              tried.end());
  std::vector<Advice> out;
  for (const Change& c : tried) {
    Spec s = spec;
    c.apply(s);
    if (c.regrow ? valid_regrown(s) : valid_with(s)) {
      out.push_back(c.advice);
      out.back().verified = true;
    }
  }
  if (!out.empty() || tried.size() < 2 || tried.front().advice.field != "max_size") return out;
  // No single change suffices, and the design is both too large and short of its loads: max_size
  // with each of the others, the first pair that suffices.
  for (std::size_t k = 1; k < tried.size(); ++k) {
    if (tried[k].regrow) continue;  // checked on another design: not paired
    Spec s = spec;
    tried.front().apply(s);
    tried[k].apply(s);
    if (!valid_with(s)) continue;
    for (const Change* c : {&tried.front(), &tried[k]}) {
      out.push_back(c->advice);
      out.back().words += c == &tried.front() ? " with " + tried[k].advice.field : " with max_size";
      out.back().verified = true;
    }
    break;
  }
  return out;
}

}  // namespace vj
