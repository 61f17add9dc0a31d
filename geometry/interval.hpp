// A closed interval of the real line, and the small operations the slice computations need.
#pragma once
#include <algorithm>
#include <limits>
#include <vector>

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

// Sorts v by lo and merges the intervals that overlap or touch, in place.
inline void sort_and_merge(std::vector<Interval>& v) {
  std::sort(v.begin(), v.end(), [](const Interval& p, const Interval& q) { return p.lo < q.lo; });
  std::size_t k = 0;
  for (const Interval& s : v) {
    if (k > 0 && s.lo <= v[k - 1].hi) v[k - 1].hi = std::max(v[k - 1].hi, s.hi);
    else v[k++] = s;
  }
  v.resize(k);
}

}  // namespace vj
