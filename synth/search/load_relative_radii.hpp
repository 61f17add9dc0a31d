// Synthesis's search coordinates for the contact radii: each radius as its share u in [0, 1] of the
// room between its load-derived minimum and the spec's maximum,
//     r = m + u (hi - m),   m = clamp(1.001 r_min, lo, hi),
// r_min the smallest radius the loads allow (synth/mechanics/sizing.hpp: Hertz, pin shear) at the
// design itself. The constraint "radius >= its load-derived minimum" then holds by construction
// (as the wall offsets are extras beyond the smallest clear ones), and the optimizer meets it as
// the box's face u = 0 instead of a curved wall of infeasible points; the best designs found sit on
// that face (issue 10, item 5: docs/synthesis.md, "Search coordinates").
//
// r_min depends on where the contacts sit, which depends on the radii: the design is the fixed
// point of r -> m(r), iterated. Each pass samples the loads at the poses a given slice profile says
// hold the link (sizing.hpp's skipping rule), so a pass costs equilibrium solves only, no slice
// evaluation. The profile is the nominal design's; where the design's own profile skips other
// poses and a radius falls short of its minimum, synthesis places it again with that profile.
#pragma once
#include <vector>

#include "objectives/evaluation.hpp"
#include "synth/joints/family.hpp"
#include "synth/mechanics/sizing.hpp"
#include "synth/spec/spec.hpp"

namespace vj {

// The loads a design built from `p` bears, as made: with its play, each load case taken where it
// moves the link to (synth/mechanics/settled_pose.hpp), its own slice profile (without the
// translation's refinement) saying where the link is free. InputError when the design cannot be
// built. (Until issue 27, a design with play had its loads taken on the same design made with
// none, where the pins touch at the desired pose: an approximation of the shift the play allows
// first, said in docs/joints.md.)
LoadReport loads_as_made(const Spec& spec, const JointFamily& family, const JointParams& p);

class LoadRelativeRadii {
 public:
  LoadRelativeRadii(const Spec& spec, const JointFamily& family, const std::vector<DesignVariable>& vars)
      : spec_(spec), family_(family), vars_(vars) {}

  bool is_radius(std::size_t k) const;
  bool any() const;  // some variable is a radius

  // The search box: the variables' own ranges, and [0, 1] for each radius.
  void box(std::vector<double>& lower, std::vector<double>& upper) const;

  // Per variable, m for a radius (0 for the others), from the loads on a design.
  std::vector<double> minima(const LoadReport& loads) const;

  // The design vector of search point u: the fixed point from minima m0, each pass with the
  // loads where `profile` says the link is held, and where they take it elsewhere (at most kPasses
  // passes; it stops at a change below 1e-9 mm). Passes that stop contracting (the minima swapping
  // back and forth as the load moves between contacts) go on upward only, each radius the larger
  // of its last value and its new minimum.
  std::vector<double> design(const std::vector<double>& u, const std::vector<double>& m0, const Evaluation& profile) const;

  // The search point of design x, given its minima m (the inverse of one placement).
  std::vector<double> search(const std::vector<double>& x, const std::vector<double>& m) const;

  // Some radius of design x is below the load-derived minimum in `loads` (and below the spec's
  // maximum, so placing it again can help).
  bool short_of_load(const std::vector<double>& x, const LoadReport& loads) const;

  static constexpr int kPasses = 12;
  static constexpr double kMargin = 1.001;  // above the minimum, so the check holds in rounding

 private:
  std::vector<double> place(const std::vector<double>& u, const std::vector<double>& m) const;
  const Spec& spec_;
  const JointFamily& family_;
  const std::vector<DesignVariable>& vars_;
};

}  // namespace vj
