#include "synth/analysis/tolerance/iso2768.hpp"

#include <cmath>

#include "geometry/angles.hpp"

namespace vj {

namespace {
int class_index(const std::string& c) {
  if (c == "f") return 0;
  if (c == "m") return 1;
  if (c == "c") return 2;
  if (c == "v") return 3;
  return -1;
}
constexpr double kNone = -1.0;
}  // namespace

bool is_iso2768_class(const std::string& c) { return class_index(c) >= 0; }

std::optional<double> iso2768_linear_mm(const std::string& cls, double size_mm) {
  static const double upper[8] = {3, 6, 30, 120, 400, 1000, 2000, 4000};
  static const double dev[4][8] = {
      {0.05, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5, kNone},
      {0.1, 0.1, 0.2, 0.3, 0.5, 0.8, 1.2, 2.0},
      {0.2, 0.3, 0.5, 0.8, 1.2, 2.0, 3.0, 4.0},
      {kNone, 0.5, 1.0, 1.5, 2.5, 4.0, 6.0, 8.0},
  };
  const int c = class_index(cls);
  if (c < 0 || !(size_mm >= 0.5)) return std::nullopt;
  for (int k = 0; k < 8; ++k)
    if (size_mm <= upper[k]) return dev[c][k] == kNone ? std::nullopt : std::optional<double>(dev[c][k]);
  return std::nullopt;
}

std::optional<double> iso2768_angular_rad(const std::string& cls, double leg_mm) {
  static const double upper[5] = {10, 50, 120, 400, INFINITY};
  // In minutes of arc.
  static const double minutes[4][5] = {
      {60, 30, 20, 10, 5},
      {60, 30, 20, 10, 5},
      {90, 60, 30, 15, 10},
      {180, 120, 60, 30, 20},
  };
  const int c = class_index(cls);
  if (c < 0 || !(leg_mm >= 0.0)) return std::nullopt;
  for (int k = 0; k < 5; ++k)
    if (leg_mm <= upper[k]) return minutes[c][k] / 60.0 * kDegToRad;
  return std::nullopt;
}

}  // namespace vj
