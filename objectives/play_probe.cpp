#include "objectives/play_probe.hpp"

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
