#include "synth/analysis/flex/flex_analysis.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "geometry/angles.hpp"
#include "objectives/equilibrium.hpp"
#include "objectives/evaluate.hpp"
#include "synth/analysis/drive/drive_request.hpp"
#include "synth/io/input_error.hpp"
#include "synth/io/number_text.hpp"

namespace vj {

using nlohmann::json;

namespace {

struct FlexRequest {
  std::vector<double> stiffness;  // per contact, after the check
  std::vector<DriveLoad> loads;
  int poses = 41;
  double max_factor = 1000.0;
  double safety_factor = 0.0;     // > 0: synthesis requires no slip-out up to this multiple of each load case
};

// A pin as a cantilever of length L (the plate it stands in) fixed in the moving link and loaded
// at its free end: k = 3 E I / L^3 with I = pi r^4 / 4 (a stated model: shear, the root's own
// compliance and Hertz contact compliance are left out).
double pin_bending_stiffness(double E, double r, double L) { return 3.0 * E * (kPi * r * r * r * r / 4.0) / (L * L * L); }

FlexRequest parse_flex(const json& section, const std::string& path, const Joint* joint, const DesignContext& context, JsonCheck& ck) {
  const std::size_t contacts = joint ? joint->contacts.size() : 0;
  FlexRequest r;
  if (!section.is_object()) {
    ck.fail(path, "an object", &section);
    return r;
  }
  ck.only(section, path, {"stiffness", "loads", "poses", "max_factor", "safety_factor"});
  const std::string p = path + ".";
  if (const json* k = ck.member(section, path, "stiffness", true)) {
    if (k->is_string() && *k == "pin_bending" && context.pin_E > 0.0 && context.thickness > 0.0) {
      // From a spec: the pins' material, the plates' thickness.
      if (joint)
        for (const Contact& c : joint->contacts) r.stiffness.push_back(pin_bending_stiffness(context.pin_E, circle_radius(c.shape), context.thickness));
    } else if (k->is_object() && k->contains("pin_bending")) {
      const json& m = (*k)["pin_bending"];
      const std::string at = p + "stiffness.pin_bending";
      if (!m.is_object()) ck.fail(at, "an object {E, length}", &m);
      else {
        ck.only(m, at, {"E", "length"});
        const auto E = ck.number(ck.member(m, at, "E", true), at + ".E");
        const auto L = ck.number(ck.member(m, at, "length", true), at + ".length");
        if (E && !(*E > 0.0)) ck.fail(at + ".E", "a Young's modulus above 0", &m["E"]);
        if (L && !(*L > 0.0)) ck.fail(at + ".length", "a pin length above 0", &m["length"]);
        if (E && L && *E > 0.0 && *L > 0.0 && joint)
          for (const Contact& c : joint->contacts) r.stiffness.push_back(pin_bending_stiffness(*E, circle_radius(c.shape), *L));
      }
    } else if (k->is_number()) {
      const auto v = ck.number(k, p + "stiffness");
      if (v && *v > 0.0 && *v < 1e15) r.stiffness.assign(contacts, *v);
      else if (v) ck.fail(p + "stiffness", "a stiffness above 0 (load per length)", k);
    } else if (k->is_array() && k->size() == contacts) {
      for (std::size_t i = 0; i < contacts; ++i) {
        const auto v = ck.number(&(*k)[i], p + "stiffness[" + std::to_string(i) + "]");
        if (v && *v > 0.0 && *v < 1e15) r.stiffness.push_back(*v);
        else if (v) ck.fail(p + "stiffness[" + std::to_string(i) + "]", "a stiffness above 0 (load per length)", &(*k)[i]);
      }
    } else {
      ck.fail(p + "stiffness", "a number, one per contact (" + std::to_string(contacts) +
                                   "), {\"pin_bending\": {E, length}}, or (in a spec) \"pin_bending\"", k);
    }
  }
  if (const json* n = ck.member(section, path, "poses", false))
    if (const auto v = ck.whole(n, p + "poses", 2, 1000)) r.poses = *v;
  if (const json* m = ck.member(section, path, "max_factor", false))
    if (const auto v = ck.number(m, p + "max_factor")) {
      if (*v > 0.0 && *v <= 1e9) r.max_factor = *v;
      else ck.fail(p + "max_factor", "a number above 0, at most 1e9", m);
    }
  if (const json* f = ck.member(section, path, "safety_factor", false))
    if (const auto v = ck.number(f, p + "safety_factor")) {
      if (*v > 0.0 && *v <= 1e6) r.safety_factor = *v;
      else ck.fail(p + "safety_factor", "a multiple above 0, at most 1e6", f);
    }
  // The loads: the drive request's reader, on an object holding only them.
  json only_loads = {{"mu", 0.0}};
  if (section.contains("loads")) only_loads["loads"] = section["loads"];
  r.loads = parse_drive_request(only_loads, path, ck).loads;
  return r;
}

struct LoadFlex {
  std::string name;
  std::vector<double> peak_force, deflection;  // per contact at the load case itself
  bool escapes_under_load = false;
  double rotation_under_load = 0.0;            // [rad]
  bool slips = false;                          // some multiple up to max_factor lets it escape
  double slip_factor = 0.0;                    // the smallest such multiple
};

// The joint with each contact's radius less s times its deflection; false when one vanishes.
bool loaded_joint(const Joint& j, const std::vector<double>& deflection, double s, Joint& out) {
  out = j;
  out.wall_index.reset();
  for (std::size_t i = 0; i < j.contacts.size(); ++i) {
    const double r = circle_radius(j.contacts[i].shape) - s * deflection[i];
    if (!(r >= 0.0)) return false;
    out.contacts[i].shape = Circle{r};
  }
  return true;
}

bool escapes(const Joint& j, const std::vector<double>& deflection, double s) {
  Joint k;
  if (!loaded_joint(j, deflection, s, k)) return true;
  EvalOptions o;
  o.refine_translation = false;
  const Evaluation ev = evaluate_exact(k, o);
  return !ev.blocked && (ev.rotation_unbounded || ev.translation_unbounded);
}

// Each contact's deflection under load case l: its largest force along the path over its stiffness.
std::vector<double> deflections(const Joint& touching, const DriveLoad& l, const FlexRequest& r, std::vector<double>* peak) {
  const Interval w = resolve_window(touching, std::nullopt, nullptr);
  const double tol = 1e-7 * joint_scale(touching);
  std::vector<double> f(touching.contacts.size(), 0.0), d;
  for (int k = 0; k < r.poses; ++k) {
    const double x = w.lo + (w.hi - w.lo) * k / (r.poses - 1);
    const EquilibriumResult eq = solve_equilibrium(touching, {x, desired_y(touching, x), 0.0}, l.force, l.moment, l.point, tol);
    for (std::size_t i = 0; i < f.size() && i < eq.force.size(); ++i) f[i] = std::max(f[i], eq.force[i]);
  }
  for (std::size_t i = 0; i < f.size(); ++i) d.push_back(f[i] / r.stiffness[i]);
  if (peak) *peak = f;
  return d;
}

class FlexAnalysis final : public Analysis {
 public:
  std::string name() const override { return "flex"; }
  std::string spec_key() const override { return "flex"; }
  std::string description() const override {
    return "flex as load-dependent play: the rotation under each load case, and the load at which the link slips out (docs/drive.md)";
  }
  std::vector<std::string> problems(const AnalysisInput& in) const override {
    JsonCheck ck;
    parse_flex(request_with_context_loads(in), in.request_path, in.geometry ? &in.geometry->joint : nullptr, in.context, ck);
    if (in.geometry)
      for (const Contact& c : in.geometry->joint.contacts)
        if (circle_radius(c.shape) < 0.0) ck.problems.push_back(in.request_path + ": flex needs circular contacts");
    return ck.problems;
  }
  std::vector<std::string> output_files(const AnalysisInput&) const override { return {}; }
  bool rates_designs(const AnalysisInput& in) const override {
    return in.request.is_object() && in.request.contains("safety_factor");
  }
  std::optional<AsMadeRating> rate_as_made(const AnalysisInput& in) const override {
    JsonCheck ck;
    const Joint& j = in.geometry->joint;
    const FlexRequest r = parse_flex(request_with_context_loads(in), in.request_path, &j, in.context, ck);
    if (!ck.problems.empty() || r.safety_factor <= 0.0) return std::nullopt;
    // One evaluation per load case: the joint at safety_factor times the load must not escape.
    bool holds = true;
    for (const DriveLoad& l : r.loads)
      if (holds && escapes(j, deflections(in.no_play ? in.no_play->joint : j, l, r, nullptr), r.safety_factor)) holds = false;
    AsMadeRating a;
    a.requirements.push_back({"no slip-out up to " + format_number(r.safety_factor) + " x each load case (flex.json)", holds, 0.0});
    return a;
  }
  AnalysisReport run(const AnalysisInput& in) const override {
    if (auto p = problems(in); !p.empty()) throw InputError(p);
    const auto t0 = std::chrono::steady_clock::now();
    JsonCheck ck;
    const Joint& j = in.geometry->joint;
    const FlexRequest r = parse_flex(request_with_context_loads(in), in.request_path, &j, in.context, ck);
    // The forces: where the contacts touch (with play, on the same design made with none).
    const Joint& touching = in.no_play ? in.no_play->joint : j;
    std::vector<LoadFlex> out;
    for (const DriveLoad& l : r.loads) {
      LoadFlex f;
      f.name = l.name;
      f.deflection = deflections(touching, l, r, &f.peak_force);
      Joint under;
      if (loaded_joint(j, f.deflection, 1.0, under)) {
        const Evaluation ev = evaluate_exact(under);
        f.escapes_under_load = ev.rotation_unbounded || ev.translation_unbounded;
        f.rotation_under_load = ev.max_rotation;
      } else {
        f.escapes_under_load = true;
      }
      if (escapes(j, f.deflection, r.max_factor)) {
        f.slips = true;
        double lo = 0.0, hi = r.max_factor;
        if (escapes(j, f.deflection, 0.0)) hi = 0.0;
        while (hi - lo > 1e-4 * hi) {
          const double mid = 0.5 * (lo + hi);
          (escapes(j, f.deflection, mid) ? hi : lo) = mid;
        }
        f.slip_factor = hi;
      }
      out.push_back(f);
    }
    AnalysisReport rep;
    rep.analysis = name();
    json doc;
    doc["analysis"] = "flex";
    doc["units"] = {{"length", in.geometry->length_unit.empty() ? json(nullptr) : json(in.geometry->length_unit)},
                    {"force", in.geometry->length_unit == "mm" ? json("N") : json("the loads' unit")}};
    doc["stiffness"] = r.stiffness;
    doc["taken_on"] = in.no_play ? "forces on the same design made with no play" : "the joint as given";
    json loads = json::array();
    double least_slip = INFINITY;
    for (std::size_t k = 0; k < out.size(); ++k) {
      const LoadFlex& f = out[k];
      const double size = norm(r.loads[k].force);
      json e = {{"name", f.name}, {"peak_contact_forces", f.peak_force}, {"deflections", f.deflection},
                {"escapes_under_load", f.escapes_under_load},
                {"max_undesired_rotation_under_load_deg", f.escapes_under_load ? json(nullptr) : json(f.rotation_under_load * kRadToDeg)},
                {"slip_out_factor", f.slips ? json(f.slip_factor) : json(nullptr)},
                {"slip_out_force", f.slips && size > 0.0 ? json(f.slip_factor * size) : json(nullptr)}};
      if (f.slips) least_slip = std::min(least_slip, f.slip_factor);
      loads.push_back(e);
    }
    doc["loads"] = loads;
    doc["max_factor"] = r.max_factor;
    doc["least_slip_out_factor"] = std::isinf(least_slip) ? json(nullptr) : json(least_slip);
    doc["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    tidy_zeros(doc);
    rep.document = doc;
    if (!std::isinf(least_slip)) rep.headlines.push_back({"least_slip_out_factor", "slip-out load, times the load case", "", least_slip});
    std::ostringstream o;
    char b[256];
    for (const LoadFlex& f : out) {
      std::snprintf(b, sizeof b, "  %-16s under load: %s; slips out at %s times this load\n", f.name.c_str(),
                    f.escapes_under_load ? "ESCAPES" : (format_number(f.rotation_under_load * kRadToDeg) + " deg").c_str(),
                    f.slips ? format_number(f.slip_factor).c_str() : ("more than " + format_number(r.max_factor)).c_str());
      o << b;
    }
    rep.summary = "flex:\n" + o.str();
    return rep;
  }
};

}  // namespace

std::unique_ptr<Analysis> make_flex_analysis() { return std::make_unique<FlexAnalysis>(); }

}  // namespace vj
