// The geometry file: a stable contract between generators, the evaluator and users.
//   theta_deg  number in (0, 90)                    translation angle [deg]
//   walls      [{points: [[x, y], ...], closed: bool}]   world frame [length]
//   contacts   [{name, center: [x, y], radius}]     moving frame at q = 0 [length]
//   window     optional [lo, hi]                    x-range to analyse [length]
//   generator  optional {type, variation, parameters}: how the joint was made (kept as is)
// Reading validates everything and reports every problem at once (InputError).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "objectives/joint.hpp"

namespace vj {

// What a geometry file may hold (README, "Limits"): beyond these the evaluator's cost (each slice
// scans every edge for every contact) or a CAD writer's fixed buffers are no longer safe, so the
// file is refused with exit 2 before any work.
constexpr std::size_t kMaxContacts = 64;        // contacts of the moving link
constexpr std::size_t kMaxWallPoints = 20000;   // wall points, all walls together
constexpr double kMaxCoordinate = 1e9;          // |x|, |y| of any point, center or window end; radius

struct GeometryFile {
  Joint joint;
  nlohmann::json generator;  // null when absent
  // The file's length unit ("units": {"length": ...}): "mm", "cm", "m" or "in"; "" when the file
  // states none (the thesis's joint units). Synthesized joints are in mm, as their specs are.
  std::string length_unit;
};

// The length units a geometry file may state.
const std::vector<std::string>& length_units();
// The unit for people: the file's, or "joint units" when it states none.
inline std::string unit_words(const GeometryFile& g) { return g.length_unit.empty() ? "joint units" : g.length_unit; }

GeometryFile parse_geometry(const std::string& text, const std::string& source_name);
GeometryFile read_geometry_file(const std::string& path);
nlohmann::json geometry_to_json(const GeometryFile& g);

}  // namespace vj
