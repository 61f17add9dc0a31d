#include "synth/classify.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "objectives/evaluate.hpp"
#include "synth/input_error.hpp"

namespace vj {

namespace {
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

std::string fmt(double v, int digits = 4) {
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

// The point-contact verdict of an evaluation: "" when valid, else the reason.
std::string point_fault(const Joint& j, const Evaluation& ev) {
  if (ev.blocked) return "interference: " + ev.block.what;
  if (ev.rotation_unbounded) return "under-constrained: the link turns freely (reaches the " + fmt(ev.psi_limit * kRadToDeg) + " deg limit)";
  if (ev.translation_unbounded) return "under-constrained: the link slides off the path freely";
  if (ev.max_rotation > kRotationTol)
    return "under-constrained: turns " + fmt(ev.max_rotation * kRadToDeg) + " deg at x = " + fmt(ev.argmax_x);
  if (ev.max_translation > kTranslationTol * joint_scale(j))
    return "under-constrained: slides " + fmt(ev.max_translation) + " off the path at x = " + fmt(ev.argmax_translation_x);
  for (const ProfilePoint& p : ev.profile)
    if (!p.desired_feasible) return "interference: the desired pose is infeasible at x = " + fmt(p.x);
  return "";
}
}  // namespace

Classification classify(const JointVariant& v, const JointParams& p, bool circular) {
  Classification c;
  c.variant = v;
  c.circular = circular;
  JointParams q = p;
  q.radius = 0.0;
  Evaluation point_ev;
  std::string point_reason;
  try {
    const GeometryFile g = make_joint(v.type, v.variation, q);
    c.contact_count = static_cast<int>(g.joint.contacts.size());
    point_ev = evaluate_exact(g.joint);
    point_reason = point_fault(g.joint, point_ev);
  } catch (const InputError& e) {
    point_reason = std::string("cannot be built: ") + e.what();
  }
  c.redundant = c.contact_count > std::max(v.pair1_needs, v.pair2_needs);
  if (!circular) {
    c.eval = point_ev;
    c.valid = point_reason.empty();
    c.reason = c.valid ? "valid" : point_reason;
    return c;
  }
  try {
    const GeometryFile g = make_joint(v.type, v.variation, p);
    c.eval = evaluate_exact(g.joint);
  } catch (const InputError& e) {
    c.valid = false;
    c.reason = std::string("cannot be built: ") + e.what();
    return c;
  }
  if (!point_reason.empty()) c.reason = "invalid with point contacts (" + point_reason + ")";
  else if (c.eval.blocked) c.reason = "interference: " + c.eval.block.what;
  else if (c.eval.rotation_unbounded) c.reason = "the link escapes: rotation reaches the " + fmt(c.eval.psi_limit * kRadToDeg) + " deg limit";
  else if (c.eval.translation_unbounded) c.reason = "the link slides off the path freely";
  else {
    c.valid = true;
    c.reason = "valid; undesired rotation " + fmt(c.eval.max_rotation * kRadToDeg) + " deg at x = " + fmt(c.eval.argmax_x) +
               ", translation " + fmt(c.eval.max_translation);
  }
  return c;
}

std::vector<Classification> classify_all(const ClassifyOptions& opt) {
  std::vector<Classification> out;
  for (bool circular : {false, true})
    for (const JointVariant& v : joint_variants()) out.push_back(classify(v, opt.params, circular));
  return out;
}

double p2p2_theta_boundary(double ch1, double ch2, double tol) {
  const JointVariant& v = joint_variants().back();  // P2P2
  JointParams p;
  p.ch1 = ch1;
  p.ch2 = ch2;
  // Bracket: at 89.9 deg the single contact lies between the pair for any sane ratio; near 0 not.
  double lo = 0.1 / kRadToDeg, hi = 89.9 / kRadToDeg;
  p.theta = hi;
  if (!classify(v, p, false).valid) return hi;
  p.theta = lo;
  if (classify(v, p, false).valid) return lo;
  while (hi - lo > tol) {
    p.theta = 0.5 * (lo + hi);
    (classify(v, p, false).valid ? hi : lo) = p.theta;
  }
  return hi;
}

ThetaRange valid_theta_range(const JointVariant& v, const JointParams& p, bool circular, double step) {
  ThetaRange r{1.0, 0.0, 0};
  JointParams q = p;
  for (double th = step; th < 90.0 / kRadToDeg - 1e-9; th += step) {
    q.theta = th;
    ++r.samples;
    if (classify(v, q, circular).valid) {
      r.lo = std::min(r.lo, th);
      r.hi = std::max(r.hi, th);
    }
  }
  return r;
}

double smallest_clear_offset(const JointVariant& v, const JointParams& p, double tol) {
  JointParams q = p;
  auto blocked = [&](double off) {
    q.offset = off;
    const GeometryFile g = make_joint(v.type, v.variation, q);
    return check_desired_path(g.joint, resolve_window(g.joint, std::nullopt, nullptr), 1e-10 * joint_scale(g.joint)).blocked;
  };
  double lo = 0.0, hi = 2.0 * p.radius + 1e-12;
  if (!blocked(lo)) return 0.0;
  while (blocked(hi)) hi *= 2.0;
  while (hi - lo > tol) {
    const double m = 0.5 * (lo + hi);
    (blocked(m) ? lo : hi) = m;
  }
  return hi;
}

}  // namespace vj
