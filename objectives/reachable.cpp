#include "objectives/reachable.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <deque>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "geometry/angles.hpp"
#include "geometry/vertical_slice.hpp"
#include "objectives/evaluate.hpp"
#include "objectives/link_slice.hpp"
#include "objectives/rotation_extent.hpp"

namespace vj {

std::string ReachOptions::invalid_reason() const {
  std::ostringstream os;
  if (!(psi_limit > 0.0 && psi_limit <= 3.14159265358979)) os << "psi_limit: expected (0, pi], got " << psi_limit;
  else if (!(tol > 0.0 && tol < psi_limit)) os << "tol: expected (0, psi_limit), got " << tol;
  else if (!(tol_rel > 0.0 && tol_rel < 1e-3)) os << "tol_rel: expected (0, 1e-3), got " << tol_rel;
  else if (window && !(window->lo < window->hi)) os << "window: expected lo < hi";
  else if (max_work < 1000) os << "max_work: expected at least 1000, got " << max_work;
  return os.str();
}

namespace {

// The range of cos over [a, b] (b - a < 2 pi).
Interval cos_range(double a, double b) {
  double lo = std::min(std::cos(a), std::cos(b)), hi = std::max(std::cos(a), std::cos(b));
  for (double k = std::ceil(a / kPi); k * kPi <= b; k += 1.0) {  // extrema at multiples of pi
    const double v = std::fmod(std::fabs(k), 2.0) == 0.0 ? 1.0 : -1.0;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {lo, hi};
}

void merge_sorted(std::vector<Interval>& v) {
  std::sort(v.begin(), v.end(), [](const Interval& p, const Interval& q) { return p.lo < q.lo; });
  std::size_t k = 0;
  for (const Interval& s : v) {
    if (k > 0 && s.lo <= v[k - 1].hi) v[k - 1].hi = std::max(v[k - 1].hi, s.hi);
    else v[k++] = s;
  }
  v.resize(k);
}

// The heights y at which the horizontal run from (u0, y) to (u1, y) lies inside closed wall w:
// inside at u0 (even-odd crossings, shrunk by tol at each end) and crossed by no edge. Exact for
// any simple polygon, convex or not; appended to `out` unsorted.
void always_inside(const Wall& w, double u0, double u1, double tol, std::vector<Interval>& out) {
  thread_local std::vector<double> crossings;
  thread_local std::vector<Interval> cuts;
  crossings.clear();
  cuts.clear();
  for (std::size_t e = 0; e < w.edge_count(); ++e) {
    const Vec2 a = w.edge_start(e), b = w.edge_end(e);
    if ((a.x <= u0) != (b.x <= u0)) crossings.push_back(a.y + (u0 - a.x) * (b.y - a.y) / (b.x - a.x));
    const double xl = std::max(u0, std::min(a.x, b.x)), xr = std::min(u1, std::max(a.x, b.x));
    if (xl > xr) continue;
    if (a.x == b.x) { cuts.push_back({std::min(a.y, b.y), std::max(a.y, b.y)}); continue; }
    const double ya = a.y + (xl - a.x) * (b.y - a.y) / (b.x - a.x), yb = a.y + (xr - a.x) * (b.y - a.y) / (b.x - a.x);
    cuts.push_back({std::min(ya, yb) - tol, std::max(ya, yb) + tol});
  }
  if (crossings.size() < 2) return;
  std::sort(crossings.begin(), crossings.end());
  merge_sorted(cuts);
  for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
    double lo = crossings[k] + tol;
    const double hi = crossings[k + 1] - tol;
    for (const Interval& c : cuts) {
      if (c.hi < lo) continue;
      if (c.lo > hi) break;
      if (c.lo > lo) out.push_back({lo, c.lo});
      lo = std::max(lo, c.hi);
    }
    if (lo < hi) out.push_back({lo, hi});
  }
}

// The y blocked for a circle of radius rho at EVERY vertical line X in [u0, u1], merged and sorted
// (a subset of it, which is all a superset of the free y needs). Each segment's capsule is convex,
// so what it blocks on every line of [u0, u1] is the intersection of what it blocks on the two
// extreme lines; a closed wall also blocks what is inside it all along the run.
void always_blocked(const std::vector<Wall>& walls, double rho, double u0, double u1, double tol,
                    std::vector<Interval>& out) {
  out.clear();
  for (const Wall& w : walls) {
    for (std::size_t e = 0; e < w.edge_count(); ++e) {
      const Vec2 a = w.edge_start(e), b = w.edge_end(e);
      if (u0 <= std::min(a.x, b.x) - rho || u1 >= std::max(a.x, b.x) + rho) continue;  // misses a line
      const Interval c0 = capsule_on_vertical_line(a, b, rho, u0), c1 = capsule_on_vertical_line(a, b, rho, u1);
      if (c0.empty() || c1.empty()) continue;
      const Interval both = intersect(c0, c1);
      if (!both.empty()) out.push_back(both);
    }
    if (w.closed) always_inside(w, u0, u1, tol, out);
  }
  merge_sorted(out);
}

// A superset of the feasible y of the reference point over the cell [x0, x1] x [p0, p1]: for each
// contact, y such that y + v lies outside what is always blocked for some v the contact's offset
// takes in the cell; the contacts taken independently, intersected.
void cell_superset(const Joint& j, double x0, double x1, double p0, double p1, double tol, std::vector<Interval>& out) {
  thread_local std::vector<Interval> blocked, next;
  out.assign(1, Interval{-kInf, kInf});
  for (const Contact& c : j.contacts) {
    const double rho = norm(c.center), phi = std::atan2(c.center.y, c.center.x);
    const Interval cx = cos_range(phi + p0, phi + p1), sy = cos_range(phi + p0 - 0.5 * kPi, phi + p1 - 0.5 * kPi);
    const double u0 = x0 + rho * cx.lo, u1 = x1 + rho * cx.hi;
    const double v_lo = rho * sy.lo, v_hi = rho * sy.hi;
    always_blocked(j.walls, c.radius - tol, u0, u1, tol, blocked);
    next.clear();
    double lo = -kInf;
    for (std::size_t k = 0; k <= blocked.size(); ++k) {
      const double hi = k < blocked.size() ? blocked[k].lo : kInf;
      const Interval room{lo - v_hi, hi - v_lo};  // y with y + v in the room for some v
      for (const Interval& s : out) {
        const Interval q = intersect(s, room);
        if (!q.empty()) next.push_back(q);
      }
      if (k < blocked.size()) lo = blocked[k].hi;
    }
    merge_sorted(next);  // shifted rooms may overlap
    out.swap(next);
    if (out.empty()) return;
  }
}

// ---- upper bound: a tree of cells, flood-filled from the desired path ---------------------------

struct Cell {
  Cell(double a, double b, double c, double d) : x0(a), x1(b), p0(c), p1(d) {}
  double x0, x1, p0, p1;
  int kid = -1;                // the first of two children (kid, kid + 1), or -1 for a leaf
  char made_by = 0;            // the axis of the split that made it: 'x', 'p', or 0 for a root
  bool computed = false;
  std::vector<Interval> ys;    // superset of the feasible y over the cell
  std::vector<int> seen;       // per interval: the round that reached it
  std::vector<std::pair<int, int>> from;  // per interval: the (cell, interval) it was reached from
};

class UpperTree {
 public:
  // nx root columns; root rows of height dp from psi = 0 (the last ones clipped at +-limit).
  UpperTree(const Joint& j, Interval win, double limit, double tol, int nx, double dp)
      : j_(j), win_(win), limit_(limit), tol_(tol), nx_(nx), dp_(dp) {
    dx_ = win.width() / nx;
    m_ = static_cast<int>(std::ceil(limit / dp - 1e-9));
    for (int i = 0; i < nx; ++i)
      for (int r = 0; r < 2 * m_; ++r) cells_.emplace_back(x(i), x(i + 1), p(r), p(r + 1));
  }

