// `vjsynth doe`: the small design of experiments of thesis figures 6.5 (P1P1) and 6.8 (P2P2).
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "synth/cli/commands.hpp"
#include "synth/search/doe.hpp"
#include "synth/io/input_error.hpp"

namespace vj::cli {

namespace {
struct DoeArgs {
  std::string type = "P2P2";
  bool json = false;
};

int run_doe_cmd(const DoeArgs& a) {
  // Levels where every combination can be built (P1P1 variation 3 needs ch1 cos(theta) > 2r).
  std::vector<DoeFactor> factors = {{"radius", {0.05, 0.10, 0.15}}, {"theta_deg", {60.0, 70.0, 80.0}}};
  int variation = 1;
  if (a.type == "P2P2") {
    factors.push_back({"ratio", {0.75, 1.0, 1.25}});
  } else if (a.type == "P1P1") {
    variation = 3;
    factors[1].levels = {50.0, 60.0, 70.0};
  }
  else throw InputError({"--type: expected P1P1 or P2P2 (the thesis's two studies), got \"" + a.type + "\""});
  const DoeResult r = run_doe(a.type, variation, factors, JointParams{});
  nlohmann::json out = {{"type", r.type}, {"variation", r.variation}};
  nlohmann::json fs = nlohmann::json::array();
  for (std::size_t f = 0; f < r.factors.size(); ++f)
    fs.push_back({{"factor", r.factors[f].name}, {"levels", r.factors[f].levels}, {"mean_rotation_deg", r.level_means[f]},
                  {"main_effect_deg", r.main_effect[f]}});
  out["factors"] = fs;
  nlohmann::json runs = nlohmann::json::array();
  for (const DoeRun& run : r.runs) runs.push_back({{"levels", run.levels}, {"valid", run.valid}, {"max_undesired_rotation_deg", run.max_rotation_deg}});
  out["runs"] = runs;
  if (a.json) {
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  std::size_t valid = 0;
  for (const DoeRun& run : r.runs) valid += run.valid;
  std::printf("%s variation %d: %zu runs (%zu valid), maximum undesired rotation [deg]\n", r.type.c_str(), r.variation,
              r.runs.size(), valid);
  std::printf("%-10s %-24s %-30s %s\n", "factor", "levels", "mean rotation per level", "main effect");
  for (const nlohmann::json& f : fs) {
    std::string lv, mv;
    char b[32];
    for (double v : f["levels"]) { std::snprintf(b, sizeof b, "%g ", v); lv += b; }
    for (double v : f["mean_rotation_deg"]) { std::snprintf(b, sizeof b, "%.3f ", v); mv += b; }
    std::printf("%-10s %-24s %-30s %.3f\n", f["factor"].get<std::string>().c_str(), lv.c_str(), mv.c_str(), f["main_effect_deg"].get<double>());
  }
  return 0;
}
}  // namespace

void register_doe(CLI::App& app, Action& action) {
  auto args = std::make_shared<DoeArgs>();
  CLI::App* c = app.add_subcommand("doe", "Main effects of radius, angle (and width ratio) on the undesired rotation (thesis figures 6.5, 6.8)");
  c->add_option("--type", args->type, "P1P1 (radius x angle) or P2P2 (radius x angle x ratio) (default P2P2)");
  c->add_flag("--json", args->json, "print JSON");
  c->callback([&action, args] { action = [args] { return run_doe_cmd(*args); }; });
}

}  // namespace vj::cli
