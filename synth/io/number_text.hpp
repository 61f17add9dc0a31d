// Numbers as outputs show them: no "-0" (a rotation of minus zero is zero), and angles in degrees
// without the last bit of a radian round trip (60, not 59.99999999999999).
#pragma once
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "geometry/angles.hpp"

namespace vj {

inline double no_negative_zero(double v) { return v == 0.0 ? 0.0 : v; }

// A value for a message: six significant digits ("0.05", "1.2e-07").
inline std::string format_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", no_negative_zero(v));
  return b;
}

// rad in degrees, rounded to 1e-12 deg.
inline double degrees_shown(double rad) { return no_negative_zero(std::round(rad * kRadToDeg * 1e12) / 1e12); }

// A document for people's eyes (a terminal line): every number to six significant digits, so a
// sweep's 89.0000000000001 reads 89 (files keep every digit).
inline nlohmann::json for_people(nlohmann::json j) {
  if (j.is_number_float()) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", no_negative_zero(j.get<double>()));
    j = std::strtod(b, nullptr);
  } else if (j.is_structured()) {
    for (auto& v : j) v = for_people(v);
  }
  return j;
}

// Every -0 in an output document made 0 (our own documents: a few levels deep).
inline void tidy_zeros(nlohmann::json& j) {
  if (j.is_number_float()) j = no_negative_zero(j.get<double>());
  else if (j.is_structured())
    for (auto& v : j) tidy_zeros(v);
}

}  // namespace vj
