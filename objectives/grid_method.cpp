#include "objectives/grid_method.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "objectives/link_slice.hpp"

namespace vj {

std::string GridOptions::invalid_reason() const {
  std::ostringstream os;
  // Each count at most 100,000 (the profile holds nx points); their product is bounded by the
  // command's work limit, each grid pose a pose test.
  if (nx < 1 || ny < 1 || npsi < 1 || nx > 100000 || ny > 100000 || npsi > 100000)
    os << "grid size: expected counts from 1 to 100000, got " << nx << "x" << ny << "x" << npsi;
  else if (!(x.lo < x.hi)) os << "grid x window: expected LO < HI, got " << x.lo << ":" << x.hi;
  else if (!(y.lo < y.hi)) os << "grid y window: expected LO < HI, got " << y.lo << ":" << y.hi;
  else if (!(psi.lo < psi.hi)) os << "grid psi window: expected LO < HI, got " << psi.lo << ":" << psi.hi;
  return os.str();
}

GridOptions default_grid(const Joint& j, Interval x_window) {
  GridOptions g;
  g.x = x_window;
  const double s = joint_scale(j);
  g.y = {-0.2 * s, 0.2 * s};
  g.y_relative = true;
  return g;
}

Evaluation evaluate_grid(const Joint& j, const GridOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Evaluation ev;
  ev.method = "grid";
  ev.window = opt.x;
  ev.window_source = "option";
  ev.psi_limit = std::max(std::fabs(opt.psi.lo), std::fabs(opt.psi.hi));
  const double tol = opt.tol_rel * joint_scale(j);
  ev.profile.resize(opt.nx);
  std::vector<bool> any(opt.nx, false);
  for (int ix = 0; ix < opt.nx; ++ix) ev.profile[ix].x = opt.x.lo + ix * opt.x.width() / opt.nx;
  for (int ip = 0; ip < opt.npsi; ++ip) {
    const double psi = opt.psi.lo + ip * opt.psi.width() / opt.npsi;
    for (int iy = 0; iy < opt.ny; ++iy) {
      const double yg = opt.y.lo + iy * opt.y.width() / opt.ny;
      for (int ix = 0; ix < opt.nx; ++ix) {
        ProfilePoint& p = ev.profile[ix];
        const double yd = desired_y(j, p.x);
        const double y = opt.y_relative ? yd + yg : yg;
        ++ev.work;
        if (!pose_feasible(j, Pose{p.x, y, psi}, tol)) continue;
        any[ix] = true;
        p.psi_plus = std::max(p.psi_plus, psi);
        p.psi_minus = std::min(p.psi_minus, psi);
        p.translation = std::max(p.translation, std::fabs(y - yd));
      }
    }
  }
  for (int ix = 0; ix < opt.nx; ++ix) {
    ProfilePoint& p = ev.profile[ix];
    p.desired_feasible = any[ix];
    const double peak = std::max(p.psi_plus, -p.psi_minus);
    if (peak > ev.max_rotation) {
      ev.max_rotation = peak;
      ev.argmax_x = p.x;
      ev.argmax_psi = p.psi_plus >= -p.psi_minus ? p.psi_plus : p.psi_minus;
    }
    if (p.translation > ev.max_translation) {
      ev.max_translation = p.translation;
      ev.argmax_translation_x = p.x;
    }
  }
  ev.block = check_desired_path(j, opt.x, tol);
  ev.blocked = ev.block.blocked;
  ev.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return ev;
}

}  // namespace vj
