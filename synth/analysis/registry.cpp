// The analyses vjsynth knows (synth/analysis/analysis.hpp): one line each.
#include <mutex>

#include "synth/analysis/analysis.hpp"
#include "synth/analysis/drive/drive_analysis.hpp"
#include "synth/analysis/flex/flex_analysis.hpp"
#include "synth/analysis/tolerance/tolerance_analysis.hpp"

namespace vj {

namespace {
struct Registry {
  std::vector<std::unique_ptr<Analysis>> owned;
  std::vector<const Analysis*> list;
  void add(std::unique_ptr<Analysis> a) {
    list.push_back(a.get());
    owned.push_back(std::move(a));
  }
};
Registry& registry() {
  static Registry* r = [] {
    auto* reg = new Registry;
    reg->add(make_tolerance_analysis());
    reg->add(make_drive_analysis());
    reg->add(make_flex_analysis());
    return reg;
  }();
  return *r;
}
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

const std::vector<const Analysis*>& analyses() { return registry().list; }

const Analysis* find_analysis(const std::string& name) {
  for (const Analysis* a : analyses())
    if (a->name() == name) return a;
  return nullptr;
}

void register_analysis(std::unique_ptr<Analysis> a) {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  registry().add(std::move(a));
}

}  // namespace vj
