#include "synth/mechanics/sizing.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "objectives/equilibrium.hpp"
#include "objectives/evaluation.hpp"

namespace vj {

namespace {
// Above this the link is free to turn at a pose [rad]. Not smaller: a P1 pair's contacts on one
// normal stop rotation only at second order, so the touching tolerance alone lets it turn about
// 3e-5 rad (synth/classify.hpp), and such a pose is held.
constexpr double kFreeToTurn = 1e-3;
}

double effective_modulus(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.nu * a.nu) / a.E + (1.0 - b.nu * b.nu) / b.E);
}

double hertz_line_pressure(double load_per_length, double e_star, double radius) {
  return std::sqrt(load_per_length * e_star / (kPi * radius));
}

double hertz_half_width(double load_per_length, double e_star, double radius) {
  return std::sqrt(4.0 * load_per_length * radius / (kPi * e_star));
}

double min_radius_for_force(double force, const Spec& s) {
  if (force <= 0.0) return 0.0;
  const double e_star = effective_modulus(s.pin, s.link);
  const double p_allow = std::min(s.pin.allowable_pressure, s.link.allowable_pressure);
  const double r_hertz = (force / s.thickness) * e_star / (kPi * p_allow * p_allow);  // p_max(R) = p_allow
  const double r_shear = s.pin.allowable_shear > 0.0 ? std::sqrt(force / (kPi * s.pin.allowable_shear)) : 0.0;
  return std::max(r_hertz, r_shear);
}

LoadReport analyse_loads(const Joint& j, const Spec& s, const Evaluation* profile, int n) {
  LoadReport rep;
  rep.contacts.resize(j.contacts.size());
  for (std::size_t i = 0; i < j.contacts.size(); ++i) rep.contacts[i].name = j.contacts[i].name;
  const Interval w = j.window ? *j.window : default_window(j);
  const double tol = 1e-7 * joint_scale(j);
  for (int k = 0; k < n; ++k) {
    const double x = w.lo + (k + 0.5) * w.width() / n;  // mid-points: away from the window's ends
    const Pose q{x, desired_y(j, x), 0.0};
    if (profile && !profile->profile.empty()) {
      const ProfilePoint* near = &profile->profile.front();
      for (const ProfilePoint& p : profile->profile)
        if (std::fabs(p.x - x) < std::fabs(near->x - x)) near = &p;
      // Free to turn near here (the nearest profile samples on either side count too).
      bool free = false;
      for (const ProfilePoint& p : profile->profile)
        if (std::fabs(p.x - x) <= std::fabs(near->x - x) + 1e-12 && std::max(p.psi_plus, -p.psi_minus) > kFreeToTurn) free = true;
      if (free) {
        ++rep.skipped;
        continue;
      }
    }
    ++rep.poses;
    for (const LoadCase& lc : s.loads) {
      const EquilibriumResult eq = solve_equilibrium(j, q, lc.force, lc.moment, lc.point, tol);
      rep.indeterminate = rep.indeterminate || eq.indeterminate;
      if (!eq.carried) rep.shortfall = std::max(rep.shortfall, std::min(eq.residual, 1.0));
      if (!eq.carried && rep.carried) {
        rep.carried = false;
        rep.failed_case = lc.name;
        std::ostringstream os;
        os << "load case \"" << lc.name << "\" is not carried at x = " << x << " (" << eq.active
           << " contacts touch; unbalanced " << eq.residual * 100 << "% of the load)";
        rep.failure = os.str();
      }
      for (std::size_t i = 0; i < j.contacts.size(); ++i)
        if (eq.force[i] > rep.contacts[i].peak_force) {
          rep.contacts[i].peak_force = eq.force[i];
          rep.contacts[i].worst_case = lc.name;
        }
    }
  }
  const double e_star = effective_modulus(s.pin, s.link);
  for (std::size_t i = 0; i < j.contacts.size(); ++i) {
    ContactLoad& c = rep.contacts[i];
    c.min_radius = min_radius_for_force(c.peak_force, s);
    const double rc = hertz_radius(j.contacts[i].shape);  // the contact's curvature meets a flat wall
    c.peak_pressure = c.peak_force > 0.0 && rc > 0.0
                          ? hertz_line_pressure(c.peak_force / s.thickness, e_star, rc)
                          : 0.0;
  }
  return rep;
}

}  // namespace vj