  struct Component {
    double hi_up = 0.0, hi_down = 0.0;     // highest p1 / lowest p0 of the component's cells
    double translation = 0.0;              // largest |y - y_d| over the component's intervals
    std::vector<std::pair<int, int>> frontier;  // (cell, interval) past the threshold, reached from below it
  };

  // The flood fill of this round over the current leaves, in two phases: first within the cells
  // that stay inside [-thr_down, thr_up] (collecting the cells past it that this part reaches: the frontier),
  // then on from the frontier, for the component's full extent.
  Component flood(double thr_up, double thr_down) {
    ++round_;
    Component c;
    std::deque<std::pair<int, int>> queue, later;
    thread_local std::vector<int> near;
    auto past = [thr_up, thr_down](const Cell& k) { return k.p1 > thr_up || k.p0 < -thr_down; };
    auto visit = [&](int id, int q, int from_id, int from_q) {
      Cell& k = cells_[id];
      k.seen[q] = round_;
      k.from[q] = {from_id, from_q};
      if (past(k)) {
        later.push_back({id, q});
        c.frontier.push_back({id, q});
      } else {
        queue.push_back({id, q});
      }
    };
    leaves_touching(win_.lo, win_.hi, 0.0, 0.0, near);
    for (int id : near) {
      ensure(id);
      const Cell& k = cells_[id];
      const Interval path{desired_y(j_, k.x0) - tol_, desired_y(j_, k.x1) + tol_};  // y_d is non-decreasing
      for (std::size_t q = 0; q < k.ys.size(); ++q)
        if (!intersect(k.ys[q], path).empty()) visit(id, static_cast<int>(q), -1, -1);
    }
    bool phase2 = false;
    while (true) {
      if (queue.empty()) {
        if (later.empty()) break;
        phase2 = true;
        queue.swap(later);
      }
      const auto [id, q] = queue.front();
      queue.pop_front();
      const Interval s = cells_[id].ys[q];
      const Cell& k = cells_[id];
      c.hi_up = std::max(c.hi_up, k.p1);
      c.hi_down = std::min(c.hi_down, k.p0);
      const double ya = desired_y(j_, k.x0), yb = desired_y(j_, k.x1);
      c.translation = std::max(c.translation, std::max(s.hi - ya, yb - s.lo));
      leaves_touching(k.x0, k.x1, k.p0, k.p1, near);
      for (int n : near) {
        if (n == id) continue;
        ensure(n);
        const Cell& o = cells_[n];
        for (std::size_t q2 = 0; q2 < o.ys.size(); ++q2)
          if (o.seen[q2] != round_ && !intersect(s, o.ys[q2]).empty()) {
            if (phase2) {  // past the frontier: no longer sorted by phase
              cells_[n].seen[q2] = round_;
              cells_[n].from[q2] = {id, q};
              queue.push_back({n, static_cast<int>(q2)});
            } else {
              visit(n, static_cast<int>(q2), id, q);
            }
          }
      }
    }
    return c;
  }

