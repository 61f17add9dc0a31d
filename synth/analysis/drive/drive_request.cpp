#include "synth/analysis/drive/drive_request.hpp"

#include <cmath>

namespace vj {

using nlohmann::json;

DriveRequest parse_drive_request(const json& section, const std::string& path, JsonCheck& ck) {
  DriveRequest r;
  if (!section.is_object()) {
    ck.fail(path, "an object", &section);
    return r;
  }
  ck.only(section, path, {"mu", "actuator_at", "loads", "poses", "require"});
  if (const json* q = ck.member(section, path, "require", false)) {
    if (!q->is_array()) ck.fail(path + ".require", "an array: [\"no_jamming\"]", q);
    else
      for (std::size_t k = 0; k < q->size(); ++k) {
        const std::string at = path + ".require[" + std::to_string(k) + "]";
        if ((*q)[k] == "no_jamming") r.no_jamming = true;
        else ck.fail(at, "\"no_jamming\"", &(*q)[k]);
      }
  }
  const std::string p = path + ".";
  if (const auto mu = ck.number(ck.member(section, path, "mu", true), p + "mu")) {
    if (*mu >= 0.0 && *mu <= 10.0) r.mu = *mu;
    else ck.fail(p + "mu", "a friction coefficient from 0 to 10", &section["mu"]);
  }
  if (const json* a = ck.member(section, path, "actuator_at", false))
    if (const auto v = ck.point(a, p + "actuator_at")) r.actuator_at = *v;
  if (const json* n = ck.member(section, path, "poses", false))
    if (const auto v = ck.whole(n, p + "poses", 2, 10000)) r.poses = *v;
  const json* loads = ck.member(section, path, "loads", true);
  if (loads && (!loads->is_array() || loads->empty() || loads->size() > 64)) ck.fail(p + "loads", "an array of 1 to 64 load cases", loads);
  else if (loads)
    for (std::size_t k = 0; k < loads->size(); ++k) {
      const std::string at = p + "loads[" + std::to_string(k) + "]";
      const json& l = (*loads)[k];
      if (!l.is_object()) {
        ck.fail(at, "an object {name, force, moment, point}", &l);
        continue;
      }
      ck.only(l, at, {"name", "force", "moment", "point"});
      DriveLoad d;
      d.name = ck.name(ck.member(l, at, "name", true), at + ".name").value_or("");
      d.force = ck.point(ck.member(l, at, "force", true), at + ".force").value_or(Vec2{});
      if (const json* m = ck.member(l, at, "moment", false)) d.moment = ck.number(m, at + ".moment").value_or(0.0);
      if (const json* q = ck.member(l, at, "point", false)) d.point = ck.point(q, at + ".point").value_or(Vec2{});
      // Past these the equilibrium's least squares lose every digit (a 1e308 load read as no load).
      auto big = [](Vec2 v) { return !(std::fabs(v.x) <= kMaxLoad && std::fabs(v.y) <= kMaxLoad); };
      if (big(d.force)) ck.fail(at + ".force", "components within +-1e9", &l["force"]);
      if (!(std::fabs(d.moment) <= kMaxLoad)) ck.fail(at + ".moment", "a moment within +-1e9", &l["moment"]);
      if (big(d.point)) ck.fail(at + ".point", "coordinates within +-1e9", &l["point"]);
      r.loads.push_back(d);
    }
  return r;
}

}  // namespace vj
