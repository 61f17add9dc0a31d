// What a drive study is asked (the `friction` object of a spec, or `vjsynth drive`'s flags;
// docs/drive.md): the friction coefficient, where the actuator pushes, the loads, the poses.
//   mu           Coulomb coefficient between the pins and the stationary link, 0 to 10
//   actuator_at  [x, y] in the moving frame [the geometry's length unit]; default the reference point
//   loads        [{name, force: [fx, fy] (world frame), moment (counter-clockwise), point: [x, y]
//                (moving frame)}]; from a spec, its load cases (synth/search/spec_analyses.cpp)
//   poses        points of the desired path, evenly over the window, 2 to 10,000 (default 200)
//   require      constraints synthesis keeps: ["no_jamming"] (the critical friction above mu)
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry/vec2.hpp"
#include "synth/io/json_check.hpp"

namespace vj {

// The largest force, moment or coordinate a load case may have (a spec's are far below).
constexpr double kMaxLoad = 1e9;

struct DriveLoad {
  std::string name;
  Vec2 force;           // world frame [load unit]
  double moment = 0.0;  // counter-clockwise [load unit x length]
  Vec2 point;           // moving frame [length]
};

struct DriveRequest {
  double mu = 0.0;
  Vec2 actuator_at;
  std::vector<DriveLoad> loads;
  int poses = 200;
  bool no_jamming = false;
};

DriveRequest parse_drive_request(const nlohmann::json& section, const std::string& path, JsonCheck& ck);

}  // namespace vj
