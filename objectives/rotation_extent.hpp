// How far the moving link can turn at fixed x while staying in the slice component that holds
// the desired pose (docs/model.md section 4: psi_plus(x), psi_minus(x)).
//
// Method: continuation in psi with certified steps. The feasible y-intervals are computed in
// closed form at each trial psi; a trial is accepted only if some interval there overlaps an
// interval of the component at the last accepted psi AND the pure rotation between the two psi
// at the middle of the overlap is proved feasible by the exact arc-versus-segment test
// (rotation_clear). A thin neck where the interval closes and reopens therefore fails the test;
// it can never be stepped over. A failed trial brackets the end of the component; the bracket is
// approached by halving steps, sped up by a secant on the width, down to psi_tol. The reported
// extent is the last certified psi: the true end lies in [extent, extent + psi_tol].
#pragma once
#include <vector>

#include "geometry/angles.hpp"
#include "geometry/interval.hpp"
#include "geometry/vertical_slice.hpp"
#include "objectives/joint.hpp"

namespace vj {

struct ExtentOptions {
  double psi_limit = kDefaultPsiLimit;  // stop here and report `reached_limit` [rad]
  double psi_tol = 1e-10;                 // bracket width at which the end is accepted [rad]
  SliceOptions slice;                     // touching tolerance [length]
  int max_trials = 5000;                  // a safety stop; hitting it clears `converged`
  // Also refine y_lo and y_hi between the certified steps: the component's highest y may lie
  // between two steps (P1P1 v3 at 45 deg, x = 0: 0.021908 at psi = -0.9356 deg, where the steps
  // read 0.020073). A golden-section search on the interval's end over the two steps beside the
  // best one, each trial certified from the step below it like any other (about 120 more trials).
  bool refine_y = false;
  // The longest step [rad]. Shorter steps sample the component's y more finely (evaluate_exact
  // uses 0.02 when it refines the translation, so that its columns rank by it well enough).
  double max_step = 0.05;
  // The first step [rad], when the caller knows the scale of the turn (0: from the start's width,
  // which for the thin interval of a zero-play slice is psi_tol, and the steps double from there).
  double first_step = 0.0;
};

struct ExtentResult {
  double psi = 0.0;            // signed extreme of psi reached: >= 0 upwards, <= 0 downwards [rad]
  bool reached_limit = false;  // the component reaches psi_limit: rotation is unconstrained
  double y_lo = kInf;          // lowest y of the component seen over the accepted steps [length]
  double y_hi = -kInf;         // highest y, likewise [length] (both refined between steps with refine_y)
  std::vector<Interval> last;  // the component's intervals at the last certified psi
  int trials = 0;              // slice computations spent
  bool converged = true;       // false when max_trials stopped the search (psi is a lower bound)
};

// start: the intervals at psi = 0 that hold the desired pose. direction: +1 or -1.
ExtentResult rotation_extent(const Joint& j, double x, const std::vector<Interval>& start,
                             int direction, const ExtentOptions& opt);

// The same continuation from intervals known to be reachable at rotation psi_start (direction *
// psi_start >= 0), for example a node of the reachable search: the result is certified from there.
ExtentResult rotation_extent_from(const Joint& j, double x, const std::vector<Interval>& start,
                                  double psi_start, int direction, const ExtentOptions& opt);

// The intervals of the slice at (x, psi = 0) that hold the desired pose y_d(x) (within tol).
std::vector<Interval> desired_intervals(const Joint& j, double x, const SliceOptions& opt);

}  // namespace vj