  // The chain of cells the flood reached (cell, interval) through, back to the desired path.
  std::vector<int> chain(int id, int q) const {
    std::vector<int> out;
    while (id >= 0) {
      out.push_back(id);
      const auto f = cells_[id].from[q];
      id = f.first;
      q = f.second;
    }
    return out;
  }

  // Splits a leaf in x or in psi, whichever empties more of the children (or, failing that,
  // shrinks their supersets more): a flat wall decides nothing by x, a steep one much.
  void split(int id) {
    if (cells_[id].kid >= 0) return;
    const Cell c = cells_[id];
    const double xm = 0.5 * (c.x0 + c.x1), pm = 0.5 * (c.p0 + c.p1);
    Cell ax[2] = {{c.x0, xm, c.p0, c.p1}, {xm, c.x1, c.p0, c.p1}};
    Cell ap[2] = {{c.x0, c.x1, c.p0, pm}, {c.x0, c.x1, pm, c.p1}};
    for (Cell* k : {&ax[0], &ax[1], &ap[0], &ap[1]}) compute(*k, &c);
    const double yref = desired_y(j_, xm), span = 4.0 * joint_scale(j_);
    auto score = [&](const Cell (&k)[2]) {
      double worst = 0.0;
      int empty = 0;
      for (const Cell& h : k) {
        if (h.ys.empty()) ++empty;
        double measure = 0.0;
        for (const Interval& s : h.ys) measure += std::max(0.0, std::min(s.hi, yref + span) - std::max(s.lo, yref - span));
        worst = std::max(worst, measure);
      }
      return std::pair<int, double>{empty, -worst};
    };
    const auto sx = score(ax), sp = score(ap);
    // Neither empties more: alternate the axes (a kd-tree), so that a long cell along a straight
    // channel, where x decides nothing, stays long; roots by their shape.
    const bool alternate = c.made_by == 0 ? (c.x1 - c.x0) > arm() * (c.p1 - c.p0) : c.made_by == 'p';
    const bool by_x = sx.first != sp.first ? sx.first > sp.first : alternate;
    cells_[id].kid = static_cast<int>(cells_.size());
    cells_.push_back(by_x ? ax[0] : ap[0]);
    cells_.push_back(by_x ? ax[1] : ap[1]);
    cells_[cells_.size() - 2].made_by = cells_[cells_.size() - 1].made_by = by_x ? 'x' : 'p';
  }

