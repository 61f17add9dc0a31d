// CAD-ready profiles: the stationary link's walls as LINE entities on layer
// STATIONARY_LINK and the moving link's pins as CIRCLE entities (at pose q = 0) on layer
// MOVING_LINK_PINS, in the geometry's own unit, which $INSUNITS states (`length_unit`: "mm", "cm",
// "m", "in"; "" writes 0, unitless), through dxflib. The DXF is written to a temporary name and
// renamed.
#pragma once
#include <string>
#include <vector>

#include "objectives/joint.hpp"

namespace vj {

void export_dxf(const Joint& j, const std::string& path, const std::string& length_unit);

// What a DXF file holds, read back through dxflib (for tests and checks).
struct DxfContent {
  struct Line { std::string layer; Vec2 a, b; };
  struct Circle { std::string layer; Vec2 center; double radius; };
  std::vector<std::string> layers;
  std::vector<Line> lines;
  std::vector<Circle> circles;
};
DxfContent read_dxf(const std::string& path);

}  // namespace vj
