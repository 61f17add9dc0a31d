#include "objectives/friction.hpp"

#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "objectives/equilibrium.hpp"
#include "objectives/work_meter.hpp"

namespace vj {

namespace {

using Wrench = std::array<double, 3>;  // force x, y; moment about the reference point

Wrench wrench(Vec2 f, Vec2 arm) { return {f.x, f.y, cross(arm, f)}; }

double size_of(const Wrench& w) { return std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]); }

// Each touching contact's wrench per unit normal force while the link slides along `t`: the
// normal force through the contact's center, the friction at its point on the wall (the center
// less its reach toward the wall), against the sliding. `mu(i)`: contact i's coefficient.
template <class Mu>
std::vector<Wrench> contact_columns(const std::vector<TouchingContact>& touch, Vec2 t, const Mu& mu_of) {
  std::vector<Wrench> cols;
  for (const TouchingContact& c : touch) {
    const double mu = mu_of(c.index);
    Vec2 s = t - c.normal * dot(t, c.normal);  // the contact point's sliding direction on its wall
    const double ls = norm(s);
    s = ls > 1e-12 ? s * (1.0 / ls) : Vec2{0.0, 0.0};
    const Vec2 at_wall = c.arm - c.normal * c.reach;
    const Wrench n = wrench(c.normal, c.arm), f = wrench(s * -mu, at_wall);
    cols.push_back({n[0] + f[0], n[1] + f[1], n[2] + f[2]});
  }
  return cols;
}

struct Push {
  bool found = false;
  double force = 0.0;
  std::vector<double> contact;  // per touching contact
};

// The least F with sum f_i cols_i + F a = -load, f >= 0: the optimum has F and at most two f_i in
// its basis, so each such set is solved (least squares, accepted when exact and f >= 0).
Push least_push(const std::vector<Wrench>& cols, const Wrench& a, const Wrench& load) {
  Push best;
  const double scale = std::max({1.0, size_of(load), size_of(a)});
  const int n = static_cast<int>(cols.size());
  auto try_set = [&](const std::vector<int>& s) {
    Eigen::MatrixXd m(3, static_cast<int>(s.size()) + 1);
    for (std::size_t c = 0; c < s.size(); ++c) m.col(static_cast<int>(c)) << cols[s[c]][0], cols[s[c]][1], cols[s[c]][2];
    m.col(static_cast<int>(s.size())) << a[0], a[1], a[2];
    const Eigen::Vector3d rhs(-load[0], -load[1], -load[2]);
    const Eigen::VectorXd x = m.colPivHouseholderQr().solve(rhs);
    if ((m * x - rhs).norm() > 1e-9 * scale) return;
    for (std::size_t c = 0; c < s.size(); ++c)
      if (x[static_cast<int>(c)] < -1e-12 * scale) return;
    const double f = x[static_cast<int>(s.size())];
    if (best.found && f >= best.force) return;
    best.found = true;
    best.force = f;
    best.contact.assign(cols.size(), 0.0);
    for (std::size_t c = 0; c < s.size(); ++c) best.contact[s[c]] = std::max(0.0, x[static_cast<int>(c)]);
  };
  try_set({});
  for (int i = 0; i < n; ++i) {
    try_set({i});
    for (int k = i + 1; k < n; ++k) try_set({i, k});
  }
  return best;
}

// Whether a finite push moves the link along t against a unit resistance along -t at the
// reference point (the sliding equilibrium with those coefficients has a solution).
template <class Mu>
bool pushable(const std::vector<TouchingContact>& touch, Vec2 t, const Mu& mu_of, const Wrench& a) {
  return least_push(contact_columns(touch, t, mu_of), a, wrench(t * -1.0, {0.0, 0.0})).found;
}

double no_friction(std::size_t) { return 0.0; }

