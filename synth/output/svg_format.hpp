// Small helpers shared by the SVG writers (drawings, charts, slices).
#pragma once
#include <cmath>
#include <cstdio>
#include <string>

namespace vj {

// An SVG coordinate: two decimals (a hundredth of a pixel).
inline std::string svg_num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

// A tick label: at most 4 significant digits, no "-0".
inline std::string svg_num_short(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", std::fabs(v) < 1e-12 ? 0.0 : v);
  return b;
}

// A round length at or above `target` (> 0): 1, 2 or 5 times a power of ten (scale bars, ticks).
inline double nice_length(double target) {
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= target) return m * p;
  return 10.0 * p;
}

}  // namespace vj
