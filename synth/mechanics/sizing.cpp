#include "synth/mechanics/sizing.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "geometry/wall_touch.hpp"
#include "objectives/equilibrium.hpp"
#include "objectives/evaluation.hpp"
#include "objectives/touching.hpp"
#include "synth/mechanics/settled_pose.hpp"

namespace vj {

namespace {
// Above these a profile sample shows the link free at x: its turn [rad], its shift relative to
// joint_scale(). Below them the link would only creep (settled_pose.cpp, kCreepTurn): a hold of
// second order (a P1 pair's contacts on one normal) lets it turn about sqrt(2 tol / h), and such a
// pose is held.
constexpr double kFreeTurn = 1e-5;
constexpr double kFreeShiftRel = 1e-5;
}  // namespace

double effective_modulus(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.nu * a.nu) / a.E + (1.0 - b.nu * b.nu) / b.E);
}

double hertz_line_pressure(double load_per_length, double e_star, double radius) {
  return std::sqrt(load_per_length * e_star / (kPi * radius));
}

double hertz_half_width(double load_per_length, double e_star, double radius) {
  return std::sqrt(4.0 * load_per_length * radius / (kPi * e_star));
}

namespace {

double allowable_pressure(const Spec& s) { return std::min(s.pin.allowable_pressure, s.link.allowable_pressure); }

// The radius at which Hertz's p_max(R) for force F [N] is the allowable pressure [mm].
double hertz_need(double force, const Spec& s) {
  const double p_allow = allowable_pressure(s);
  return (force / s.thickness) * effective_modulus(s.pin, s.link) / (kPi * p_allow * p_allow);
}

// What a pose's solve asks of one rounded polygon: its corners' largest force, its faces' largest
// pressure (with that face's length).
struct ShapedPeaks {
  double corner_force = 0.0, face_pressure = 0.0, face_length = 0.0;
};
void add_shaped_peaks(const EquilibriumResult& eq, std::size_t i, double thickness, double tol, ShapedPeaks& peaks) {
  std::vector<WallTouch> pts;
  std::vector<double> f;
  for (std::size_t k = 0; k < eq.touching.size(); ++k)
    if (eq.touching[k].index == i) {
      const TouchingContact& t = eq.touching[k];
      pts.push_back({t.arm, t.normal, t.reach, t.edge_a, t.edge_b});
      f.push_back(eq.touching_force[k]);
    }
  std::vector<bool> on_face(pts.size(), false);
  for (const FaceTouch& face : flat_faces(pts, tol)) {
    double load = 0.0;
    for (int k : face.touches) {
      load += f[k];
      on_face[k] = true;
    }
    const double p = load / (face.length * thickness);
    if (p > peaks.face_pressure) {
      peaks.face_pressure = p;
      peaks.face_length = face.length;
    }
  }
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (!on_face[k]) peaks.corner_force = std::max(peaks.corner_force, f[k]);
}

}  // namespace

double min_radius_for_force(double force, const Spec& s) {
  if (force <= 0.0) return 0.0;
  const double r_shear = s.pin.allowable_shear > 0.0 ? std::sqrt(force / (kPi * s.pin.allowable_shear)) : 0.0;
  return std::max(hertz_need(force, s), r_shear);
}

