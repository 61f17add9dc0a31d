// `vjsynth synth SPEC [-o DIR]`: the best geometry of each requested joint type for a spec.
// Writes DIR/<type>/{geometry.json, summary.json, profile.csv, drawing.svg}, each atomically.
#include <cmath>
#include "geometry/angles.hpp"
#include <cstdio>
#include <future>
#include <memory>
#include <mutex>
#include <vector>

#include <unistd.h>

#include "objectives/evaluate.hpp"
#include "synth/atomic_file.hpp"
#include "synth/cli/commands.hpp"
#include "synth/evaluation_json.hpp"
#include "synth/input_error.hpp"
#include "synth/svg_drawing.hpp"
#include "synth/synthesize.hpp"

namespace vj::cli {

namespace {

struct SynthArgs {
  std::string spec, output;
  bool quiet = false;
};

nlohmann::json summary_json(const SynthResult& r, const Spec& s) {
  using nlohmann::json;
  json cons = json::array();
  for (const ConstraintCheck& c : r.constraints)
    cons.push_back({{"name", c.name}, {"value", c.value}, {"sense", c.sense}, {"bound", c.bound}, {"satisfied", c.satisfied}});
  json contacts = json::array();
  for (std::size_t i = 0; i < r.geometry.joint.contacts.size(); ++i) {
    const Contact& c = r.geometry.joint.contacts[i];
    const ContactLoad& l = r.loads.contacts[i];
    contacts.push_back({{"name", c.name}, {"radius_mm", c.radius}, {"peak_normal_force_N", l.peak_force},
                        {"peak_pressure_MPa", l.peak_pressure}, {"min_radius_mm", l.min_radius}, {"worst_load_case", l.worst_case}});
  }
  json design = json::object();
  for (std::size_t k = 0; k < r.design.size(); ++k) design[r.design_names[k]] = r.design[k];
  return {{"spec", s.name}, {"type", r.type}, {"variation", r.variation}, {"status", r.status}, {"message", r.message},
          {"evaluations", r.evaluations}, {"seconds", r.seconds},
          {"nominal_max_undesired_rotation_rad", r.nominal_objective}, {"nominal_slice_rotation_rad", r.nominal_slice},
          {"nominal_violations", r.nominal_violations},
          {"max_undesired_rotation_rad", r.objective}, {"max_undesired_rotation_deg", r.objective * kRadToDeg},
          {"objective", "max(slice measure, reachable rotation's certified upper bound)"},
          {"slice_rotation_rad", r.eval.max_rotation}, {"reachable_rotation_rad", r.measures.reachable},
          {"reachable_rotation_upper_rad", r.measures.reachable_upper}, {"escapes", r.measures.escapes},
          {"max_undesired_translation_mm", r.eval.max_translation}, {"constraints", cons}, {"contacts", contacts},
          {"loads_statically_indeterminate", r.loads.indeterminate}, {"loads_failure", r.loads.failure},
          {"design", design}};
}

int run_synth(const SynthArgs& a) {
  const Spec spec = read_spec_file(a.spec);  // validates everything before any work
  const std::string dir = a.output.empty() ? "out/" + spec.name : a.output;
  const bool tty = !a.quiet && ::isatty(STDERR_FILENO);
  Progress progress;
  if (tty) progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  int status = 0;
  // One type per thread (the machine has two cores); results are reported in the spec's order.
  std::mutex print;
  Progress locked;
  if (progress) locked = [&print, progress](const std::string& line) { std::lock_guard<std::mutex> g(print); progress(line); };
  std::vector<std::future<SynthResult>> jobs;
  for (const std::string& type : spec.types)
    jobs.push_back(std::async(std::launch::async, [&spec, type, &locked] { return synthesize(spec, type, locked); }));
  std::printf("%-5s %-26s %-10s %-10s %-12s %-9s %s\n", "type", "status", "nominal", "result", "slice/reach", "evals", "seconds");
  for (std::size_t t = 0; t < jobs.size(); ++t) {
    const std::string& type = spec.types[t];
    const SynthResult r = jobs[t].get();
    char line[256];
    std::snprintf(line, sizeof line, "%-5s %-26s %-10.4g %-10.4g %.3g/%-7.3g %-9d %.2f\n", type.c_str(), r.status.c_str(),
                  r.nominal_objective * kRadToDeg, r.objective * kRadToDeg, r.eval.max_rotation * kRadToDeg,
                  r.measures.reachable_upper * kRadToDeg, r.evaluations, r.seconds);
    std::printf("%s", line);
    if (!r.ok) {
      std::fprintf(stderr, "error: %s: %s\n", type.c_str(), r.message.c_str());
      status = 1;
      continue;  // a violated constraint is an error: nothing is written for this type
    }
    const std::string td = dir + "/" + type;
    write_file_atomic(td + "/geometry.json", geometry_to_json(r.geometry).dump(2) + "\n");
    write_file_atomic(td + "/summary.json", summary_json(r, spec).dump(2) + "\n");
    write_file_atomic(td + "/profile.csv", profile_csv(r.eval));
    DrawOptions dopt;
    dopt.title = type + " synthesized for " + spec.name;
    dopt.highlight.push_back(slice_peak_pose(r.geometry.joint, r.eval));
    write_file_atomic(td + "/drawing.svg", draw_joint_svg(r.geometry.joint, &r.eval, dopt));
  }
  std::printf("(rotations in degrees; wrote %s/<type>/)\n", dir.c_str());
  return status;
}
}  // namespace

void register_synth(CLI::App& app, Action& action) {
  auto args = std::make_shared<SynthArgs>();
  CLI::App* c = app.add_subcommand("synth", "Synthesize the best joint of each requested type for a spec (NLopt)");
  c->add_option("SPEC", args->spec, "spec file (JSON; specs/README.md)")->required();
  c->add_option("-o,--output", args->output, "output directory (default out/<spec name>)");
  c->add_flag("-q,--quiet", args->quiet, "no progress lines");
  c->callback([&action, args] { action = [args] { return run_synth(*args); }; });
}

}  // namespace vj::cli