  const Cell& cell(int id) const { return cells_[id]; }
  long long work() const { return work_; }

 private:
  double x(int i) const { return i == nx_ ? win_.hi : win_.lo + i * dx_; }
  double p(int r) const { return r == 0 ? -limit_ : (r == 2 * m_ ? limit_ : std::clamp((r - m_) * dp_, -limit_, limit_)); }
  double arm() const {
    double a = 0.0;
    for (const Contact& c : j_.contacts) a = std::max(a, norm(c.center));
    return a > 0.0 ? a : 1.0;
  }

  void compute(Cell& k, const Cell* parent) {
    cell_superset(j_, k.x0, k.x1, k.p0, k.p1, tol_, k.ys);
    ++work_;
    if (parent) {  // the child lies inside the parent: its feasible y lies in both supersets
      thread_local std::vector<Interval> both;
      both.clear();
      for (const Interval& a : k.ys)
        for (const Interval& b : parent->ys) {
          const Interval q = intersect(a, b);
          if (!q.empty()) both.push_back(q);
        }
      k.ys = both;
      merge_sorted(k.ys);
    }
    k.seen.assign(k.ys.size(), 0);
    k.from.assign(k.ys.size(), {-1, -1});
    k.computed = true;
  }
  void ensure(int id) {
    if (!cells_[id].computed) compute(cells_[id], nullptr);
  }

  // Every leaf whose closed rectangle meets [x0, x1] x [p0, p1]. Cell edges are inherited by copy
  // from the bisection that made them, so neighbours compare equal exactly.
  void leaves_touching(double x0, double x1, double p0, double p1, std::vector<int>& out) const {
    out.clear();
    const int i0 = std::max(0, static_cast<int>(std::floor((x0 - win_.lo) / dx_)) - 1);
    const int i1 = std::min(nx_ - 1, static_cast<int>(std::floor((x1 - win_.lo) / dx_)) + 1);
    const int r0 = std::max(0, static_cast<int>(std::floor(p0 / dp_)) + m_ - 1);
    const int r1 = std::min(2 * m_ - 1, static_cast<int>(std::floor(p1 / dp_)) + m_ + 1);
    thread_local std::vector<int> stack;
    for (int i = i0; i <= i1; ++i)
      for (int r = r0; r <= r1; ++r) {
        stack.assign(1, i * 2 * m_ + r);
        while (!stack.empty()) {
          const int id = stack.back();
          stack.pop_back();
          const Cell& c = cells_[id];
          if (c.x1 < x0 || c.x0 > x1 || c.p1 < p0 || c.p0 > p1) continue;
          if (c.kid < 0) out.push_back(id);
          else { stack.push_back(c.kid); stack.push_back(c.kid + 1); }
        }
      }
  }

  const Joint& j_;
  Interval win_;
  double limit_, tol_;
  int nx_, m_;
  double dx_ = 0.0, dp_ = 0.0;
  std::vector<Cell> cells_;
  int round_ = 0;
  long long work_ = 0;
};

// ---- lower bound: certified moves between exact slice intervals, on ever finer grids -----------

struct Proved {
  Pose pose;       // (x, middle of the interval, psi)
  Interval s;      // the exact feasible y-interval at (x, psi)
  int level = 0;   // grid level and indices, so that finer grids find it again
  long long i = 0, r = 0;
  int parent = -1; // the node it was reached from (-1: on the desired path)
};

class LowerGrid {
 public:
  LowerGrid(const Joint& j, Interval win, double limit, double tol, int nx, int m)
      : j_(j), win_(win), limit_(limit), so_{tol}, nx_(nx), m_(m) {}

