// An analysis's bar chart (synth/analysis/analysis.hpp: BarChart, data only) drawn as SVG for the
// report: one horizontal bar per label, its value and unit beside it, the axis from 0.
#pragma once
#include <string>

#include "synth/analysis/analysis.hpp"

namespace vj {

std::string bar_chart_svg(const BarChart& chart, int width_px = 760);

}  // namespace vj
