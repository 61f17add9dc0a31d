#include "synth/search/classify.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "objectives/evaluate.hpp"
#include "synth/io/input_error.hpp"

namespace vj {

namespace {

std::string fmt(double v, int digits = 4) {
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

// The point-contact verdict of an evaluation: "" when valid, else the reason.
std::string point_fault(const Joint& j, const Evaluation& ev) {
  if (ev.blocked) return "interference: " + ev.block.what;
  if (ev.rotation_unbounded)
    return "under-constrained: the link turns freely (reaches the " + fmt(ev.psi_limit * kRadToDeg) + " deg limit) from x = " + fmt(ev.unbounded_x);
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

Classification classify(const JointVariant& v, const JointParams& p, bool circular, bool quick) {
  EvalOptions eo;
  eo.refine_peak = !quick;
  eo.samples = quick ? 30 : eo.samples;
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
    point_ev = evaluate_exact(g.joint, eo);
    point_reason = point_fault(g.joint, point_ev);
  } catch (const InputError& e) {
    point_reason = std::string("cannot be built: ") + e.what();
  }
  c.redundant = joint_family(v.type).redundant(c.contact_count);
  if (!circular) {
    c.eval = point_ev;
    c.valid = point_reason.empty();
    c.reason = c.valid ? "valid" : point_reason;
    return c;
  }
  try {
    const GeometryFile g = make_joint(v.type, v.variation, p);
    c.eval = evaluate_exact(g.joint, eo);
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

ThetaIntervals valid_theta_intervals(const JointVariant& v, const JointParams& p, bool circular, double step,
                                     double tol) {
  ThetaIntervals out;
  out.step = step;
  JointParams q = p;
  auto valid_at = [&](double th) {
    q.theta = th;
    ++out.evaluations;
    return classify(v, q, circular, true).valid;
  };
  // Bisect a change of verdict between a (verdict va) and b; returns the valid side's end.
  auto edge = [&](double a, double b, bool va) {
    while (b - a > tol) {
      const double m = 0.5 * (a + b);
      (valid_at(m) == va ? a : b) = m;
    }
    return va ? a : b;
  };
  const double end = 90.0 / kRadToDeg;
  double prev = step;
  bool prev_valid = valid_at(prev);
  double open_lo = prev;
  for (double th = prev + step; th < end - 1e-9; th += step) {
    const bool ok = valid_at(th);
    if (ok != prev_valid) {
      const double e = edge(prev, th, prev_valid);
      if (ok) open_lo = e;
      else out.valid.push_back({open_lo, e});
    }
    prev = th;
    prev_valid = ok;
  }
  if (prev_valid) out.valid.push_back({open_lo, prev});
  return out;
}

double p2p2_theta_boundary(double ch1, double ch2, double tol) {
  JointParams p;
  p.ch1 = ch1;
  p.ch2 = ch2;
  const JointFamily& f = joint_family("P2P2");
  const JointVariant v{f.name, 1, true, "", f.pair1_needs, f.pair2_needs};
  const ThetaIntervals t = valid_theta_intervals(v, p, false, 1.0 / kRadToDeg, tol);
  return t.valid.empty() ? std::nan("") : t.valid.front().first;
}

double smallest_clear_offset(const JointVariant& v, const JointParams& p, double tol) {
  JointParams q = p;
  // blocked(off): 1 blocked, 0 clear, -1 cannot be built (the offset leaves no rail).
  auto blocked = [&](double off) {
    q.offset = off;
    try {
      const GeometryFile g = make_joint(v.type, v.variation, q);
      return check_desired_path(g.joint, resolve_window(g.joint, std::nullopt, nullptr), touching_tolerance(g.joint)).blocked ? 1 : 0;
    } catch (const InputError&) {
      return -1;
    }
  };
  double lo = 0.0, hi = 1.5 * std::max(p.radius * std::cos(p.theta), p.radius * std::tan(0.5 * p.theta)) + 1e-12;
  if (blocked(lo) == 0) return 0.0;
  if (blocked(hi) != 0) return std::nan("");  // no clear offset in reach: say so, do not guess
  while (hi - lo > tol) {
    const double m = 0.5 * (lo + hi);
    (blocked(m) == 1 ? lo : hi) = m;
  }
  return hi;
}

}  // namespace vj