LoadReport analyse_loads(const Joint& j, const Spec& s, const Evaluation* profile, int n) {
  LoadReport rep;
  rep.contacts.resize(j.contacts.size());
  for (std::size_t i = 0; i < j.contacts.size(); ++i) rep.contacts[i].name = j.contacts[i].name;
  std::vector<ShapedPeaks> shaped(j.contacts.size());
  const Interval w = j.window ? *j.window : default_window(j);
  const double tol = 1e-7 * joint_scale(j);
  const double slice_tol = kTouchingTolRel * joint_scale(j);
  for (int k = 0; k < n; ++k) {
    const double x = w.lo + (k + 0.5) * w.width() / n;  // mid-points: away from the window's ends
    // Free near here (the nearest profile samples on either side count too): the link moves
    // before it bears, to where each load case takes it (settled_pose.hpp). Without a profile
    // the loads are taken at the desired poses, as given.
    bool free = false;
    double turn = 0.0;  // the profile's turn near here: the pace of the component's continuation
    if (profile && !profile->profile.empty()) {
      const ProfilePoint* near = &profile->profile.front();
      for (const ProfilePoint& p : profile->profile)
        if (std::fabs(p.x - x) < std::fabs(near->x - x)) near = &p;
      for (const ProfilePoint& p : profile->profile)
        if (std::fabs(p.x - x) <= std::fabs(near->x - x) + 1e-12) {
          turn = std::max({turn, p.psi_plus, -p.psi_minus});
          if (std::max(p.psi_plus, -p.psi_minus) > kFreeTurn || p.translation > kFreeShiftRel * joint_scale(j)) free = true;
        }
    }
    FreeComponent component;
    component.x = x;
    if (free) component = free_component(j, x, slice_tol, kDefaultPsiLimit, turn);
    ++rep.poses;
    bool moved = false;
    // The first case not carried is the report's failure: its name, where, and `why`.
    auto not_carried = [&](const LoadCase& lc, double shortfall, const std::string& why) {
      rep.shortfall = std::max(rep.shortfall, std::min(shortfall, 1.0));
      if (!rep.carried) return;
      rep.carried = false;
      rep.failed_case = lc.name;
      std::ostringstream os;
      os << "load case \"" << lc.name << "\" is not carried at x = " << x << why;
      rep.failure = os.str();
    };
    for (const LoadCase& lc : s.loads) {
      const SettledPose rest = settled_pose(j, component, lc.force, lc.moment, lc.point);
      moved = moved || rest.moved;
      if (rest.unbounded) {
        not_carried(lc, 1.0, ": " + rest.why);
        continue;
      }
      const Pose q = rest.pose;
      const EquilibriumResult eq = solve_equilibrium(j, q, lc.force, lc.moment, lc.point, tol);
      rep.indeterminate = rep.indeterminate || eq.indeterminate;
      if (!eq.carried) {
        std::ostringstream why;
        if (rest.moved) why << ", where it turns the link by " << q.psi * kRadToDeg << " deg";
        why << " (" << eq.active << " contacts touch; unbalanced " << eq.residual * 100 << "% of the load)";
        not_carried(lc, eq.residual, why.str());
      }
      for (std::size_t i = 0; i < j.contacts.size(); ++i) {
        if (eq.force[i] > rep.contacts[i].peak_force) {
          rep.contacts[i].peak_force = eq.force[i];
          rep.contacts[i].worst_case = lc.name;
        }
        if (!std::holds_alternative<Circle>(j.contacts[i].shape)) add_shaped_peaks(eq, i, s.thickness, tol, shaped[i]);
      }
    }
    if (moved) ++rep.settled;
  }
  const double e_star = effective_modulus(s.pin, s.link), p_allow = allowable_pressure(s);
  for (std::size_t i = 0; i < j.contacts.size(); ++i) {
    ContactLoad& c = rep.contacts[i];
    const ContactShape& shape = j.contacts[i].shape;
    const double rc = hertz_radius(shape);  // the curvature that meets a flat wall: the radius, or the rounding
    const bool circle = std::holds_alternative<Circle>(shape);
    // A circle bears its whole force at one point; a rounded polygon's corners each bear their own.
    const double corner_force = circle ? c.peak_force : shaped[i].corner_force;
    c.peak_hertz_pressure = corner_force > 0.0 && rc > 0.0 ? hertz_line_pressure(corner_force / s.thickness, e_star, rc) : 0.0;
    c.peak_face_pressure = shaped[i].face_pressure;
    c.face_length = shaped[i].face_length;
    c.peak_pressure = std::max(c.peak_hertz_pressure, c.peak_face_pressure);
    const double area = section_area(shape);
    c.peak_shear = c.peak_force > 0.0 && area > 0.0 ? c.peak_force / area : 0.0;
    if (circle) {
      c.min_radius = min_radius_for_force(c.peak_force, s);
    } else {
      const double shear_need = s.pin.allowable_shear > 0.0 ? rounding_for_area(shape, c.peak_force / s.pin.allowable_shear) : 0.0;
      c.min_radius = std::max(corner_force > 0.0 ? hertz_need(corner_force, s) : 0.0, shear_need);
    }
    // The check nearest its allowable (a point contact's Hertz unrated: its need is its radius).
    const double u_hertz = rc > 0.0 ? c.peak_hertz_pressure / p_allow : (corner_force > 0.0 ? kInf : 0.0);
    const double u_face = c.peak_face_pressure / p_allow;
    const double u_shear = s.pin.allowable_shear > 0.0 ? c.peak_shear / s.pin.allowable_shear : 0.0;
    if (c.peak_force > 0.0)
      c.governs = u_hertz >= u_face && u_hertz >= u_shear ? "hertz" : u_face >= u_shear ? "face_pressure" : "shear";
  }
  return rep;
}

}  // namespace vj
