// An analysis's line chart (synth/analysis/analysis.hpp: LineChart, data only) drawn as SVG for the
// report: each series a polyline in its own colour, axes with round ticks, a legend.
#pragma once
#include <string>

#include "synth/analysis/analysis.hpp"

namespace vj {

std::string line_chart_svg(const LineChart& chart, int width_px = 760, int height_px = 320);

}  // namespace vj
