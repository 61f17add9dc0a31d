#include "objectives/reach_lower.hpp"

#include <cmath>
#include <deque>
#include <unordered_map>

#include "objectives/link_slice.hpp"

namespace vj::reach {

void LowerGrid::run(int level, Interval box, long long budget) {
  const long long nx = static_cast<long long>(nx_) << level, m = static_cast<long long>(m_) << level;
  const double dx = std::ldexp(win_.width() / nx_, -level), dp = std::ldexp(limit_ / m_, -level);
  auto xat = [&](long long i) { return i == nx ? win_.hi : win_.lo + static_cast<double>(i) * dx; };
  auto pat = [&](long long r) { return r == m ? limit_ : (r == -m ? -limit_ : static_cast<double>(r) * dp); };
  const long long ia = std::max<long long>(0, static_cast<long long>(std::floor((box.lo - win_.lo) / dx)));
  const long long ib = std::min<long long>(nx, static_cast<long long>(std::ceil((box.hi - win_.lo) / dx)));
  struct Slot { std::vector<Interval> ys; std::vector<int> proved; };
  std::unordered_map<long long, Slot> slots;
  auto slot = [&](long long i, long long r) -> Slot& {
    const long long key = i * (2 * m + 1) + (r + m);
    auto it = slots.find(key);
    if (it != slots.end()) return it->second;
    Slot s;
    feasible_link_y(j_, xat(i), pat(r), so_, s.ys);
    s.proved.assign(s.ys.size(), -1);
    ++work_;
    return slots.emplace(key, std::move(s)).first->second;
  };
  std::deque<int> queue;
  auto prove = [&](long long i, long long r, Slot& sl, std::size_t k, int parent) {
    Proved p{{xat(i), midpoint(sl.ys[k]), pat(r)}, sl.ys[k], level, i, r, parent};
    if (!std::isfinite(p.pose.y)) p.pose.y = std::isfinite(sl.ys[k].lo) ? sl.ys[k].lo : (std::isfinite(sl.ys[k].hi) ? sl.ys[k].hi : 0.0);
    sl.proved[k] = static_cast<int>(nodes_.size());
    nodes_.push_back(p);
    queue.push_back(sl.proved[k]);
  };
  // Seeds: nodes proved on coarser grids coincide with points of this one (dyadic refinement).
  const std::size_t before = nodes_.size();
  for (std::size_t n = 0; n < before; ++n) {
    const Proved q = nodes_[n];  // a copy: prove() grows nodes_
    // Multiplied, not shifted: r (a rotation row) is negative below psi = 0, and a left shift of a
    // negative value is undefined in C++17 (UBSan's report).
    const long long scale = 1LL << (level - q.level), i = q.i * scale, r = q.r * scale;
    if (i < ia || i > ib) continue;
    Slot& sl = slot(i, r);
    for (std::size_t k = 0; k < sl.ys.size(); ++k)
      if (sl.proved[k] < 0 && sl.ys[k].lo <= q.pose.y && q.pose.y <= sl.ys[k].hi) prove(i, r, sl, k, static_cast<int>(n));
  }
  for (long long i = ia; i <= ib; ++i) {
    Slot& sl = slot(i, 0);
    const double yd = desired_y(j_, xat(i));
    for (std::size_t k = 0; k < sl.ys.size(); ++k)
      if (sl.proved[k] < 0 && sl.ys[k].lo - so_.tol <= yd && yd <= sl.ys[k].hi + so_.tol) prove(i, 0, sl, k, -1);
  }
  while (!queue.empty() && work_ < budget && escape_ < 0) {
    const int id = queue.front();
    queue.pop_front();
    const Proved n = nodes_[id];
    if (n.r == m || n.r == -m) { escape_ = id; break; }
    for (int di = -1; di <= 1; ++di)
      for (int dr = -1; dr <= 1; ++dr) {
        const long long i2 = n.i + di, r2 = n.r + dr;
        if ((di == 0 && dr == 0) || i2 < ia || i2 > ib || r2 < -m || r2 > m) continue;
        Slot& sl = slot(i2, r2);
        for (std::size_t k = 0; k < sl.ys.size(); ++k)
          if (sl.proved[k] < 0 && connected(n, xat(i2), pat(r2), sl.ys[k])) prove(i2, r2, sl, k, id);
      }
  }
}

bool LowerGrid::connected(const Proved& a, double x2, double psi2, const Interval& s) const {
  const double tol = so_.tol;
  const Interval o = intersect(a.s, s);
  if (!o.empty() && std::isfinite(o.lo) && std::isfinite(o.hi)) {
    const double y = midpoint(o);
    if (x2 == a.pose.x && rotation_clear(j_, x2, y, a.pose.psi, psi2, tol)) return true;
    if (pose_move_clear(j_, Pose{a.pose.x, y, a.pose.psi}, Pose{x2, y, psi2}, tol)) return true;
  }
  if (!std::isfinite(midpoint(a.s)) || !std::isfinite(midpoint(s))) return false;
  if (pose_move_clear(j_, Pose{a.pose.x, midpoint(a.s), a.pose.psi}, Pose{x2, midpoint(s), psi2}, tol)) return true;
  return x2 == a.pose.x && slide_clear(j_, x2, midpoint(a.s), a.pose.psi, midpoint(s), psi2, tol);
}

}  // namespace vj::reach
