// The slice measure and the reachable bracket of a joint with contacts that never touch, at the
// cost of the ones that do (issue 10, item 4: 128 contacts of which 124 never touch).
//
// Method: evaluate with the contacts that come near a wall along the desired path (a guess),
// then prove the guess: every contact left out must clear every wall over every box of the
// reachable component's certified cover (ReachResult::component). Then each pose of that
// component keeps the left-out contacts clear, so the component with all contacts is the same
// set, and so is every slice component inside it: both measures are the full joint's. When the
// proof fails, or the subset's search is not tight, blocked or escaping, the full joint is
// evaluated instead; the result says which.
#pragma once
#include <vector>

#include "objectives/evaluate.hpp"
#include "objectives/reachable.hpp"

namespace vj {

struct CulledRun {
  Evaluation slice;
  ReachResult reach;
  std::vector<int> used;  // the contacts evaluated (indices into the joint's); all of them unless culled
  bool culled = false;    // some contacts were left out, with the proof above
};

CulledRun evaluate_culled(const Joint& j, const EvalOptions& eo, const ReachOptions& ro);

// The proof's step: contact c (moving frame) clears every wall by more than `tol` at every pose
// of the box. Its center ranges over box.x x box.y + R(psi) a for psi in box.psi, which lies
// within |a| (psi1 - psi0) / 2 of R(mid) a (the arc from the middle angle is that long), so the
// box grown by that and the radius must meet no wall (and lie outside every plate).
bool contact_clear_over(const Joint& j, const Contact& c, const PoseBox& box, double tol);

}  // namespace vj
