#include "synth/output/report/profile_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "geometry/angles.hpp"
#include "synth/output/svg_format.hpp"
#include "synth/io/text_escape.hpp"

namespace vj {

namespace {

std::string label(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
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
  const double ystep = nice_length(2.0 * ymax / 5.0);
  ymax = std::ceil(ymax / ystep) * ystep;
  auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
  auto py = [&](double deg) { return top + (ymax - deg) / (2.0 * ymax) * ph; };

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << opt.width_px << "\" height=\"" << opt.height_px
    << "\" viewBox=\"0 0 " << opt.width_px << " " << opt.height_px << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  // Grid and ticks.
  for (double d = -ymax; d <= ymax + 1e-9 * ymax; d += ystep) {
    s << "<path d=\"M" << svg_num(left) << "," << svg_num(py(d)) << "h" << svg_num(pw) << "\" stroke=\"" << (std::fabs(d) < 1e-12 ? "#888" : "#e3e3e3")
      << "\"/>\n<text x=\"" << svg_num(left - 6) << "\" y=\"" << svg_num(py(d) + 4) << "\" text-anchor=\"end\">" << label(d) << "</text>\n";
  }
  const double xstep = nice_length((x1 - x0) / 5.0);
  for (double x = std::ceil(x0 / xstep) * xstep; x <= x1 + 1e-9 * (x1 - x0); x += xstep)
    s << "<path d=\"M" << svg_num(px(x)) << "," << svg_num(top) << "v" << svg_num(ph) << "\" stroke=\"" << (std::fabs(x) < 1e-9 * xstep ? "#888" : "#e3e3e3")
      << "\"/>\n<text x=\"" << svg_num(px(x)) << "\" y=\"" << svg_num(top + ph + 16) << "\" text-anchor=\"middle\">" << label(x) << "</text>\n";
  // The two branches.
  for (int sign : {+1, -1}) {
    std::string d;
    for (const ProfilePoint& p : ev.profile) {
      const double deg = (sign > 0 ? p.psi_plus : p.psi_minus) * kRadToDeg;
      d += (d.empty() ? "M" : "L") + svg_num(px(p.x)) + "," + svg_num(py(std::clamp(deg, -ymax, ymax)));
    }
    s << "<path d=\"" << d << "\" fill=\"none\" stroke=\"" << (sign > 0 ? "#1f5fbf" : "#c0392b") << "\" stroke-width=\"1.8\"/>\n";
  }
  // The maximum, marked where it is reached.
  if (!ev.profile.empty())
    s << "<circle cx=\"" << svg_num(px(ev.argmax_x)) << "\" cy=\"" << svg_num(py(ev.argmax_psi * kRadToDeg)) << "\" r=\"4\" fill=\"#f39c12\"><title>max "
      << label(ev.max_rotation * kRadToDeg) << " deg at x = " << label(ev.argmax_x) << "</title></circle>\n";
  s << "<text x=\"" << svg_num(left + pw / 2) << "\" y=\"" << svg_num(top + ph + 34) << "\" text-anchor=\"middle\">reference-point x ["
    << opt.x_unit << "] (transition at 0)</text>\n";
  s << "<text transform=\"translate(14," << svg_num(top + ph / 2) << ") rotate(-90)\" text-anchor=\"middle\">rotation psi [deg]</text>\n";
  char cap[256];
  std::snprintf(cap, sizeof cap, "%s: blue psi_max(x), red psi_min(x); orange: the maximum, %.4g deg at x = %.4g", opt.title.c_str(),
                ev.max_rotation * kRadToDeg, ev.argmax_x);
  s << "<text x=\"" << svg_num(left) << "\" y=\"" << svg_num(opt.height_px - 10.0) << "\">" << markup_escape(cap) << "</text>\n</svg>\n";
  return s.str();
}

}  // namespace vj
