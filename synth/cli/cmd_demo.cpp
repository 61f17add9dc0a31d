// `vjsynth demo`: the main job on its embedded default: the thesis's P2P2 joint of Appendix A.2
// (ch1 = ch2 = 1, theta = 76 deg, r = .1), evaluated exactly, with its files under out/.
#include <cstdio>
#include <memory>

#include "objectives/evaluate.hpp"
#include "synth/io/atomic_file.hpp"
#include "synth/cli/commands.hpp"
#include "synth/io/evaluation_json.hpp"
#include "synth/joints/p2p2.hpp"

namespace vj::cli {

namespace {
int run_demo(const std::string& dir, bool force) {
  const WritePolicy policy{force};
  check_output_dir(dir, "-o");
  for (const char* f : {"geometry.json", "evaluation.json", "profile.csv"}) check_output_file(dir + "/" + f, "-o", policy);
  const GeometryFile g = make_p2p2(a2_params());
  const Evaluation ev = evaluate_exact(g.joint);
  write_file_atomic(dir + "/geometry.json", geometry_to_json(g).dump(2) + "\n", policy);
  write_file_atomic(dir + "/evaluation.json", evaluation_to_json(g.joint, ev).dump(2) + "\n", policy);
  write_file_atomic(dir + "/profile.csv", profile_csv(ev), policy);
  std::printf("The thesis's P2P2 joint of Appendix A.2 (ch1 = ch2 = 1, theta = 76 deg, r = 0.1):\n%s", evaluation_summary(g.joint, ev).c_str());
  std::printf("wrote %s/geometry.json, %s/evaluation.json, %s/profile.csv\n", dir.c_str(), dir.c_str(), dir.c_str());
  return 0;
}
}  // namespace

void register_demo(CLI::App& app, Action& action) {
  auto dir = std::make_shared<std::string>("out/a2");
  auto force = std::make_shared<bool>(false);
  CLI::App* c = app.add_subcommand("demo", "The main job on its default: evaluate the thesis's A.2 P2P2 joint, write out/a2/");
  c->add_option("-o,--output", *dir, "output directory (default out/a2)");
  add_force_flag(c, *force);
  c->callback([&action, dir, force] { action = [dir, force] { return run_demo(*dir, *force); }; });
}

}  // namespace vj::cli
