#include "synth/mechanics/settled_pose.hpp"

#include <algorithm>
#include <cmath>

#include "objectives/link_slice.hpp"
#include "objectives/rotation_extent.hpp"

namespace vj {

namespace {

// Below these the link is held at x: a turn or a shift the touching tolerance alone allows.
constexpr double kHeldTurn = 1e-9;       // [rad]
constexpr double kHeldShiftRel = 1e-9;   // relative to joint_scale()
// A settled pose this near the desired one is where a hold of second order (a P1 pair's contacts
// on one normal, whose rotation only the touching tolerance allows: about sqrt(2 tol / h)) lets
// the link creep; its contacts' normals differ by that turn, and the equilibrium there would
// carry a moment with forces of 1e8 N. Such a pose is taken as held, and checked at the desired
// pose, where the rigid model says what it can carry. A real turn this small (play below 1e-5 of
// the contacts' arm) is then checked before it bears: conservatively.
constexpr double kCreepTurn = 1e-5;      // [rad]
constexpr double kCreepShiftRel = 1e-5;  // relative to joint_scale()
constexpr int kSamplesPerSide = 6;       // even samples of psi between 0 and each end
constexpr int kGoldenSteps = 24;         // golden-section steps on W between two samples: the bracket
                                         // to 1e-5 of itself, a contact's gap there below the equilibrium's tolerance

FreeComponent::Sample sample(double psi, std::vector<Interval> rooms) {
  FreeComponent::Sample q;
  q.psi = psi;
  q.lo = kInf;
  q.hi = -kInf;
  for (const Interval& s : rooms) {
    q.lo = std::min(q.lo, s.lo);
    q.hi = std::max(q.hi, s.hi);
  }
  q.rooms = std::move(rooms);
  return q;
}

ExtentOptions extent_options(double tol, double psi_limit) {
  ExtentOptions o;
  o.psi_limit = psi_limit;
  o.psi_tol = 1e-9;  // an end's contacts then touch to about 1e-9 of their arm, far within the equilibrium's 1e-7 of the joint's size
  o.slice.tol = tol;
  return o;
}

// The component at psi, continued from sample `from` (on the same side of 0, nearer it, and not
// at psi).
bool follow(const Joint& j, double x, const FreeComponent::Sample& from, double psi, double tol,
            FreeComponent::Sample& out) {
  // Inside the component its end's precision is not needed: the first step (which starts at
  // psi_tol from a thin interval) a sixteenth of the way.
  ExtentOptions o = extent_options(tol, std::fabs(psi));
  o.psi_tol = std::max(o.psi_tol, std::fabs(psi - from.psi) / 16.0);
  const ExtentResult r = rotation_extent_from(j, x, from.rooms, from.psi, psi > 0.0 ? 1 : -1, o);
  if (!r.reached_limit || r.last.empty()) return false;
  out = sample(psi, r.last);
  return true;
}

}  // namespace

FreeComponent free_component(const Joint& j, double x, double tol, double psi_limit, double expected_turn) {
  FreeComponent c;
  c.x = x;
  c.tol = tol;
  ExtentOptions eo = extent_options(tol, psi_limit);
  eo.first_step = expected_turn / 8.0;
  const double yd = desired_y(j, x);
  const std::vector<Interval> start = desired_intervals(j, x, eo.slice);
  if (start.empty()) {
    c.desired_feasible = false;
    c.samples = {sample(0.0, {Interval{yd, yd}})};
    return c;
  }
  const FreeComponent::Sample zero = sample(0.0, start);
  // Each side: its end by certified continuation (objectives/rotation_extent.hpp), then even
  // samples between 0 and the end, each continued from the one before it.
  std::vector<FreeComponent::Sample> side[2];
  for (int s = 0; s < 2; ++s) {
    const int dir = s == 0 ? 1 : -1;
    const ExtentResult end = rotation_extent(j, x, start, dir, eo);
    (dir > 0 ? c.reaches_up : c.reaches_down) = end.reached_limit;
    if (dir * end.psi <= kHeldTurn || end.last.empty()) continue;
    for (int k = 1; k < kSamplesPerSide; ++k) {
      // From the last sample taken (by reference into the vector only until the next push).
      const FreeComponent::Sample& from = side[s].empty() ? zero : side[s].back();
      FreeComponent::Sample q;
      if (!follow(j, x, from, end.psi * k / kSamplesPerSide, tol, q)) break;
      side[s].push_back(std::move(q));
    }
    side[s].push_back(sample(end.psi, end.last));
  }
  for (auto it = side[1].rbegin(); it != side[1].rend(); ++it) c.samples.push_back(*it);
  c.samples.push_back(zero);
  for (auto& q : side[0]) c.samples.push_back(q);
  const double shift = std::max(yd - zero.lo, zero.hi - yd);
  c.held = c.samples.size() == 1 && shift <= kHeldShiftRel * joint_scale(j);
  return c;
}

SettledPose settled_pose(const Joint& j, const FreeComponent& c, Vec2 force, double moment, Vec2 point) {
  SettledPose out;
  const double yd = desired_y(j, c.x);
  out.pose = Pose{c.x, yd, 0.0};
  if (!c.desired_feasible || c.held) return out;
  // The load's generalized forces on the slice's coordinates: across the path (the actuator takes
  // the part along it) resolved onto y, and the moment about the reference point at the desired pose.
  const Vec2 t = c.x <= 0.0 ? Vec2{1.0, 0.0} : Vec2{std::cos(j.theta), std::sin(j.theta)};
  const Vec2 n{-t.y, t.x};
  const double g_y = dot(force, n) * n.y;
  const double g_psi = moment + cross(point, force);
  if (g_y == 0.0 && g_psi == 0.0) return out;
  // A component that reaches the rotation limit on the side the moment drives it to: W grows
  // without a stop there (y stays bounded by the walls or is caught below).
  if ((g_psi > 0.0 && c.reaches_up) || (g_psi < 0.0 && c.reaches_down)) {
    out.unbounded = out.moved = true;
    out.why = "the load turns the link to the rotation limit";
    return out;
  }
  auto y_of = [&](const FreeComponent::Sample& q) { return g_y > 0.0 ? q.hi : g_y < 0.0 ? q.lo : 0.5 * (q.lo + q.hi); };
  auto work = [&](const FreeComponent::Sample& q) { return g_y * y_of(q) + g_psi * q.psi; };
  std::size_t best = 0;
  for (std::size_t k = 0; k < c.samples.size(); ++k) {
    if (!std::isfinite(y_of(c.samples[k]))) {
      out.unbounded = out.moved = true;
      out.why = "the load moves the link off across its path: nothing stops it";
      return out;
    }
    if (work(c.samples[k]) > work(c.samples[best])) best = k;
  }
  FreeComponent::Sample rest = c.samples[best];
  // Refine between the best sample's neighbours (golden section on W). A trial takes the slice's
  // interval at its psi nearest to the two neighbours' (interpolated): between two samples of the
  // component, continuation already certified, that is the component (a room that opens and closes
  // between them is the approximation's limit, said above).
  const std::size_t lo_k = best > 0 ? best - 1 : 0, hi_k = std::min(best + 1, c.samples.size() - 1);
  std::vector<Interval> rooms;
  auto trial = [&](double p, FreeComponent::Sample& q) {
    const auto& a = c.samples[p <= c.samples[best].psi ? lo_k : best];
    const auto& b = c.samples[p <= c.samples[best].psi ? best : hi_k];
    const double f = b.psi > a.psi ? (p - a.psi) / (b.psi - a.psi) : 0.0;
    const double want = 0.5 * ((1 - f) * (a.lo + a.hi) + f * (b.lo + b.hi));
    SliceOptions so;
    so.tol = c.tol;
    feasible_link_y(j, c.x, p, so, rooms);
    // Only an interval within the two neighbours' span (widened by how far they differ) can be
    // the component's: a room beyond it, bounded or not, is another.
    const double reach = std::fabs(b.lo - a.lo) + std::fabs(b.hi - a.hi) + 4.0 * c.tol;
    const Interval span{std::min(a.lo, b.lo) - reach, std::max(a.hi, b.hi) + reach};
    const Interval* pick = nullptr;
    double d_best = kInf;
    for (const Interval& r : rooms) {
      if (intersect(r, span).empty()) continue;
      const double d = r.contains(want) ? 0.0 : std::min(std::fabs(r.lo - want), std::fabs(r.hi - want));
      if (d < d_best) d_best = d, pick = &r;
    }
    if (!pick || !std::isfinite(pick->lo) || !std::isfinite(pick->hi)) return -kInf;
    q = sample(p, {*pick});
    return work(q);
  };
  if (g_y != 0.0 && c.samples.size() > 1) {
    double a = c.samples[lo_k].psi, b = c.samples[hi_k].psi;
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    FreeComponent::Sample q1, q2;
    double p1 = b - phi * (b - a), p2 = a + phi * (b - a);
    double w1 = trial(p1, q1), w2 = trial(p2, q2);
    for (int k = 0; k < kGoldenSteps; ++k) {
      if (w1 >= w2) {
        b = p2;
        p2 = p1, w2 = w1, q2 = q1;
        p1 = b - phi * (b - a);
        w1 = trial(p1, q1);
      } else {
        a = p1;
        p1 = p2, w1 = w2, q1 = q2;
        p2 = a + phi * (b - a);
        w2 = trial(p2, q2);
      }
    }
    const FreeComponent::Sample& q = w1 >= w2 ? q1 : q2;
    if (std::max(w1, w2) > work(rest)) rest = q;
  }
  if (std::fabs(rest.psi) < kCreepTurn && std::fabs(y_of(rest) - yd) < kCreepShiftRel * joint_scale(j)) return out;
  out.pose = Pose{c.x, y_of(rest), rest.psi};
  out.moved = true;
  return out;
}

}  // namespace vj
