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
#include "synth/output/type_outputs.hpp"

namespace vj::cli {

namespace {

struct SynthArgs {
  std::string spec, output;
  bool quiet = false;
};

int run_synth(const SynthArgs& a) {
  const Spec spec = read_spec_file(a.spec);  // validates everything before any work
  const std::string dir = a.output.empty() ? "out/" + spec.name : a.output;
  check_output_dir(dir, "-o");
  const bool tty = !a.quiet && ::isatty(STDERR_FILENO);
  Progress progress;
  if (tty) progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  int status = 0;
  const std::vector<SynthResult> results = synthesize_all(spec, progress);  // in the spec's order
  OutputSet out(dir);  // no manifest until every file is written
  std::printf("%-5s %-26s %-10s %-10s %-12s %-9s %s\n", "type", "status", "nominal", "result", "slice/reach", "evals", "seconds");
  for (std::size_t t = 0; t < results.size(); ++t) {
    const std::string& type = spec.types[t];
    const SynthResult& r = results[t];
    char line[320], nominal[32], result[32];
    // The objective in degrees, or "invalid" where it is a penalty (a broken constraint).
    if (r.nominal_violations.empty()) std::snprintf(nominal, sizeof nominal, "%.4g", r.nominal_objective * kRadToDeg);
    else std::snprintf(nominal, sizeof nominal, "invalid");
    if (r.ok) std::snprintf(result, sizeof result, "%.4g", r.objective * kRadToDeg);
    else std::snprintf(result, sizeof result, "invalid");
    std::snprintf(line, sizeof line, "%-5s %-26s %-10s %-10s %.3g/%-7.3g %-9d %.2f\n", type.c_str(), r.status.c_str(),
                  nominal, result, r.eval.max_rotation * kRadToDeg,
                  r.measures.reachable_upper * kRadToDeg, r.evaluations, r.seconds);
    std::printf("%s", line);
    if (!r.ok) {
      std::fprintf(stderr, "error: %s: %s\n", type.c_str(), r.message.c_str());
      status = 1;
      continue;  // a violated constraint is an error: nothing is written for this type
    }
    write_type_outputs(out, r, spec);
  }
  out.finish("synth " + spec.name);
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
