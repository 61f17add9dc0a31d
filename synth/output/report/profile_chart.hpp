// The rotation profile psi_max(x) along the desired path as an SVG chart (thesis figure 6.7):
// the largest rotation each way the link can take at each reference-point x, in degrees.
#pragma once
#include <string>

#include "objectives/evaluation.hpp"

namespace vj {

struct ProfileChartOptions {
  std::string title;          // first line of the caption
  std::string x_unit = "mm";  // unit of the reference point's x, for the axis label
  int width_px = 640, height_px = 300;
};

std::string profile_chart_svg(const Evaluation& ev, const ProfileChartOptions& opt);

}  // namespace vj
