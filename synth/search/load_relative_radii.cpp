#include "synth/search/load_relative_radii.hpp"

#include "objectives/evaluate.hpp"

#include <algorithm>
#include <cmath>

#include "synth/io/input_error.hpp"

namespace vj {

bool LoadRelativeRadii::is_radius(std::size_t k) const {
  return vars_[k].kind == DesignKind::radius || vars_[k].kind == DesignKind::contact_radius;
}

bool LoadRelativeRadii::any() const {
  for (std::size_t k = 0; k < vars_.size(); ++k)
    if (is_radius(k)) return true;
  return false;
}

void LoadRelativeRadii::box(std::vector<double>& lower, std::vector<double>& upper) const {
  lower.clear();
  upper.clear();
  for (std::size_t k = 0; k < vars_.size(); ++k) {
    lower.push_back(is_radius(k) ? 0.0 : vars_[k].lo);
    upper.push_back(is_radius(k) ? 1.0 : vars_[k].hi);
  }
}

std::vector<double> LoadRelativeRadii::minima(const LoadReport& loads) const {
  std::vector<double> m(vars_.size(), 0.0);
  for (std::size_t k = 0; k < vars_.size(); ++k) {
    if (!is_radius(k)) continue;
    double need = 0.0;
    if (vars_[k].kind == DesignKind::contact_radius) {
      const auto c = static_cast<std::size_t>(vars_[k].contact);
      if (c < loads.contacts.size()) need = loads.contacts[c].min_radius;
    } else {
      for (const ContactLoad& c : loads.contacts) need = std::max(need, c.min_radius);
    }
    m[k] = std::clamp(kMargin * need, vars_[k].lo, vars_[k].hi);
  }
  return m;
}

std::vector<double> LoadRelativeRadii::place(const std::vector<double>& u, const std::vector<double>& m) const {
  std::vector<double> x = u;
  for (std::size_t k = 0; k < vars_.size(); ++k)
    if (is_radius(k)) x[k] = m[k] + std::clamp(u[k], 0.0, 1.0) * (vars_[k].hi - m[k]);
  return x;
}

std::vector<double> LoadRelativeRadii::design(const std::vector<double>& u, const std::vector<double>& m0,
                                              const Evaluation& profile) const {
  std::vector<double> x = place(u, m0);
  bool upward = false;
  double last_change = kInf;
  for (int pass = 0; pass < kPasses; ++pass) {
    LoadReport loads;
    try {
      const JointParams q = family_.params(spec_, vars_, x);
      const GeometryFile g = family_.make(family_.synthesis_variation, q);
      loads = analyse_loads(g.joint, spec_, &profile);
    } catch (const InputError&) {
      return x;  // cannot be built: the assessment says so
    }
    std::vector<double> next = place(u, minima(loads));
    // Passes that do not settle (the load moves between contacts as their radii change, and the
    // minima swap back and forth: P1P1 on specs/default.json cycled between two designs through
    // all 8 passes) go on upward only: a radius at least its need in both is valid in both.
    if (upward)
      for (std::size_t k = 0; k < x.size(); ++k) next[k] = std::max(next[k], x[k]);
    double change = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) change = std::max(change, std::fabs(next[k] - x[k]));
    x = next;
    if (change < 1e-9) break;
    upward = upward || (pass >= 1 && change > 0.9 * last_change);
    last_change = change;
  }
  return x;
}

std::vector<double> LoadRelativeRadii::search(const std::vector<double>& x, const std::vector<double>& m) const {
  std::vector<double> u = x;
  for (std::size_t k = 0; k < vars_.size(); ++k)
    if (is_radius(k)) {
      const double room = vars_[k].hi - m[k];
      u[k] = room > 0.0 ? std::clamp((x[k] - m[k]) / room, 0.0, 1.0) : 0.0;
    }
  return u;
}

bool LoadRelativeRadii::short_of_load(const std::vector<double>& x, const LoadReport& loads) const {
  for (std::size_t k = 0; k < vars_.size(); ++k) {
    if (!is_radius(k) || x[k] >= vars_[k].hi) continue;
    for (std::size_t c = 0; c < loads.contacts.size(); ++c) {
      const bool carries = vars_[k].kind == DesignKind::radius || vars_[k].contact == static_cast<int>(c);
      if (carries && x[k] < loads.contacts[c].min_radius) return true;
    }
  }
  return false;
}

LoadReport loads_as_made(const Spec& spec, const JointFamily& family, const JointParams& p) {
  const GeometryFile g = family.make(family.synthesis_variation, p);
  EvalOptions eo;
  eo.refine_translation = false;  // the loads read the profile, not the translation
  const Evaluation ev = evaluate_exact(g.joint, eo);
  return analyse_loads(g.joint, spec, &ev);
}

}  // namespace vj
