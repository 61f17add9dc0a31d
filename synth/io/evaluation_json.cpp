#include "synth/io/evaluation_json.hpp"
#include "synth/io/number_text.hpp"
#include "geometry/angles.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace vj {

namespace {
nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }
}  // namespace

nlohmann::json evaluation_to_json(const Joint& j, const Evaluation& ev) {
  using nlohmann::json;
  json out;
  out["method"] = ev.method;
  out["theta_deg"] = j.theta * kRadToDeg;
  out["blocked"] = ev.blocked;
  if (ev.blocked)
    out["block"] = {{"contact", j.contacts[ev.block.contact].name}, {"contact_index", ev.block.contact},
                    {"wall", ev.block.wall}, {"edge", ev.block.edge}, {"x", ev.block.x},
                    {"clearance", ev.block.clearance}, {"message", ev.block.what}};
  out["max_undesired_rotation_rad"] = ev.max_rotation;
  out["max_undesired_rotation_deg"] = ev.max_rotation * kRadToDeg;
  out["argmax_x"] = ev.argmax_x;
  out["argmax_psi_rad"] = ev.argmax_psi;
  out["rotation_unbounded"] = ev.rotation_unbounded;
  if (ev.rotation_unbounded) out["unbounded_x"] = ev.unbounded_x;
  out["psi_limit_deg"] = ev.psi_limit * kRadToDeg;
  out["max_undesired_translation"] = finite_or_null(ev.max_translation);
  out["argmax_translation_x"] = ev.argmax_translation_x;
  out["translation_unbounded"] = ev.translation_unbounded;
  out["window"] = {ev.window.lo, ev.window.hi};
  out["window_source"] = ev.window_source;
  out["converged"] = ev.converged;
  out["seconds"] = ev.seconds;
  out["work"] = ev.work;
  json prof = json::array();
  for (const ProfilePoint& p : ev.profile)
    prof.push_back({{"x", p.x}, {"psi_plus_rad", p.psi_plus}, {"psi_minus_rad", p.psi_minus},
                    {"translation", finite_or_null(p.translation)}, {"desired_feasible", p.desired_feasible}});
  out["profile"] = prof;
  tidy_zeros(out);
  return out;
}

nlohmann::json play_probe_to_json(const PlayProbe& p) {
  nlohmann::json out;
  out["play_rel"] = p.play_rel;  // relative to the joint's size (its largest |a_i| + r_i)
  out["play"] = p.play;          // the same, in the file's length unit
  out["blocked"] = p.blocked;
  out["max_undesired_rotation_rad"] = p.max_rotation;  // slice measure with that play
  out["max_undesired_rotation_deg"] = p.max_rotation * kRadToDeg;
  out["rotation_unbounded"] = p.rotation_unbounded;
  out["argmax_x"] = p.argmax_x;
  out["difference_rad"] = p.difference;  // with play minus at zero play
  out["threshold_rad"] = p.threshold;
  out["degenerate"] = p.degenerate;
  if (p.degenerate) out["why"] = p.why;
  out["accuracy_rad"] = p.accuracy;  // max_undesired_rotation_rad is the with-play measure to within this
  out["seconds"] = p.seconds;        // the probe's own evaluation time (not in the slice's "seconds")
  return out;
}

std::string play_probe_summary(const PlayProbe& p, const std::string& unit) {
  if (!p.checked) return "";
  char buf[512];
  if (p.degenerate) {
    std::snprintf(buf, sizeof buf, "DEGENERATE: the answer hangs on play far below any that can be made (%s; %.3g %s of play)\n",
                  p.why.c_str(), p.play, unit.c_str());
  } else if (p.blocked) {
    std::snprintf(buf, sizeof buf, "with %.3g %s of play (%.3g of the joint's size): blocked as well, not degenerate\n",
                  p.play, unit.c_str(), p.play_rel);
  } else {
    std::snprintf(buf, sizeof buf, "with %.3g %s of play (%.3g of the joint's size): %.6g deg, not degenerate (differs by %.3g deg, at most %.3g allowed; %.3f ms)\n",
                  p.play, unit.c_str(), p.play_rel, p.max_rotation * kRadToDeg, p.difference * kRadToDeg,
                  p.threshold * kRadToDeg, p.seconds * 1e3);
  }
  return buf;
}

std::string profile_csv(const Evaluation& ev) {
  std::ostringstream os;
  os << "x,psi_plus_rad,psi_minus_rad,psi_plus_deg,psi_minus_deg,translation,desired_feasible\n";
  char buf[256];
  for (const ProfilePoint& p : ev.profile) {
    const auto z = no_negative_zero;
    std::snprintf(buf, sizeof buf, "%.12g,%.12g,%.12g,%.9g,%.9g,%.12g,%d\n", z(p.x), z(p.psi_plus), z(p.psi_minus),
                  z(p.psi_plus * kRadToDeg), z(p.psi_minus * kRadToDeg), z(p.translation), p.desired_feasible ? 1 : 0);
    os << buf;
  }
  return os.str();
}

