// `vjsynth eval FILE`: evaluate a geometry file with the exact method or the grid method.
#include <cmath>
#include "geometry/angles.hpp"
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <sstream>

#include "objectives/evaluate.hpp"
#include "objectives/grid_method.hpp"
#include "objectives/reachable.hpp"
#include "synth/io/atomic_file.hpp"
#include "synth/cli/commands.hpp"
#include "synth/io/eval_settings.hpp"
#include "synth/io/evaluation_json.hpp"
#include "cad/drawn_walls.hpp"
#include "synth/io/drawn_bracket.hpp"
#include "synth/io/geometry_file.hpp"
#include "synth/io/input_error.hpp"
#include "synth/io/length_units.hpp"

namespace vj::cli {

namespace {

struct EvalArgs {
  std::string file, method = "exact", profile_csv, window, grid_size = "300x300x200", grid_x, grid_y,
                    grid_psi_deg = "-3:3";
  bool json = false, grid_y_relative = false, no_reachable = false, quiet = false, force = false;
  double reach_tol_deg = 1e-3;
  double play_probe = kDefaultPlayProbeRel;
  long long reach_max_work = ReachOptions{}.max_work;
  double psi_limit_deg = 45.0;
  std::string walls_dxf, layer = "STATIONARY_LINK";
  std::optional<double> chord_tol;  // absent: 1e-4 of the joint's size
  std::optional<double> join_tol;   // absent: 1e-5 of the joint's size
  bool strict = false, no_drawn_bracket = false;
  int samples = 60;
};

void parse_grid_size(const std::string& s, GridOptions& g) {
  int nx, ny, np;
  char c;
  std::istringstream is(s);
  char x1, x2;
  if (!(is >> nx >> x1 >> ny >> x2 >> np) || x1 != 'x' || x2 != 'x' || (is >> c) || nx < 1 || ny < 1 || np < 1)
    throw InputError({"--grid-size: expected NXxNYxNPSI with positive whole numbers (e.g. 300x300x200), got \"" + s + "\""});
  g.nx = nx; g.ny = ny; g.npsi = np;
}

int run_eval(const EvalArgs& a) {
  if (!a.profile_csv.empty()) check_output_file(a.profile_csv, "--profile", WritePolicy{a.force});
  GeometryFile g = read_geometry_file(a.file);
  std::vector<std::string> dxf_warnings;
  nlohmann::json dxf_read;   // how the drawing was read (docs/cad.md, "How close the walls read are to the walls drawn")
  double deviation = 0.0;    // walls read within this of the walls drawn [the geometry's unit]
  if (!a.walls_dxf.empty()) {
    // The stationary link from a CAD drawing instead of the file's walls (its contacts kept);
    // what was not read exactly is said, before any work; --strict makes it an error.
    DrawnWallsOptions wo;
    wo.layer = a.layer;
    wo.chord_tol = a.chord_tol;
    wo.join_tol = a.join_tol;
    wo.strict = a.strict;
    DrawnWalls d = walls_from_dxf(g, a.walls_dxf, wo);
    g = std::move(d.geometry);
    deviation = d.deviation;
    for (const std::string& w : d.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    for (const std::string& n : d.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
    dxf_warnings = d.warnings;
    dxf_read = drawn_walls_json(d);
  } else if (a.layer != "STATIONARY_LINK" || a.chord_tol || a.join_tol || a.strict || a.no_drawn_bracket) {
    throw InputError({"--layer, --chord-tol, --join-tol, --strict, --no-drawn-bracket: expected with --walls-dxf only"});
  }
  EvalSettings settings;  // checked in the units given, before any work (the grid method's too)
  settings.psi_limit_deg = a.psi_limit_deg;
  settings.samples = a.samples;
  settings.reachable = !a.no_reachable;
  settings.reach_tol_deg = a.reach_tol_deg;
  settings.reach_max_work = a.reach_max_work;
  settings.play_probe = a.play_probe;
  if (!a.window.empty()) {
    auto [lo, hi] = parse_range(a.window, "--window");
    settings.window = Interval{lo, hi};
  }
  if (auto p = settings.problems(FieldStyle::cli); !p.empty()) throw InputError(p);
  Evaluation ev;
  nlohmann::json out;
  std::string after_summary;  // the reachable bracket and the play probe, after the slice summary
  const auto say = progress_printer(a.quiet);
  if (a.method == "exact") {
    say("evaluating " + a.file + ": slice measure" + (settings.reachable ? ", then the reachable rotation's bracket" : "") + " ...");
    const EvalRun run = run_evaluation(g.joint, settings, FieldStyle::cli);
    ev = run.slice;
    out = eval_run_json(g, run);
    if (run.has_reach) after_summary = reachable_summary(run.reach_options, run.reach, run.measures);
    after_summary += play_probe_summary(run.play_probe, unit_words(g));
    // A warning about the drawing found after the evaluation: printed and listed, an error with --strict.
    auto drawing_warning = [&](const std::string& w) {
      if (a.strict) throw InputError({a.walls_dxf + ": " + w + " (strict)"});
      std::fprintf(stderr, "warning: %s\n", w.c_str());
      dxf_warnings.push_back(w);
    };
    if (deviation > 0.0 && a.no_drawn_bracket && run.slice.blocked) drawing_warning(block_unchecked_warning(deviation, unit_words(g)));
    if (deviation > 0.0 && !a.no_drawn_bracket) {
      // The drawing's own answer, bracketed: the chords and joins stand within `deviation` of it.
      say("bracketing the drawing's answer: contacts grown and shrunk by " + std::to_string(deviation) + " ...");
      const DrawnBracket b = drawn_bracket(g.joint, deviation, run.slice.blocked, settings, FieldStyle::cli);
      // "Blocked" is the walls read's answer, not the drawing's.
      if (block_undecided(b)) drawing_warning(block_undecided_warning(b, unit_words(g)));
      after_summary += drawn_bracket_summary(b, unit_words(g));
      dxf_read["drawn_bracket"] = drawn_bracket_to_json(b);
    }
  } else {
    std::string source;
    GridOptions go = default_grid(g.joint, resolve_window(g.joint, std::nullopt, &source));
    parse_grid_size(a.grid_size, go);
    if (!a.grid_x.empty()) { auto [lo, hi] = parse_range(a.grid_x, "--grid-x"); go.x = {lo, hi}; }
    if (!a.grid_y.empty()) { auto [lo, hi] = parse_range(a.grid_y, "--grid-y"); go.y = {lo, hi}; go.y_relative = a.grid_y_relative; }
    auto [plo, phi] = parse_range(a.grid_psi_deg, "--grid-psi-deg");
    go.psi = {plo * kDegToRad, phi * kDegToRad};
    say("evaluating " + a.file + " by the grid method: " + std::to_string(static_cast<long long>(go.nx) * go.ny * go.npsi) + " poses ...");
    ev = evaluate_grid(g.joint, go);
    out = evaluation_to_json(g.joint, ev);
    out["length_unit"] = g.length_unit.empty() ? nlohmann::json() : nlohmann::json(g.length_unit);
  }
  if (!a.walls_dxf.empty()) {
    out["walls_dxf_warnings"] = dxf_warnings;  // what the drawing held that was not read
    out["walls_dxf"] = dxf_read;
  }
  if (!a.profile_csv.empty()) write_file_atomic(a.profile_csv, profile_csv(ev), WritePolicy{a.force});
  if (a.json) {
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("%s%s", evaluation_summary(g.joint, ev, unit_words(g)).c_str(), after_summary.c_str());
  }
  return 0;
}
}  // namespace

void register_eval(CLI::App& app, Action& action) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* c = app.add_subcommand("eval", "Evaluate a geometry file: blocked check, maximum undesired rotation and translation");
  c->add_option("FILE", args->file, "geometry file (JSON)")->required();
  c->add_flag("--json", args->json, "print one JSON object on stdout instead of the summary");
  c->add_flag("-q,--quiet", args->quiet, "no progress line (there is none anyway when stderr is not a terminal)");
  c->add_option("--profile", args->profile_csv, "write the psi profile as CSV to this file");
  add_force_flag(c, args->force);
  c->add_option("--method", args->method, "exact (default) or grid (the thesis's brute force, Appendix A.2)")
      ->check(CLI::IsMember({"exact", "grid"}));
  c->add_option("--window", args->window, "exact method: x-range LO:HI to analyse (default: the file's, else from the geometry)");
  c->add_option("--walls-dxf", args->walls_dxf, "take the stationary link from this DXF instead of FILE's walls "
                                                "(LINEs, ARCs, CIRCLEs, ELLIPSEs, SPLINEs, polylines, INSERTs; closed loops are plates)");
  c->add_option("--layer", args->layer, "with --walls-dxf: the layer the walls are on (default STATIONARY_LINK, as export writes)");
  c->add_flag("--strict", args->strict, "with --walls-dxf: every warning about the drawing (an entity not read, a chain that does not "
                                       "close) is an error (exit 2)");
  c->add_option("--chord-tol", args->chord_tol, "with --walls-dxf: largest distance from a curve (ellipse, spline; arcs and circles too for contacts that are not circles) to the arcs or chords it is read as, in FILE's unit (default 1e-4 of the joint's size)");
  c->add_option("--join-tol", args->join_tol, "with --walls-dxf: ends closer than this are joined, in FILE's unit (default 1e-5 of the joint's size); the largest gap joined is reported");
  c->add_flag("--no-drawn-bracket", args->no_drawn_bracket, "with --walls-dxf: skip the bracket of the drawing's own answer (two more evaluations, contacts grown and shrunk by the walls' certified distance from the drawing)");
  c->add_option("--samples", args->samples, "exact method: coarse x samples of the profile (default 60)");
  c->add_option("--psi-limit-deg", args->psi_limit_deg, "rotation at which the link counts as unconstrained [deg] (default 45)");
  c->add_flag("--no-reachable", args->no_reachable, "exact method: skip the reachable rotation in (x, y, psi)");
  c->add_option("--reach-tol-deg", args->reach_tol_deg, "reachable rotation: width of the certified bracket to reach [deg] (default 0.001)");
  c->add_option("--play-probe", args->play_probe,
                "exact method: play added to every contact, relative to the joint's size, to check that the answer does not hang on play no workshop can make (default 1e-9; 0: no check; docs/evaluator.md)");
  c->add_option("--reach-max-work", args->reach_max_work, "reachable rotation: work limit (cells + nodes + trials) after which the bracket is reported as it stands");
  c->add_option("--grid-size", args->grid_size, "grid method: NXxNYxNPSI (default 300x300x200, the thesis's)");
  c->add_option("--grid-x", args->grid_x, "grid method: x window LO:HI (default: the exact method's window)");
  c->add_option("--grid-y", args->grid_y, "grid method: y window LO:HI, absolute as in A.2 (default: +-0.2 scale about y_d)");
  c->add_flag("--grid-y-relative", args->grid_y_relative, "grid method: --grid-y is an offset from the desired path y_d(x)");
  c->add_option("--grid-psi-deg", args->grid_psi_deg, "grid method: psi window LO:HI [deg] (default -3:3, A.2's)");
  // An option of one method given with the other means nothing: refused, not ignored.
  c->callback([&action, args, c] {
    std::vector<std::string> wrong;
    const bool grid = args->method == "grid";
    for (const char* o : {"--grid-size", "--grid-x", "--grid-y", "--grid-y-relative", "--grid-psi-deg"})
      if (!grid && c->count(o) > 0) wrong.push_back(std::string(o) + ": a grid-method option; expected with --method grid");
    for (const char* o : {"--window", "--samples", "--no-reachable", "--play-probe", "--reach-tol-deg", "--reach-max-work", "--walls-dxf"})
      if (grid && c->count(o) > 0) wrong.push_back(std::string(o) + ": an exact-method option; expected without --method grid");
    action = [args, wrong]() -> int {
      if (!wrong.empty()) throw InputError(wrong);  // from the action, so main reports it (exit 2)
      return run_eval(*args);
    };
  });
}

}  // namespace vj::cli
