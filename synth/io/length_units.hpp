// Length units of geometry files and drawings ("mm", "cm", "m", "in"; "" when a file states none)
// and the change from one to another (issue 26, item 2): a geometry file's `units.length` and a
// DXF's $INSUNITS are converted whenever both state a unit, never assumed equal.
#pragma once
#include <string>
#include <vector>

#include "objectives/joint.hpp"

namespace vj {

// Millimetres per unit: mm 1, cm 10, m 1000, in 25.4 (exact, by definition); 0 for "" or another.
double mm_per_unit(const std::string& unit);

// Every length multiplied by k > 0: wall points, contact centres and shapes, the window.
void scale_walls(std::vector<Wall>& walls, double k);
Joint scaled_joint(Joint j, double k);

}  // namespace vj
