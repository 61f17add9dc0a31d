#include "objectives/reach_upper.hpp"

#include "objectives/work_meter.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "objectives/cell_superset.hpp"

namespace vj::reach {

UpperTree::UpperTree(const Joint& j, Interval win, double limit, double tol, int nx, double dp)
    : j_(j), win_(win), limit_(limit), tol_(tol), nx_(nx), dp_(dp) {
  dx_ = win.width() / nx;
  m_ = static_cast<int>(std::ceil(limit / dp - 1e-9));
  for (int i = 0; i < nx; ++i)
    for (int r = 0; r < 2 * m_; ++r) cells_.emplace_back(x(i), x(i + 1), p(r), p(r + 1));
  // Neighbour lists, kept up to date by split(): the flood looks its neighbours up instead of
  // descending the tree for each cell it reaches (that search was a quarter of synthesis's time).
  for (int i = 0; i < nx; ++i)
    for (int r = 0; r < 2 * m_; ++r) {
      const int id = i * 2 * m_ + r;
      for (int i2 = std::max(0, i - 2); i2 <= std::min(nx - 1, i + 2); ++i2)
        for (int r2 = std::max(0, r - 2); r2 <= std::min(2 * m_ - 1, r + 2); ++r2) {
          const int n = i2 * 2 * m_ + r2;
          if (n != id && touch(id, n)) cells_[id].nbr.push_back(n);
        }
    }
}

double UpperTree::shear_at(double x0) const { return x0 >= 0.0 ? std::tan(j_.theta) : 0.0; }

namespace {
// t [x0, x1] in interval arithmetic.
Interval scaled(double t, double x0, double x1) { return {std::min(t * x0, t * x1), std::max(t * x0, t * x1)}; }
}  // namespace

Interval UpperTree::path_offset(const Cell& k) const {
  // y_d - t x is linear on each side of x = 0 and t != 0 only right of it: its ends bound it.
  const double a = desired_y(j_, k.x0) - k.t * k.x0, b = desired_y(j_, k.x1) - k.t * k.x1;
  return {std::min(a, b), std::max(a, b)};
}

Interval reshear(Interval a, double from, double to, double x0, double x1) {
  const Interval d = scaled(from - to, x0, x1);  // y - to x = (y - from x) + (from - to) x
  return {a.lo + d.lo, a.hi + d.hi};
}

Interval UpperTree::y_at(int id, int q, double x) const {
  const Cell& k = cells_[id];
  return reshear(k.ys[q], k.t, 0.0, x, x);
}

Interval UpperTree::y_over(int id, int q) const {
  const Cell& k = cells_[id];
  return reshear(k.ys[q], k.t, 0.0, k.x0, k.x1);
}

bool sheared_intervals_meet(double ta, Interval a, double tb, Interval b, double x0, double x1) {
  if (ta == tb) return !intersect(a, b).empty();
  return !intersect(reshear(a, ta, 0.0, x0, x1), reshear(b, tb, 0.0, x0, x1)).empty();
}

bool UpperTree::joined(const Cell& ka, const Interval& a, const Cell& kb, const Interval& b) const {
  return sheared_intervals_meet(ka.t, a, kb.t, b, std::max(ka.x0, kb.x0), std::min(ka.x1, kb.x1));
}

bool UpperTree::touch(int a, int b) const {
  const Cell &c = cells_[a], &o = cells_[b];
  return !(o.x1 < c.x0 || o.x0 > c.x1 || o.p1 < c.p0 || o.p0 > c.p1);
}

UpperTree::Component UpperTree::flood(double thr_up, double thr_down) {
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
    const Interval off = path_offset(k), path{off.lo - tol_, off.hi + tol_};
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
    charge_work(kSearchVisitWork * static_cast<long long>(1 + cells_[id].nbr.size()));  // the flood's own time
    const Interval s = cells_[id].ys[q];
    const Cell& k = cells_[id];
    c.reached.push_back({id, q});
    c.hi_up = std::max(c.hi_up, k.p1);
    c.hi_down = std::min(c.hi_down, k.p0);
    const Interval off = path_offset(k);  // y - y_d = (y - t x) - (y_d - t x)
    c.translation = std::max(c.translation, std::max(s.hi - off.lo, off.hi - s.lo));
    for (std::size_t t = 0; t < cells_[id].nbr.size(); ++t) {
      const int n = cells_[id].nbr[t];
      ensure(n);
      const Cell& o = cells_[n];
      for (std::size_t q2 = 0; q2 < o.ys.size(); ++q2)
        if (o.seen[q2] != round_ && joined(k, s, o, o.ys[q2])) {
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

std::vector<int> UpperTree::chain(int id, int q) const {
  std::vector<int> out;
  while (id >= 0) {
    out.push_back(id);
    const auto f = cells_[id].from[q];
    id = f.first;
    q = f.second;
  }
  return out;
}

void UpperTree::split(int id) {
  if (cells_[id].kid >= 0) return;
  const Cell c = cells_[id];
  const double xm = 0.5 * (c.x0 + c.x1), pm = 0.5 * (c.p0 + c.p1);
  Cell ax[2] = {{c.x0, xm, c.p0, c.p1}, {xm, c.x1, c.p0, c.p1}};
  Cell ap[2] = {{c.x0, c.x1, c.p0, pm}, {c.x0, c.x1, pm, c.p1}};
  for (Cell* k : {&ax[0], &ax[1], &ap[0], &ap[1]}) compute(*k, &c);
  const double yref = desired_y(j_, xm) - c.t * xm, span = 4.0 * joint_scale(j_);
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
  const int a = static_cast<int>(cells_.size()) - 2, b = a + 1;
  cells_[a].made_by = cells_[b].made_by = by_x ? 'x' : 'p';
  // The children's neighbours are each other and those of the parent's that they meet; the
  // parent leaves its neighbours' lists.
  std::vector<int> old;
  old.swap(cells_[id].nbr);
  cells_[a].nbr.push_back(b);
  cells_[b].nbr.push_back(a);
  for (int n : old) {
    std::vector<int>& l = cells_[n].nbr;
    l.erase(std::find(l.begin(), l.end(), id));
    for (int k : {a, b})
      if (touch(k, n)) {
        cells_[k].nbr.push_back(n);
        l.push_back(k);
      }
  }
}

namespace {
// The intersection of a (sorted, disjoint) with every interval of b taken from shear `from` to
// `to` over [x0, x1]: both supersets of the same feasible set, so their intersection is one.
void intersect_resheared(const std::vector<Interval>& a, const std::vector<Interval>& b, double from, double to,
                         double x0, double x1, std::vector<Interval>& out) {
  out.clear();
  for (const Interval& s : a)
    for (const Interval& pb : b) {
      const Interval q = intersect(s, reshear(pb, from, to, x0, x1));
      if (!q.empty()) out.push_back(q);
    }
  sort_and_merge(out);
}
// The measure of a set within `band`.
double measure_in(const std::vector<Interval>& set, Interval band) {
  double m = 0.0;
  for (const Interval& s : set) m += std::max(0.0, std::min(s.hi, band.hi) - std::max(s.lo, band.lo));
  return m;
}
}  // namespace

void UpperTree::compute(Cell& k, const Cell* parent) {
  // Right of the transition both coordinates are tried: y (tight where the contacts that decide
  // are still in channel 1's level walls) and eta = y - tan(theta) x (tight where they are in
  // channel 2's sloped ones). Each is intersected with the other, taken into its coordinates, and
  // the cell keeps the one with less measure near the desired path.
  k.t = 0.0;
  cell_superset(j_, k.x0, k.x1, k.p0, k.p1, tol_, k.ys, 0.0);
  ++work_;
  if (const double t = shear_at(k.x0); t != 0.0) {
    thread_local std::vector<Interval> sheared, in_eta, in_y;
    cell_superset(j_, k.x0, k.x1, k.p0, k.p1, tol_, sheared, t);
    ++work_;
    intersect_resheared(sheared, k.ys, 0.0, t, k.x0, k.x1, in_eta);
    intersect_resheared(k.ys, sheared, t, 0.0, k.x0, k.x1, in_y);
    const double span = 4.0 * joint_scale(j_);
    const double m_y = measure_in(in_y, {desired_y(j_, k.x0) - span, desired_y(j_, k.x1) + span});
    const double m_eta = measure_in(in_eta, {-span, span});  // y_d - t x = 0 right of the transition
    if (m_eta < m_y) {
      k.t = t;
      k.ys = in_eta;
    } else {
      k.ys = in_y;
    }
  }
  if (parent) {  // the child lies inside the parent: its feasible y lies in both supersets
    thread_local std::vector<Interval> both;
    intersect_resheared(k.ys, parent->ys, parent->t, k.t, k.x0, k.x1, both);  // in the child's coordinates
    k.ys = both;
  }
  k.seen.assign(k.ys.size(), 0);
  k.from.assign(k.ys.size(), {-1, -1});
  k.computed = true;
}

void UpperTree::ensure(int id) {
  if (!cells_[id].computed) compute(cells_[id], nullptr);
}

void UpperTree::leaves_touching(double x0, double x1, double p0, double p1, std::vector<int>& out) const {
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

double UpperTree::x(int i) const { return i == nx_ ? win_.hi : win_.lo + i * dx_; }
double UpperTree::p(int r) const { return r == 0 ? -limit_ : (r == 2 * m_ ? limit_ : std::clamp((r - m_) * dp_, -limit_, limit_)); }
double UpperTree::arm() const {
  double a = 0.0;
  for (const Contact& c : j_.contacts) a = std::max(a, norm(c.center));
  return a > 0.0 ? a : 1.0;
}

}  // namespace vj::reach
