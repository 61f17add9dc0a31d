// A closed interval of the real line, and the small operations the slice computations need.
#pragma once
#include <algorithm>
#include <limits>

namespace vj {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Interval {
  double lo = 0.0;  // lower end (may be -inf)
  double hi = 0.0;  // upper end (may be +inf); an interval with lo > hi is empty
  bool empty() const { return lo > hi; }
  double width() const { return hi - lo; }
  bool contains(double v) const { return lo <= v && v <= hi; }
};

inline double midpoint(const Interval& s) { return 0.5 * (s.lo + s.hi); }

inline Interval intersect(Interval a, Interval b) {
  return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
}

}  // namespace vj
