#include "objectives/play_probe.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/angles.hpp"

namespace vj {

namespace {

std::string rotation_words(const Evaluation& e) {
  if (e.blocked) return "blocked";
  if (e.rotation_unbounded) return "turns to the limit";
  char b[64];
  std::snprintf(b, sizeof b, "%.6g deg", e.max_rotation * kRadToDeg);
  return b;
}

}  // namespace

EvalOptions play_probe_options(const EvalOptions& zero_play, double play_rel, const Evaluation* zero) {
  EvalOptions o = zero_play;
  o.tol_rel += play_rel;
  o.refine_translation = false;
  o.translation = false;  // the rule reads the rotation alone
  if (zero && !zero->blocked && !zero->rotation_unbounded) {
    const double threshold = kSqrtLawCoefficient * std::sqrt(play_rel);
    o.psi_limit = std::min(o.psi_limit, zero->max_rotation + threshold);
    o.psi_tol = std::max(o.psi_tol, 1e-3 * threshold);
    o.profile_psi_tol = std::max(o.profile_psi_tol, 1e-3 * threshold);
  }
  return o;
}

PlayProbe probe_play(const Joint& j, const EvalOptions& zero_play_options, const Evaluation& zero, double play_rel) {
  const double play = play_rel * joint_scale(j);
  EvalOptions decide = play_probe_options(zero_play_options, play_rel, &zero);
  // Play only widens each slice, so each of the zero-play profile's columns goes on from where it
  // ended (its certified path holds with play): a few trials a column, not a continuation from 0.
  if (decide.psi_limit < zero_play_options.psi_limit) decide.warm_start = &zero;
  const Evaluation quick = evaluate_exact(j, decide);
  PlayProbe p = compare_with_play(zero, quick, play_rel, play);
  p.seconds = quick.seconds;
  p.accuracy = std::max(decide.psi_tol, decide.profile_psi_tol);
  // Flagged, or the decision did not apply (zero blocked or unbounded): the full evaluation says.
  if (p.degenerate || decide.psi_limit == zero_play_options.psi_limit) {
    const EvalOptions full = play_probe_options(zero_play_options, play_rel);
    if (full.psi_limit == decide.psi_limit && full.psi_tol == decide.psi_tol && full.profile_psi_tol == decide.profile_psi_tol)
      return p;  // it was the full evaluation already
    const Evaluation with_play = evaluate_exact(j, full);
    const double seconds = p.seconds + with_play.seconds;
    p = compare_with_play(zero, with_play, play_rel, play);
    p.seconds = seconds;
    p.accuracy = std::max(full.psi_tol, full.profile_psi_tol);
  }
  return p;
}

PlayProbe compare_with_play(const Evaluation& zero_play, const Evaluation& with_play, double play_rel, double play) {
  PlayProbe p;
  p.checked = true;
  p.play_rel = play_rel;
  p.play = play;
  p.blocked = with_play.blocked;
  p.max_rotation = with_play.max_rotation;
  p.rotation_unbounded = with_play.rotation_unbounded;
  p.argmax_x = with_play.argmax_x;
  p.threshold = kSqrtLawCoefficient * std::sqrt(play_rel);
  const bool both_clear = !zero_play.blocked && !with_play.blocked;
  p.difference = both_clear ? with_play.max_rotation - zero_play.max_rotation : 0.0;
  p.degenerate = zero_play.blocked != with_play.blocked ||
                 (both_clear && (zero_play.rotation_unbounded != with_play.rotation_unbounded ||
                                 std::fabs(p.difference) > p.threshold));
  if (p.degenerate) {
    char b[300];
    std::snprintf(b, sizeof b, "at zero play %s, with %.3g of the joint's size of play %s",
                  rotation_words(zero_play).c_str(), play_rel, rotation_words(with_play).c_str());
    p.why = b;
  }
  return p;
}

}  // namespace vj
