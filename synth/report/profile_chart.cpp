#include "synth/report/profile_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "geometry/angles.hpp"

namespace vj {

namespace {

std::string fmt2(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string label(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// Round tick spacing near range / 5: 1, 2 or 5 times a power of ten.
double tick_step(double range) {
  const double target = range / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= target) return m * p;
  return 10.0 * p;
}

}  // namespace

std::string profile_chart_svg(const Evaluation& ev, const ProfileChartOptions& opt) {
  const double left = 60, right = 20, top = 20, bottom = 70;
  const double pw = opt.width_px - left - right, ph = opt.height_px - top - bottom;
  double x0 = ev.window.lo, x1 = ev.window.hi;
  if (!(x1 > x0)) x1 = x0 + 1.0;
  double ymax = 0.0;
  for (const ProfilePoint& p : ev.profile) ymax = std::max({ymax, p.psi_plus * kRadToDeg, -p.psi_minus * kRadToDeg});
  if (!(ymax > 0.0)) ymax = 1.0;
  const double ystep = tick_step(2.0 * ymax);
  ymax = std::ceil(ymax / ystep) * ystep;
  auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
  auto py = [&](double deg) { return top + (ymax - deg) / (2.0 * ymax) * ph; };

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << opt.width_px << "\" height=\"" << opt.height_px
    << "\" viewBox=\"0 0 " << opt.width_px << " " << opt.height_px << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  // Grid and ticks.
  for (double d = -ymax; d <= ymax + 1e-9 * ymax; d += ystep) {
    s << "<path d=\"M" << fmt2(left) << "," << fmt2(py(d)) << "h" << fmt2(pw) << "\" stroke=\"" << (std::fabs(d) < 1e-12 ? "#888" : "#e3e3e3")
      << "\"/>\n<text x=\"" << fmt2(left - 6) << "\" y=\"" << fmt2(py(d) + 4) << "\" text-anchor=\"end\">" << label(d) << "</text>\n";
  }
  const double xstep = tick_step(x1 - x0);
  for (double x = std::ceil(x0 / xstep) * xstep; x <= x1 + 1e-9 * (x1 - x0); x += xstep)
    s << "<path d=\"M" << fmt2(px(x)) << "," << fmt2(top) << "v" << fmt2(ph) << "\" stroke=\"" << (std::fabs(x) < 1e-9 * xstep ? "#888" : "#e3e3e3")
      << "\"/>\n<text x=\"" << fmt2(px(x)) << "\" y=\"" << fmt2(top + ph + 16) << "\" text-anchor=\"middle\">" << label(x) << "</text>\n";
  // The two branches.
  for (int sign : {+1, -1}) {
    std::string d;
    for (const ProfilePoint& p : ev.profile) {
      const double deg = (sign > 0 ? p.psi_plus : p.psi_minus) * kRadToDeg;
      d += (d.empty() ? "M" : "L") + fmt2(px(p.x)) + "," + fmt2(py(std::clamp(deg, -ymax, ymax)));
    }
    s << "<path d=\"" << d << "\" fill=\"none\" stroke=\"" << (sign > 0 ? "#1f5fbf" : "#c0392b") << "\" stroke-width=\"1.8\"/>\n";
  }
  // The maximum, marked where it is reached.
  if (!ev.profile.empty())
    s << "<circle cx=\"" << fmt2(px(ev.argmax_x)) << "\" cy=\"" << fmt2(py(ev.argmax_psi * kRadToDeg)) << "\" r=\"4\" fill=\"#f39c12\"><title>max "
      << label(ev.max_rotation * kRadToDeg) << " deg at x = " << label(ev.argmax_x) << "</title></circle>\n";
  s << "<text x=\"" << fmt2(left + pw / 2) << "\" y=\"" << fmt2(top + ph + 34) << "\" text-anchor=\"middle\">reference-point x ["
    << opt.x_unit << "] (transition at 0)</text>\n";
  s << "<text transform=\"translate(14," << fmt2(top + ph / 2) << ") rotate(-90)\" text-anchor=\"middle\">rotation psi [deg]</text>\n";
  char cap[256];
  std::snprintf(cap, sizeof cap, "%s: blue psi_max(x), red psi_min(x); orange: the maximum, %.4g deg at x = %.4g", opt.title.c_str(),
                ev.max_rotation * kRadToDeg, ev.argmax_x);
  s << "<text x=\"" << fmt2(left) << "\" y=\"" << fmt2(opt.height_px - 10.0) << "\">" << cap << "</text>\n</svg>\n";
  return s.str();
}

}  // namespace vj
