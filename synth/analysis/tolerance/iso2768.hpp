// ISO 2768-1 general tolerances (the title-block note "ISO 2768-m"): the permissible deviation
// of a linear or angular dimension with no tolerance of its own, by class.
//   linear [mm], by nominal size:    0.5-3  3-6  6-30  30-120  120-400  400-1000  1000-2000  2000-4000
//     f (fine)                       0.05   0.05  0.1   0.15    0.2      0.3       0.5        -
//     m (medium)                     0.1    0.1   0.2   0.3     0.5      0.8       1.2        2
//     c (coarse)                     0.2    0.3   0.5   0.8     1.2      2         3          4
//     v (very coarse)                -      0.5   1     1.5     2.5      4         6          8
//   angular, by the shorter leg [mm]: up to 10   10-50   50-120   120-400   over 400
//     f, m                           1 deg    30'     20'      10'       5'
//     c                              1.5 deg  1 deg   30'      15'       10'
//     v                              3 deg    2 deg   1 deg    30'       20'
// Sizes below 0.5 mm have no general tolerance in the standard (the drawing must give one); they
// are refused here, as are the table's empty cells and sizes above 4,000 mm.
#pragma once
#include <optional>
#include <string>

namespace vj {

// "f", "m", "c", "v".
bool is_iso2768_class(const std::string& c);

// The plus/minus deviation [mm] of a linear dimension of `size_mm`; nullopt where the table has none.
std::optional<double> iso2768_linear_mm(const std::string& cls, double size_mm);

// The plus/minus deviation [rad] of an angle whose shorter leg is `leg_mm` long.
std::optional<double> iso2768_angular_rad(const std::string& cls, double leg_mm);

}  // namespace vj
