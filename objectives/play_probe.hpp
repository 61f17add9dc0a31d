// Does the answer hang on play far below any that can be made? (issue 10, item 7)
//
// Zero-play joints, the thesis's own kind, sit on degeneracies: a neck of the slice closed by
// 1e-11 of the joint's size is closed at zero play and open with any play a workshop can make.
// The touching tolerance (objectives/touching.hpp) acts as play of its size, so the evaluation at
// the default tolerance is the zero-play answer down to 1e-13 of the joint's size. The probe
// evaluates the same joint again with a play of `probe_rel` of its size (1e-9 by default: a
// nanometre on a metre-sized joint) added to every contact, and compares.
//
// Rotation may also grow continuously with play: where a contact leaves a wall's end it grows like
// k sqrt(play / size) (measured on P1P2 variation 2 at 75 deg: k = 7; the library's joints: up to
// about 12; docs/evaluator.md). So a joint is called degenerate when the two answers differ by
// more than kSqrtLawCoefficient sqrt(probe_rel) rad (0.18 deg at 1e-9), or when one is blocked,
// or turns to the limit, and the other does not. That is a flag with a stated rule, not a proof:
// a continuous growth steeper than the rule allows is flagged too, and a neck that opens only
// beyond the probe's play is not seen.
#pragma once
#include <string>

#include "objectives/evaluate.hpp"
#include "objectives/evaluation.hpp"
#include "objectives/joint.hpp"

namespace vj {

inline constexpr double kDefaultPlayProbeRel = 1e-9;
inline constexpr double kSqrtLawCoefficient = 100.0;

struct PlayProbe {
  bool checked = false;        // false: not asked for
  double play_rel = 0.0;       // the play added, relative to joint_scale()
  double play = 0.0;           // the same [length]
  bool blocked = false;        // the desired path is blocked with that play
  double max_rotation = 0.0;   // slice measure with that play [rad]
  bool rotation_unbounded = false;
  double argmax_x = 0.0;       // [length]
  double difference = 0.0;     // max_rotation minus the zero-play slice measure [rad]
  double threshold = 0.0;      // kSqrtLawCoefficient sqrt(play_rel) [rad]
  bool degenerate = false;     // the rule above says the zero-play answer is not what a real joint approaches
  std::string why;             // when degenerate: one sentence, with both values
  double seconds = 0.0;        // the probe's evaluations' own wall time
  double accuracy = 0.0;       // max_rotation is the with-play slice measure to within this [rad]
                               // (a thousandth of the threshold where the decision sufficed, else the
                               // zero-play evaluation's profile accuracy)
};

// The options of the probe's evaluation: the zero-play evaluation's, with play_rel added to the
// touching tolerance (which already acts as play of its size), and no translation (neither its
// peak in x nor its refinement between psi steps: the rule does not read it).
//
// Decide first (`zero` given, clear and bounded): play only widens each slice, so the probe's
// measure is at least about the zero-play one, and the rule flags it only if it passes
// zero.max_rotation + threshold. The probe's evaluation then stops each column at that rotation
// (its psi limit), to a thousandth of the threshold (not coarser: a column's search steps through
// a neck of width ~play only at a fine psi resolution; at a quarter of the threshold,
// Play.ANeckClosedByLessThanTheProbesPlayIsFlagged fails). Where it does reach that rotation, the
// caller evaluates again with `zero` left out (the zero-play accuracy), for the verdict and the
// values reported. Bench: vj_bench, BM_Eval_A2 against BM_Eval_A2_NoProbe.
EvalOptions play_probe_options(const EvalOptions& zero_play, double play_rel, const Evaluation* zero = nullptr);

// The probe itself: decide first, and evaluate in full only where the decision says degenerate.
PlayProbe probe_play(const Joint& j, const EvalOptions& zero_play_options, const Evaluation& zero, double play_rel);

// The rule, applied to the zero-play evaluation and the probe's (both with the same options but
// the touching tolerance).
PlayProbe compare_with_play(const Evaluation& zero_play, const Evaluation& with_play, double play_rel, double play);

}  // namespace vj