  // Searches level `level` over the x-range `box`, from the desired path there and from every node
  // proved before that lies on this grid. Stops early at `budget` nodes or on reaching the limit.
  void run(int level, Interval box, long long budget) {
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
      const long long i = q.i << (level - q.level), r = q.r << (level - q.level);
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

  // A proved move from node a to the interval s at (x2, psi2).
  bool connected(const Proved& a, double x2, double psi2, const Interval& s) const {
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

  const std::vector<Proved>& nodes() const { return nodes_; }
  int escape() const { return escape_; }
  long long work() const { return work_; }

 private:
  const Joint& j_;
  Interval win_;
  double limit_;
  SliceOptions so_;
  int nx_, m_;
  std::vector<Proved> nodes_;
  int escape_ = -1;
  long long work_ = 0;
};

// The smallest power of two n with total / n <= step (at least `floor`).
int dyadic_count(double total, double step, int floor, int cap) {
  int n = floor;
  while (n < cap && total / n > step) n *= 2;
  return n;
}

// A feasible pose at (x, psi) nearest y_ref, for showing where a bound is attained.
Pose pose_at(const Joint& j, double x, double psi, double y_ref, double tol) {
  std::vector<Interval> ys;
  feasible_link_y(j, x, psi, SliceOptions{tol}, ys);
  Pose q{x, y_ref, psi};
  double gap = kInf;
  for (const Interval& s : ys) {
    const double y = std::clamp(y_ref, s.lo, s.hi);
    if (std::fabs(y - y_ref) < gap) { gap = std::fabs(y - y_ref); q.y = std::isfinite(y) ? y : y_ref; }
  }
  return q;
}

}  // namespace

ReachResult reachable_rotation(const Joint& j, const Evaluation& ev, const ReachOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  ReachResult res;
  const Interval win = opt.window ? *opt.window : ev.window;
  res.window = win;
  const double limit = opt.psi_limit, tol = opt.tol;
  const double tol_len = opt.tol_rel * joint_scale(j);
  auto finish = [&]() -> ReachResult& {
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  };

  // Lower bound 1: the slice measure's certified profile (when it analysed the same window).
  const bool same_window = ev.window.lo == win.lo && ev.window.hi == win.hi;
  if (same_window) {
    for (const ProfilePoint& pt : ev.profile) {
      if (pt.psi_plus > res.up_lo) { res.up_lo = pt.psi_plus; res.up_pose = {pt.x, desired_y(j, pt.x), pt.psi_plus}; }
      if (pt.psi_minus < res.down_lo) { res.down_lo = pt.psi_minus; res.down_pose = {pt.x, desired_y(j, pt.x), pt.psi_minus}; }
      if (std::isfinite(pt.translation)) res.translation_lo = std::max(res.translation_lo, pt.translation);
    }
    if (ev.rotation_unbounded) {  // the slice continuation itself reached the limit: proved
      res.escapes = true;
      res.up_lo = std::max(res.up_lo, std::min(limit, ev.psi_limit));
      res.up_hi = limit;
      res.down_hi = -limit;
      res.tight = true;
      res.translation_hi = kInf;
      res.witness = {Pose{ev.unbounded_x, desired_y(j, ev.unbounded_x), 0.0}};
      return finish();
    }
  }

  res.upper_available = true;
  for (const Contact& c : j.contacts) res.upper_available = res.upper_available && c.radius > tol_len;

  // Resolution from the geometry: grid columns about the smallest contact radius apart (the
  // width of the features that make rotation), rows fine enough to see the slice measure's value.
  double r_min = kInf, arm = 0.0;
  for (const Contact& c : j.contacts) { r_min = std::min(r_min, c.radius); arm = std::max(arm, norm(c.center)); }
  const double scale = joint_scale(j);
  const double feature = std::max(std::isfinite(r_min) ? r_min : scale, scale / 64.0);
  const double lo0 = std::max(res.up_lo, -res.down_lo);
  const int grid_nx = dyadic_count(win.width(), feature, 4, 1 << 14);
  const int grid_m = dyadic_count(limit, std::max(lo0 / 8.0, 0.05 * kDegToRad), 8, 1 << 14);
  LowerGrid lower(j, win, limit, tol_len, grid_nx, grid_m);
  int level = -1;
  Interval box = win;

  auto absorb_lower = [&]() {
    for (const Proved& p : lower.nodes()) {
      if (p.pose.psi > res.up_lo) { res.up_lo = p.pose.psi; res.up_pose = p.pose; }
      if (p.pose.psi < res.down_lo) { res.down_lo = p.pose.psi; res.down_pose = p.pose; }
      const double yd = desired_y(j, p.pose.x);
      if (std::isfinite(p.s.lo) && std::isfinite(p.s.hi))
        res.translation_lo = std::max(res.translation_lo, std::max(p.s.hi - yd, yd - p.s.lo));
    }
  };
  // Lifts the highest proved nodes of each side by the certified continuation at their x, then
  // climbs along x: from the component's intervals a little below the top (tol), a straight
  // move at that fixed psi to a neighbouring x (pose_move_clear: no rotation, so no margin), and
  // the continuation up from there; a step that gains is kept and doubled, one that does not is
  // halved. Every
  // pose it reaches is joined to a proved node by certified moves.
  ExtentOptions eo;
  eo.psi_limit = limit;
  eo.psi_tol = std::min(1e-10, 0.01 * tol);
  eo.slice.tol = tol_len;
  const double x_floor = 1e-7 * scale;
  auto record = [&](int dir, double x, double psi, double y_ref) {
    if (dir > 0 && psi > res.up_lo) { res.up_lo = psi; res.up_pose = pose_at(j, x, psi, y_ref, tol_len); }
    if (dir < 0 && psi < res.down_lo) { res.down_lo = psi; res.down_pose = pose_at(j, x, psi, y_ref, tol_len); }
  };
  auto climb = [&](int dir, double x, std::vector<Interval> seed, double seed_psi, double step) {
    ExtentResult top = rotation_extent_from(j, x, seed, seed_psi, dir, eo);
    res.trials += top.trials;
    if (top.reached_limit) return;
    double psi_top = top.psi;
    record(dir, x, psi_top, midpoint(seed.front()));
    std::vector<Interval> ys;
    for (int it = 0; it < 100 && step > x_floor; ++it) {
      const double below = dir * std::max(dir * seed_psi, dir * psi_top - tol);
      ExtentOptions stop = eo;
      stop.psi_limit = std::fabs(below);
      const ExtentResult at = rotation_extent_from(j, x, seed, seed_psi, dir, stop);
      res.trials += at.trials;
      if (!at.reached_limit) return;  // cannot happen: the continuation passed there before
      bool gained = false;
      for (double sgn : {+1.0, -1.0}) {
        const double x2 = x + sgn * step;
        if (x2 < win.lo || x2 > win.hi) continue;
        feasible_link_y(j, x2, below, eo.slice, ys);
        ++res.trials;
        for (const Interval& n : ys) {
          if (!std::isfinite(n.lo) || !std::isfinite(n.hi)) continue;
          const bool joined = std::any_of(at.last.begin(), at.last.end(), [&](const Interval& s) {
            return std::isfinite(midpoint(s)) &&
                   pose_move_clear(j, Pose{x, midpoint(s), below}, Pose{x2, midpoint(n), below}, tol_len);
          });
          if (!joined) continue;
          const ExtentResult up = rotation_extent_from(j, x2, {n}, below, dir, eo);
          res.trials += up.trials;
          if (up.reached_limit) return;
          if (dir * up.psi > dir * psi_top + 1e-3 * tol) {
            x = x2;
            seed = {n};
            seed_psi = below;
            psi_top = up.psi;
            record(dir, x, psi_top, midpoint(n));
            gained = true;
            break;
          }
        }
        if (gained) break;
      }
      step *= gained ? 2.0 : 0.5;  // a line search: grow while it gains
    }
  };
  auto lift = [&]() {
    const double dx_level = std::ldexp(win.width() / grid_nx, -std::max(level, 0));
    for (int dir : {+1, -1}) {
      // Only a side whose upper bound is still undecided is worth the climb.
      const double side_lo = opt.each_side ? (dir > 0 ? res.up_lo : -res.down_lo) : res.rotation();
      if ((dir > 0 ? res.up_hi : -res.down_hi) <= side_lo + tol && res.rounds > 0) continue;
      std::vector<int> order;
      for (int k = 0; k < static_cast<int>(lower.nodes().size()); ++k)
        if (dir * lower.nodes()[k].pose.psi > 0.0) order.push_back(k);
      const std::size_t top = std::min<std::size_t>(order.size(), 1);
      std::partial_sort(order.begin(), order.begin() + top, order.end(), [&](int a, int b) {
        return dir * lower.nodes()[a].pose.psi > dir * lower.nodes()[b].pose.psi;
      });
      for (std::size_t t = 0; t < top; ++t) {
        const Proved p = lower.nodes()[order[t]];
        climb(dir, p.pose.x, {p.s}, p.pose.psi, dx_level);
      }
    }
  };
  auto witness = [&](int id) {
    std::vector<Pose> path;
    for (int k = id; k >= 0; k = lower.nodes()[k].parent) path.push_back(lower.nodes()[k].pose);
    std::reverse(path.begin(), path.end());
    return path;
  };
  auto total_work = [&](const UpperTree* up) { return (up ? up->work() : 0) + lower.work() + res.trials; };

  if (!res.upper_available) {
    // No superset to bound with point contacts: the lower bound alone, one grid level.
    lower.run(0, win, opt.max_work);
    res.levels = 1;
    absorb_lower();
    if (lower.escape() >= 0) { res.escapes = true; res.witness = witness(lower.escape()); }
    else lift();
    res.up_hi = limit;
    res.down_hi = -limit;
    res.may_escape = !res.escapes;
    res.translation_hi = kInf;
    res.tight = res.escapes;
    res.nodes = lower.work();
    return finish();
  }

  // Upper bound: root cells a few contact sizes wide, rows at most half the rotation known so far.
  const int tree_nx = dyadic_count(win.width(), 4.0 * scale, 1, 1 << 12);
  // A row boundary just past the proved rotation (half the tolerance above it), so that no root
  // row straddles the cut all along a channel where nothing turns.
  const double cut = lo0 + 0.5 * tol;
  const double tree_dp = cut / std::ceil(cut / std::max(0.5 * lo0, 0.25 * kDegToRad));
  UpperTree upper(j, win, limit, tol_len, tree_nx, tree_dp);
  long long upper_at_last_level = 0;
  UpperTree::Component comp;
  const double x_small = tol * std::max(arm, 1e-3 * scale);  // a rotation tol moves a contact this far
  while (true) {
    const double lo_all = res.rotation();
    // Thresholds past which a cell is undecided: the overall rotation's, or each side's own.
    const double thr_up = (opt.each_side ? res.up_lo : lo_all) + tol, thr_down = (opt.each_side ? -res.down_lo : lo_all) + tol;
    comp = upper.flood(thr_up, thr_down);
    ++res.rounds;
    res.up_hi = std::max(comp.hi_up, res.up_lo);
    res.down_hi = std::min(comp.hi_down, res.down_lo);
    res.translation_hi = std::max(comp.translation, res.translation_lo);
    const bool decided = opt.each_side ? res.up_hi - res.up_lo <= tol && res.down_lo - res.down_hi <= tol
                                       : res.rotation_upper() - lo_all <= tol;
    if (decided) { res.tight = true; break; }
    if (lo_all >= opt.stop_above) {
      res.stopped_by = "stop_above: the proved rotation passed the caller's cut";
      break;
    }
    if (total_work(&upper) > opt.max_work) {
      res.stopped_by = "max_work: " + std::to_string(opt.max_work) + " cells, nodes and continuation trials";
      break;
    }
    // Spend on the lower bound what the upper bound has spent since its last level (at least
    // once the upper bound has done some work): either may be the loose one.
    if (upper.work() - upper_at_last_level > 2 * lower.work() + 1000) {
      double ux0 = kInf, ux1 = -kInf;
      for (const auto& [id, q] : comp.frontier) {
        ux0 = std::min(ux0, upper.cell(id).x0);
        ux1 = std::max(ux1, upper.cell(id).x1);
      }
      ++level;
      const double margin = 4.0 * std::ldexp(win.width() / grid_nx, -level);
      box = level == 0 ? win : Interval{std::max(win.lo, ux0 - margin), std::min(win.hi, ux1 + margin)};
      lower.run(level, box, lower.work() + std::max<long long>(upper.work(), 2000) + 2 * (upper.work() - upper_at_last_level));
      upper_at_last_level = upper.work();
      res.levels = level + 1;
      absorb_lower();
      if (lower.escape() >= 0) {
        res.escapes = true;
        res.up_lo = std::max(res.up_lo, lower.nodes()[lower.escape()].pose.psi);
        res.down_lo = std::min(res.down_lo, lower.nodes()[lower.escape()].pose.psi);
        res.witness = witness(lower.escape());
        res.up_hi = limit;
        res.down_hi = -limit;
        res.tight = true;
        break;
      }
      lift();
      continue;  // the threshold moved: flood again
    }
    // Split the frontier: the cells where the component first passes the threshold. A frontier
    // cell whose centre holds a truly feasible pose in its interval cannot be emptied by
    // splitting: either the component truly rises there (the lower bound must catch up) or the
    // cell belongs to a feasible region that the flood reached through a neck of coarser cells
    // below the threshold (a leak). Cut its chain then: the coarser cells it was reached through.
    // Likewise once a frontier cell is finer than the tolerance.
    std::vector<int> to_split;
    std::vector<Interval> exact;
    int chains = 0;
    for (const auto& [id, q] : comp.frontier) {
      const Cell& c = upper.cell(id);
      const double h = c.p1 - c.p0, w = c.x1 - c.x0;
      bool feasible = h <= 0.125 * tol && w <= x_small;
      if (!feasible) {
        // The middle of the part of the cell past the threshold: a cell straddling it may hold
        // feasible poses below it, which say nothing.
        const double p_test = c.p1 > thr_up ? 0.5 * (std::max(c.p0, thr_up) + c.p1) : 0.5 * (c.p0 + std::min(c.p1, -thr_down));
        feasible_link_y(j, 0.5 * (c.x0 + c.x1), p_test, SliceOptions{tol_len}, exact);
        ++res.trials;
        const Interval sup = c.ys[q];
        feasible = std::any_of(exact.begin(), exact.end(), [&](const Interval& e) { return !intersect(e, sup).empty(); });
      }
      if (!feasible) { to_split.push_back(id); continue; }
      if (chains >= 16) continue;
      ++chains;
      const std::vector<int> path = upper.chain(id, q);
      bool any = false;
      for (int k : path) {
        const Cell& a = upper.cell(k);
        if (k != id && (a.p1 - a.p0 >= 4.0 * h || a.x1 - a.x0 >= 4.0 * w)) { to_split.push_back(k); any = true; }
      }
      if (!any) to_split.insert(to_split.end(), path.begin(), path.end());
    }
    if (std::getenv("VJ_TRACE_REACH")) {  // a developer trace of the rounds, on stderr
      double hmin = kInf, hmax = 0, wmin = kInf, wmax = 0, fx0 = kInf, fx1 = -kInf, fp0 = kInf, fp1 = -kInf;
      for (const auto& [id, q] : comp.frontier) {
        const Cell& c = upper.cell(id);
        hmin = std::min(hmin, c.p1 - c.p0); hmax = std::max(hmax, c.p1 - c.p0);
        wmin = std::min(wmin, c.x1 - c.x0); wmax = std::max(wmax, c.x1 - c.x0);
        fx0 = std::min(fx0, c.x0); fx1 = std::max(fx1, c.x1); fp0 = std::min(fp0, c.p0); fp1 = std::max(fp1, c.p1);
      }
      std::fprintf(stderr, "round %d lo %.6f hi %.6f/%.6f frontier %zu split %zu h [%.3g %.3g] w [%.3g %.3g] x [%.4f %.4f] p [%.4f %.4f] work %lld/%lld\n",
                   res.rounds, lo_all / kDegToRad, res.up_hi / kDegToRad, -res.down_hi / kDegToRad, comp.frontier.size(), to_split.size(),
                   hmin, hmax, wmin, wmax, fx0, fx1, fp0 / kDegToRad, fp1 / kDegToRad, upper.work(), lower.work());
    }
    std::sort(to_split.begin(), to_split.end());
    to_split.erase(std::unique(to_split.begin(), to_split.end()), to_split.end());
    if (to_split.empty()) {
      res.stopped_by = "resolution: the frontier cells are finer than the tolerance and their chains as fine";
      break;
    }
    for (int id : to_split) upper.split(id);
  }
  res.may_escape = !res.escapes && res.rotation_upper() >= limit;
  res.cells = upper.work();
  res.nodes = lower.work();
  return finish();
}

RotationMeasures combine_measures(const Joint& j, const Evaluation& ev, const ReachResult& rr) {
  RotationMeasures m;
  m.slice = ev.max_rotation;
  m.reachable = std::max(rr.rotation(), m.slice);
  m.reachable_pose = m.slice >= rr.rotation() ? slice_peak_pose(j, ev) : (rr.up_lo >= -rr.down_lo ? rr.up_pose : rr.down_pose);
  m.reachable_upper = std::max(rr.rotation_upper(), m.reachable);
  m.escapes = rr.escapes || ev.rotation_unbounded;
  m.may_escape = rr.may_escape || m.escapes;
  m.translation = std::max(rr.translation_lo, ev.max_translation);
  m.translation_upper = std::max(rr.translation_hi, m.translation);
  return m;
}

}  // namespace vj