std::string evaluation_summary(const Joint& j, const Evaluation& ev, const std::string& unit) {
  std::ostringstream os;
  char buf[512];
  std::snprintf(buf, sizeof buf, "method %s, theta %.6g deg, %zu contacts, %zu walls, window x in [%.6g, %.6g] %s (%s)\n",
                ev.method.c_str(), j.theta * kRadToDeg, j.contacts.size(), j.walls.size(), ev.window.lo,
                ev.window.hi, unit.c_str(), ev.window_source.c_str());
  os << buf;
  os << (ev.blocked ? "desired path: BLOCKED: " + ev.block.what + "\n" : std::string("desired path: clear\n"));
  if (ev.rotation_unbounded) {
    std::snprintf(buf, sizeof buf, "max undesired rotation at fixed x (slice measure): UNCONSTRAINED (reaches the %.6g deg limit)\n",
                  ev.psi_limit * kRadToDeg);
  } else {
    // Six significant digits for people; --json gives every digit.
    std::snprintf(buf, sizeof buf, "max undesired rotation at fixed x (slice measure): %.6g deg (%.6g rad) at x = %.6g\n",
                  ev.max_rotation * kRadToDeg, ev.max_rotation, ev.argmax_x);
  }
  os << buf;
  if (ev.translation_unbounded) os << "max undesired translation: UNCONSTRAINED\n";
  else {
    std::snprintf(buf, sizeof buf, "max undesired translation: %.6g %s at x = %.6g\n", ev.max_translation, unit.c_str(),
                  ev.argmax_translation_x);
    os << buf;
  }
  if (!ev.converged) os << "WARNING: some psi searches hit their trial cap; rotations are lower bounds\n";
  std::snprintf(buf, sizeof buf, "evaluation time: %.3f ms (%lld %s)\n", ev.seconds * 1e3, ev.work,
                ev.method == "grid" ? "poses" : "slices");
  os << buf;
  return os.str();
}

nlohmann::json reachable_to_json(const ReachOptions& opt, const ReachResult& rr, const RotationMeasures& m) {
  using nlohmann::json;
  json out;
  out["reachable_rotation_rad"] = m.reachable;
  out["reachable_rotation_deg"] = m.reachable * kRadToDeg;
  out["reachable_rotation_upper_rad"] = rr.upper_available ? json(m.reachable_upper) : json();
  out["reachable_rotation_upper_deg"] = rr.upper_available ? json(m.reachable_upper * kRadToDeg) : json();
  out["reachable_argmax"] = {{"x", m.reachable_pose.x}, {"y", m.reachable_pose.y}, {"psi_rad", m.reachable_pose.psi}};
  out["escapes"] = m.escapes;
  out["may_escape"] = m.may_escape;
  out["reachable_translation"] = m.translation;
  out["reachable_translation_upper"] = finite_or_null(m.translation_upper);
  json path = json::array();
  for (const Pose& q : rr.witness) path.push_back({q.x, q.y, q.psi});
  out["escape_witness"] = path;  // [x, y, psi_rad] poses joined by certified moves, when escapes
  out["reachable_skipped"] = rr.skipped.empty() ? json() : json(rr.skipped);  // why no search ran, or null
  out["reachable_search"] = {{"tol_deg", opt.tol * kRadToDeg}, {"psi_limit_deg", opt.psi_limit * kRadToDeg},
                             {"tight", rr.tight}, {"stopped_by", rr.stopped_by.empty() ? json() : json(rr.stopped_by)},
                             {"max_work", opt.max_work}, {"cells", rr.cells}, {"nodes", rr.nodes}, {"trials", rr.trials},
                             {"rounds", rr.rounds}, {"levels", rr.levels}};
  out["reachable_seconds"] = rr.seconds;
  tidy_zeros(out);
  return out;
}

std::string reachable_summary(const ReachOptions& opt, const ReachResult& rr, const RotationMeasures& m) {
  char buf[512];
  std::string s;
  if (!rr.skipped.empty()) return "rotation side by side: slice " + format_number(m.slice * kRadToDeg) + " deg | reachable: not searched (" + rr.skipped + ")\n";
  if (m.escapes) {
    std::snprintf(buf, sizeof buf, "rotation side by side: slice %.6g deg | reachable: the link ESCAPES (a proved path of %zu poses reaches the %.6g deg limit)\n",
                  m.slice * kRadToDeg, rr.witness.size(), opt.psi_limit * kRadToDeg);
    return buf;
  }
  if (rr.upper_available)
    std::snprintf(buf, sizeof buf, "rotation side by side: slice %.6g deg | reachable %.6g to %.6g deg%s (%s, %.1f ms)\n",
                  m.slice * kRadToDeg, m.reachable * kRadToDeg, m.reachable_upper * kRadToDeg,
                  m.may_escape ? ", may escape" : "", rr.tight ? "certified bracket within the tolerance" : "bracket not yet within the tolerance",
                  rr.seconds * 1e3);
  else
    std::snprintf(buf, sizeof buf, "rotation side by side: slice %.6g deg | reachable at least %.6g deg (no upper bound with point contacts)\n",
                  m.slice * kRadToDeg, m.reachable * kRadToDeg);
  s = buf;
  if (!rr.stopped_by.empty()) s += "note: the reachable search stopped before its tolerance (" + rr.stopped_by + "); both bounds hold\n";
  return s;
}

}  // namespace vj
