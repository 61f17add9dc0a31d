// The geometry file: a stable contract between generators, the evaluator and users.
//   theta_deg  number in (0, 90)                    translation angle [deg]
//   walls      [{points: [[x, y], ...], closed: bool}]   world frame [length]
//   contacts   [{name, center: [x, y], radius}]     moving frame at q = 0 [length]
//   window     optional [lo, hi]                    x-range to analyse [length]
//   generator  optional {type, variation, parameters}: how the joint was made (kept as is)
// Reading validates everything and reports every problem at once (InputError).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "objectives/joint.hpp"

namespace vj {

struct GeometryFile {
  Joint joint;
  nlohmann::json generator;  // null when absent
};

GeometryFile parse_geometry(const std::string& text, const std::string& source_name);
GeometryFile read_geometry_file(const std::string& path);
nlohmann::json geometry_to_json(const GeometryFile& g);

}  // namespace vj
