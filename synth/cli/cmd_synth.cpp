// `vjsynth synth SPEC [-o DIR]`: the best geometry of each requested joint type for a spec.
// Writes DIR/<type>/{geometry.json, summary.json, profile.csv, drawing.svg}, each atomically.
#include <cmath>
#include "geometry/angles.hpp"
#include <cstdio>
#include <memory>
#include <vector>

#include <unistd.h>

#include "objectives/evaluate.hpp"
#include "synth/io/atomic_file.hpp"
#include "synth/cli/commands.hpp"
#include "synth/io/input_error.hpp"
#include "synth/search/synthesize.hpp"
#include "synth/output/status_words.hpp"
#include "synth/output/text_table.hpp"
#include "synth/output/type_outputs.hpp"
#include "synth/spec_file/read_spec.hpp"

namespace vj::cli {

namespace {

struct SynthArgs {
  std::string spec, output;
  bool quiet = false, force = false;
};

int run_synth(const SynthArgs& a) {
  const Spec spec = read_spec_file(a.spec);  // validates everything before any work
  const std::string dir = a.output.empty() ? "out/" + spec.name : a.output;
  const WritePolicy policy{a.force};
  std::vector<std::string> files;
  for (const std::string& t : spec.types)
    for (std::string& f : type_output_files(t, spec)) files.push_back(std::move(f));
  check_output_set(dir, files, "-o", policy);
  const bool tty = !a.quiet && ::isatty(STDERR_FILENO);
  Progress progress;
  if (tty) progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  int status = 0;
  for (const std::string& d : spec.defaults_used) std::fprintf(stderr, "note: %s: the default (not in the spec)\n", d.c_str());
  const std::vector<SynthResult> results = synthesize_all(spec, progress);  // in the spec's order
  OutputSet out(dir, policy);  // no manifest until every file is written
  // The table first, in words and computed widths; each failing type's reasons after it.
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> errors;
  auto deg = [](double rad) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", rad * kRadToDeg);
    return std::string(b);
  };
  for (std::size_t t = 0; t < results.size(); ++t) {
    const SynthResult& r = results[t];
    char secs[32];
    std::snprintf(secs, sizeof secs, "%.2f", r.seconds);
    const bool built = !r.geometry.joint.contacts.empty();
    const bool rated = r.outcome != Outcome::none_exists && r.outcome != Outcome::cannot_be_built;
    // The status wrapped, so that the table fits 100 columns (issue 25).
    rows.push_back({spec.types[t], wrap_words(status_words(r), 28), !rated ? "-" : r.nominal_violations.empty() ? deg(r.nominal_objective) : "infeasible",
                    r.ok ? deg(r.objective) : "-", built ? deg(r.eval.max_rotation) : "-",
                    built ? (r.measures.escapes ? "escapes (>= 45)" : deg(r.measures.reachable_upper)) : "-",
                    std::to_string(r.evaluations), secs});
    if (!r.ok) {
      // No valid design: an error, and only the summary is written for the type (what it breaks,
      // what admits a design); no geometry that could be taken for a design.
      std::string e = spec.types[t] + ": " + (r.outcome == Outcome::none_exists ? "no valid design exists: " : r.outcome == Outcome::none_found ? "no valid design found in " + std::to_string(r.evaluations) + " evaluations: " : "") +
                      (r.outcome == Outcome::cannot_be_built ? status_words(r) + ": " + r.message : r.finding);
      if (r.outcome == Outcome::none_found && !r.loads.carried && !r.loads.failure.empty()) e += "\n  its loads: " + r.loads.failure;
      for (const Advice& ad : r.advice) e += "\n  advice: " + ad.words + (ad.verified && r.outcome == Outcome::none_found ? ": the design found then meets every constraint" : "");
      if (r.outcome == Outcome::none_found && r.advice.empty())
        e += "\n  no change of max_size, radius.max, thickness or the allowable stresses makes the design found valid";
      errors.push_back(e);
      status = 1;
      write_type_summary(out, r, spec);
      continue;
    }
    write_type_outputs(out, r, spec);
  }
  std::printf("%s", text_table({"type", "status", "nominal\n[deg]", "result\n[deg]", "slice\n[deg]", "reachable <=\n[deg]",
                                "evaluations", "seconds"}, rows).c_str());
  std::printf("wrote %s/<type>/ for each valid type (summary.json alone for the others),\nand %s/manifest.json last\n",
              dir.c_str(), dir.c_str());
  std::fflush(stdout);  // the table, then the reasons
  for (const std::string& e : errors) std::fprintf(stderr, "error: %s\n", e.c_str());
  return status;
}
}  // namespace

void register_synth(CLI::App& app, Action& action) {
  auto args = std::make_shared<SynthArgs>();
  CLI::App* c = app.add_subcommand("synth", "Synthesize the best joint of each requested type for a spec (NLopt)");
  c->add_option("SPEC", args->spec, "spec file (JSON; specs/README.md)")->required();
  c->add_option("-o,--output", args->output, "output directory (default out/<spec name>)");
  c->add_flag("-q,--quiet", args->quiet, "no progress lines");
  add_force_flag(c, args->force);
  c->callback([&action, args] { action = [args] { return run_synth(*args); }; });
}

}  // namespace vj::cli