// Self-locking along t: pushable without friction, not with mu. (Not pushable even without
// friction: the contacts do not hold the push's moment and the link would turn; that is not a
// jam, and the evaluator's rotation says it.) With the drawer's two pins the push needed is
// 1 / (1 - 2 mu e / L): finite below e = L / (2 mu), none beyond.
template <class Mu>
bool self_locks(const std::vector<TouchingContact>& touch, Vec2 t, const Mu& mu_of, const Wrench& a) {
  return !pushable(touch, t, mu_of, a) && pushable(touch, t, no_friction, a);
}

struct Setting {
  std::vector<TouchingContact> touch;
  Vec2 forward, backward;  // the directions the link leaves x in along the path
  Vec2 along(int dir) const { return dir > 0 ? forward : backward; }
  Wrench load;
};

Setting setting_at(const Joint& j, double x, Vec2 force, double moment, Vec2 point, const DriveOptions& opt) {
  Setting s;
  const Pose q{x, desired_y(j, x), 0.0};
  const double tol = opt.contact_tol > 0.0 ? opt.contact_tol : 1e-9 * joint_scale(j);
  s.touch = touching_contacts(j, q, tol);
  // At the transition (x = 0) the link leaves forward along channel 2 and backward along channel 1.
  const Vec2 ch1{1.0, 0.0}, ch2{std::cos(j.theta), std::sin(j.theta)};
  s.forward = x < 0.0 ? ch1 : ch2;
  s.backward = (x <= 0.0 ? ch1 : ch2) * -1.0;
  s.load = wrench(force, point);  // psi = 0: the moving frame's offsets are the world's
  s.load[2] += moment;
  return s;
}

}  // namespace

DrivePose drive_at(const Joint& j, double x, Vec2 force, double moment, Vec2 point, const DriveOptions& opt) {
  charge_work(kEquilibriumWork);
  const Setting s = setting_at(j, x, force, moment, point, opt);
  DrivePose d;
  d.x = x;
  d.touching = static_cast<int>(s.touch.size());
  d.contact_forces_forward.assign(j.contacts.size(), 0.0);
  const auto mu_of = [&](std::size_t i) { return opt.mu_of(i); };
  for (int dir : {+1, -1}) {
    const Vec2 t = s.along(dir);
    const std::vector<Wrench> cols = contact_columns(s.touch, t, mu_of);
    const Wrench a = wrench(t, opt.actuator_at);
    const bool jams = self_locks(s.touch, t, mu_of, a);
    const Push p = least_push(cols, a, s.load);
    if (dir > 0) {
      d.jams_forward = jams;
      d.moves_forward = !jams && p.found;
      d.forward = p.force;
      if (p.found)
        for (std::size_t c = 0; c < s.touch.size(); ++c) d.contact_forces_forward[s.touch[c].index] += p.contact[c];
    } else {
      d.jams_backward = jams;
      d.moves_backward = !jams && p.found;
      d.backward = p.force;
    }
  }
  return d;
}

namespace {

// Either way along the path at x, with the coefficients mu_of.
template <class Mu>
bool jams_either_way(const Setting& s, const DriveOptions& opt, const Mu& mu_of) {
  for (int dir : {+1, -1}) {
    const Vec2 t = s.along(dir);
    if (self_locks(s.touch, t, mu_of, wrench(t, opt.actuator_at))) return true;
  }
  return false;
}

}  // namespace

bool jams_at(const Joint& j, double x, const DriveOptions& opt) {
  const Setting s = setting_at(j, x, {0.0, 0.0}, 0.0, {0.0, 0.0}, opt);
  return jams_either_way(s, opt, [&](std::size_t i) { return opt.mu_of(i); });
}

double critical_friction_at(const Joint& j, double x, const DriveOptions& opt, double mu_max) {
  const Setting s = setting_at(j, x, {0.0, 0.0}, 0.0, {0.0, 0.0}, opt);
  auto jams = [&](double mu) { return jams_either_way(s, opt, [mu](std::size_t) { return mu; }); };
  if (!jams(mu_max)) return std::numeric_limits<double>::infinity();
  if (jams(0.0)) return 0.0;
  double lo = 0.0, hi = mu_max;
  while (hi - lo > 1e-7) {
    const double mid = 0.5 * (lo + hi);
    (jams(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace vj
