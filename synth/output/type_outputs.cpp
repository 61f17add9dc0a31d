#include "synth/output/type_outputs.hpp"

#include "synth/search/spec_analyses.hpp"
#include "synth/io/number_text.hpp"

#include "geometry/angles.hpp"
#include "objectives/evaluate.hpp"
#include "synth/io/atomic_file.hpp"
#include "synth/io/evaluation_json.hpp"
#include "synth/output/status_words.hpp"
#include "synth/output/svg_drawing.hpp"

namespace vj {

namespace {

// What synthesis found and, for a type with no valid design, what admits one.
void add_outcome(nlohmann::json& out, const SynthResult& r) {
  using nlohmann::json;
  out["outcome"] = outcome_name(r.outcome);           // valid, no valid design found, no valid design exists, cannot be built
  out["status_words"] = status_words(r);              // as the synth table and the report say it
  out["finding"] = r.finding.empty() ? json() : json(r.finding);  // what the design breaks, or why none exists
  const bool rated = r.outcome != Outcome::none_exists && r.outcome != Outcome::cannot_be_built;
  out["least_violation"] = rated ? json(r.least_violation) : json();  // how much the result breaks (0: valid; null: none rated)
  out["advice"] = advice_json(r.advice);  // spec changes that admit a design; verified: re-checked on the design found
}

}  // namespace

nlohmann::json summary_json(const SynthResult& r, const Spec& s) {
  using nlohmann::json;
  if (r.outcome == Outcome::none_exists || r.outcome == Outcome::cannot_be_built) {
    // No design was rated: what synthesis found, and nothing that would read as a measurement.
    json out = {{"spec", s.name}, {"type", r.type}, {"variation", r.variation}, {"status", r.status}, {"message", r.message},
                {"evaluations", r.evaluations}, {"seconds", r.seconds}, {"spec_defaults_used", s.defaults_used}};
    add_outcome(out, r);
    return out;
  }
  json cons = json::array();
  for (const ConstraintCheck& c : r.constraints)
    cons.push_back({{"name", c.name}, {"value", c.value}, {"sense", c.sense}, {"bound", c.bound}, {"satisfied", c.satisfied},
                    {"yes_no", c.yes_no}});  // yes_no: value and bound are 1 (holds) and 0
  json contacts = json::array();
  for (std::size_t i = 0; i < r.geometry.joint.contacts.size(); ++i) {
    const Contact& c = r.geometry.joint.contacts[i];
    const ContactLoad& l = r.loads.contacts[i];
    // radius_mm: a circle's radius, or a rounded polygon's rounding (what its load sizing bounds).
    contacts.push_back({{"name", c.name}, {"shape", shape_kind(c.shape)}, {"radius_mm", piece_radius(c.shape)}, {"peak_normal_force_N", l.peak_force},
                        {"peak_pressure_MPa", l.peak_pressure}, {"peak_hertz_pressure_MPa", l.peak_hertz_pressure},
                        {"peak_face_pressure_MPa", l.peak_face_pressure}, {"face_length_mm", l.face_length},
                        {"peak_shear_MPa", l.peak_shear}, {"governs", l.governs.empty() ? json() : json(l.governs)},
                        {"min_radius_mm", l.min_radius}, {"worst_load_case", l.worst_case}});
  }
  json design = json::object();
  for (std::size_t k = 0; k < r.design.size(); ++k) design[r.design_names[k]] = r.design[k];
  // One meaning per field across files: max_undesired_rotation_* is the slice measure,
  // as in `vjsynth eval --json`; objective_* is what synthesis minimized, the certified upper bound
  // on the reachable rotation (null for a design that breaks a constraint: a penalty is no rotation).
  const bool nominal_ok = r.nominal_violations.empty();
  auto rad_or_null = [](bool ok, double v) { return ok ? json(v) : json(); };
  nlohmann::json out = {{"spec", s.name}, {"type", r.type}, {"variation", r.variation}, {"status", r.status}, {"message", r.message},
          {"evaluations", r.evaluations}, {"seconds", r.seconds},
          {"nominal_objective_rad", rad_or_null(nominal_ok, r.nominal_objective)}, {"nominal_slice_rotation_rad", r.nominal_slice},
          {"nominal_violations", r.nominal_violations},
          {"objective_rad", rad_or_null(r.ok, r.objective)}, {"objective_deg", rad_or_null(r.ok, r.objective * kRadToDeg)},
          {"objective", "certified upper bound on the reachable undesired rotation, bracketed to reachable_tol_deg"},
          {"max_undesired_rotation_rad", r.eval.max_rotation}, {"max_undesired_rotation_deg", r.eval.max_rotation * kRadToDeg},
          {"reachable_rotation_rad", r.measures.reachable}, {"reachable_rotation_upper_rad", r.measures.reachable_upper},
          {"reachable_tol_deg", synthesis_reach_options().tol * kRadToDeg},
          {"reachable_max_work", synthesis_reach_options().max_work}, {"reachable_bracket_tight", r.reach.tight},
          {"search_objective_rad", rad_or_null(r.ok, r.search_objective)},
          {"search_reachable_max_work", search_reach_options().max_work},
          {"escapes", r.measures.escapes},
          {"max_undesired_translation_mm", r.eval.max_translation},
          {"clearance_mm", r.clearance},  // play per side the joint is made with (spec's clearance; channel 1's)
          {"clearance_channel2_mm", r.clearance2},  // channel 2's (the same unless the spec gives them apart)
          {"zero_clearance_rotation_deg", r.zero_clearance_slice * kRadToDeg},  // slice measure of the same design with no play
          {"clearance_cost_deg", (r.eval.max_rotation - r.zero_clearance_slice) * kRadToDeg},
          {"constraints", cons}, {"contacts", contacts},
          {"loads_statically_indeterminate", r.loads.indeterminate}, {"loads_failure", r.loads.failure},
          {"design", design}, {"spec_defaults_used", s.defaults_used}};
  // Each analysis's headline numbers, by its name: {"tolerance": {"p95_rotation_deg": ...}}.
  nlohmann::json an = nlohmann::json::object();
  for (const AnalysisReport& a : r.analyses) {
    nlohmann::json h = nlohmann::json::object();
    for (const Headline& x : a.headlines) h[x.key] = x.value;
    an[a.analysis] = h;
  }
  out["analyses"] = an;
  add_outcome(out, r);
  // What "objective" measures: the nominal objective, or the spec's as-made one.
  out["objective_kind"] = objective_kind(r.objective_name, r.addend_name);
  // The part of the objective that is no rotation: the spec's weighted cost (docs/drive.md).
  out["objective_addend_deg"] = r.addend_name.empty() || !r.ok ? nlohmann::json() : nlohmann::json(r.objective_addend * kRadToDeg);
  tidy_zeros(out);
  return out;
}

std::vector<std::string> type_output_files(const std::string& type, const Spec& s) {
  std::vector<std::string> f{type + "/geometry.json", type + "/summary.json", type + "/profile.csv", type + "/drawing.svg"};
  for (const std::string& a : spec_analysis_files(s)) f.push_back(type + "/" + a);
  return f;
}

void write_type_summary(OutputSet& out, const SynthResult& r, const Spec& s) {
  out.write(type_output_files(r.type, s)[1], summary_json(r, s).dump(2) + "\n");
}

void write_type_outputs(OutputSet& out, const SynthResult& r, const Spec& s) {
  const std::string td = r.type;
  const std::string geometry = geometry_to_json(r.geometry).dump(2) + "\n";
  const std::string summary = summary_json(r, s).dump(2) + "\n";
  const std::string profile = profile_csv(r.eval);
  DrawOptions dopt;
  dopt.title = r.type + " synthesized for " + s.name;
  dopt.unit = "mm";
  if (has_slice_peak(r.eval)) dopt.highlight.push_back(slice_peak_pose(r.geometry.joint, r.eval));
  const std::string drawing = draw_joint_svg(r.geometry.joint, &r.eval, dopt);
  const std::vector<std::string> files = type_output_files(r.type, s);
  out.write(files[0], geometry);
  out.write(files[1], summary);
  out.write(files[2], profile);
  out.write(files[3], drawing);
  for (const AnalysisReport& a : r.analyses) {
    out.write(td + "/" + a.analysis + ".json", a.document.dump(2) + "\n");
    for (const AnalysisFile& f : a.files) out.write(td + "/" + f.name, f.content);
  }
}

}  // namespace vj
