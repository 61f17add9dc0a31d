// The thesis's brute-force "numerical approach" (section 3.2, Appendix A.2), kept as an
// independent cross-check: a grid of poses over x, y and psi, each tested for feasibility on its
// own. Semantics of A.2: grid point k of N along an axis is lo + k (hi - lo) / N (the window's
// high end is not sampled), y is absolute unless y_relative, and the result is the largest |psi|
// over ALL valid poses (not only the component of the desired pose).
#pragma once
#include "objectives/evaluation.hpp"
#include "objectives/joint.hpp"

namespace vj {

struct GridOptions {
  int nx = 300, ny = 300, npsi = 200;  // grid points per axis
  Interval x{-0.1, 0.2};               // reference-point x window [length]
  Interval y{0.0, 0.2};                // y window [length]: absolute, or offset from y_d(x)
  bool y_relative = false;             // y is measured from the desired path y_d(x)
  Interval psi{-0.05235987755982988, 0.05235987755982988};  // [rad]; A.2: -3 to 3 degrees
  double tol_rel = 1e-9;               // touching tolerance, relative to joint_scale()

  std::string invalid_reason() const;  // empty when valid
};

// Defaults for a joint when the user gives no window: the exact method's x-window and a y band
// of +-0.2 joint_scale about the desired path, psi in [-3, 3] degrees.
GridOptions default_grid(const Joint& j, Interval x_window);

Evaluation evaluate_grid(const Joint& j, const GridOptions& opt);

}  // namespace vj
