#include "synth/output/report/cspace_drawing.hpp"

#include "geometry/wall_piece.hpp"
#include "objectives/touching.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "geometry/angles.hpp"
#include "geometry/cspace_slice.hpp"
#include "objectives/link_slice.hpp"
#include "synth/output/svg_format.hpp"
#include "synth/io/text_escape.hpp"

namespace vj {

namespace {

const char* const kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf"};

}  // namespace

std::string cspace_slice_svg(const Joint& j, double psi, const CSpaceDrawOptions& opt) {
  const Interval full = j.window ? *j.window : default_window(j);
  const double half = 0.5 * opt.zoom * (full.hi - full.lo), mid = std::clamp(0.0, full.lo + half, full.hi - half);
  const Interval win{mid - half, mid + half};
  // The view: the window in x, the path's rise over it in y, with a margin of a few radii; or a
  // box about the focus point.
  const double rmax = largest_radius(j);
  double x0, x1, y0, y1;
  if (opt.focus) {
    x0 = opt.focus_point.x - opt.focus_half_width;
    x1 = opt.focus_point.x + opt.focus_half_width;
    y0 = opt.focus_point.y - 0.75 * opt.focus_half_width;
    y1 = opt.focus_point.y + 0.75 * opt.focus_half_width;
  } else {
    const double ya = std::min(desired_y(j, win.lo), desired_y(j, win.hi)), yb = std::max(desired_y(j, win.lo), desired_y(j, win.hi));
    const double margin = 0.1 * (win.hi - win.lo) + 2.0 * rmax;
    x0 = win.lo;
    x1 = win.hi;
    y0 = std::min(ya, 0.0) - margin;
    y1 = std::max(yb, 0.0) + margin;
  }
  const double scale = std::min(opt.max_width_px / (x1 - x0), opt.max_height_px / (y1 - y0));
  const double w = (x1 - x0) * scale, h = (y1 - y0) * scale, axis = 18.0, caption = 46.0 + axis;
  auto px = [&](double x) { return (x - x0) * scale; };
  auto py = [&](double y) { return (y1 - y) * scale; };

  CSpaceSliceOptions so;
  so.disk_vertices = opt.disk_vertices;
  so.fit = DiskFit::Circumscribed;
  so.clip_x = {x0, x1};
  so.clip_y = {y0, y1};
  so.clip_margin = 2.0 / scale;  // two pixels beyond the view, so no clipped edge shows
  // A picture: arcs as chords within a tenth of a pixel (the CGAL slice reads straight edges).
  std::vector<Wall> walls;
  for (const Wall& wall : j.walls) walls.push_back(flattened(wall, 0.1 / scale));
  const CSpaceSlice slice(walls, j.contacts, psi, so);
  auto holds = [&](std::size_t i) { return i < opt.holds.size() && opt.holds[i]; };

  std::ostringstream s;  // the body; the header, whose width fits the caption, is put before it at the end
  s << "<defs><clipPath id=\"" << opt.id << "-clip\"><rect width=\"" << svg_num(w) << "\" height=\"" << svg_num(h) << "\"/></clipPath></defs>\n"
    << "<g clip-path=\"url(#" << opt.id << "-clip)\">\n";
  // The union of the obstacles in grey (what is left white is free), then each contact's
  // obstacle outline in its colour, so one can tell which contact closes which side.
  auto path_of = [&](const SlicePolygon& p) {
    std::string d;
    auto ring = [&](const std::vector<Vec2>& pts) {
      for (std::size_t k = 0; k < pts.size(); ++k) d += (k ? "L" : "M") + svg_num(px(pts[k].x)) + "," + svg_num(py(pts[k].y));
      d += "Z";
    };
    ring(p.outer);
    for (const auto& hole : p.holes) ring(hole);
    return d;
  };
  for (const SlicePolygon& p : slice.forbidden())
    s << "<path d=\"" << path_of(p) << "\" fill=\"#cfcfcf\" fill-rule=\"evenodd\" stroke=\"none\"/>\n";
  for (std::size_t i = 0; i < slice.contact_count(); ++i) {
    const char* colour = kPalette[i % (sizeof kPalette / sizeof *kPalette)];
    for (const SlicePolygon& p : slice.obstacle(i))
      s << "<path d=\"" << path_of(p) << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << (holds(i) ? "3.2" : "1.6")
        << "\" stroke-opacity=\"0.85\"><title>"
        << markup_escape(j.contacts[i].name) << " would enter a wall inside this outline</title></path>\n";
  }
  // The desired path of the reference point, over the obstacles.
  if (opt.mark_point)
    s << "<circle class=\"vj-pose\" cx=\"" << svg_num(px(opt.point.x)) << "\" cy=\"" << svg_num(py(opt.point.y))
      << "\" r=\"5\" fill=\"none\" stroke=\"#d35400\" stroke-width=\"2\"><title>the most rotated pose's reference point</title></circle>\n";
  s << "<polyline points=\"" << svg_num(px(win.lo)) << "," << svg_num(py(desired_y(j, win.lo))) << " " << svg_num(px(0.0)) << "," << svg_num(py(0.0))
    << " " << svg_num(px(win.hi)) << "," << svg_num(py(desired_y(j, win.hi)))
    << "\" fill=\"none\" stroke=\"#111\" stroke-dasharray=\"6 4\" stroke-width=\"1.5\"/>\n";
  // Free y thinner than kThinPx on screen (a zero-play joint's free set at psi = 0 is the desired
  // path itself, of zero width), found column by column (every kColumnPx) from the exact slice of
  // the whole link (objectives/link_slice.hpp), not from the drawn polygons, and drawn over the
  // path kThinPx wide in cyan: a thin interval continues the previous column's nearest one as a
  // line (a sloped channel moves several pixels a column), or starts a tick.
  constexpr double kThinPx = 3.0, kColumnPx = 2.0, kJoinPx = 24.0;
  std::string thin;
  {
    SliceOptions lo;
    lo.tol = touching_tolerance(j);
    std::vector<Interval> ys;
    std::vector<double> before, now;  // mids [px] of the thin intervals of the previous column and this one
    for (double c = 0.5 * kColumnPx; c < w; c += kColumnPx) {
      const double x = x0 + c / scale;
      feasible_link_y(j, x, psi, lo, ys);
      now.clear();
      for (const Interval& f : ys) {
        if (f.hi < y0 || f.lo > y1 || (f.hi - f.lo) * scale >= kThinPx) continue;
        const double mid = py(0.5 * (f.lo + f.hi));
        now.push_back(mid);
        const double* join = nullptr;
        for (const double& m : before)
          if (std::fabs(m - mid) <= kJoinPx && (!join || std::fabs(m - mid) < std::fabs(*join - mid))) join = &m;
        if (join) thin += "M" + svg_num(c - kColumnPx) + "," + svg_num(*join) + "L" + svg_num(c) + "," + svg_num(mid);
        else thin += "M" + svg_num(c) + "," + svg_num(mid - 0.5 * kThinPx) + "v" + svg_num(kThinPx);
      }
      before.swap(now);
    }
  }
  if (!thin.empty())
    s << "<path class=\"thin-free\" d=\"" << thin << "\" stroke=\"#00a5c8\" stroke-width=\"" << svg_num(kThinPx)
      << "\" stroke-opacity=\"0.9\" stroke-linecap=\"round\" fill=\"none\"><title>free, but thinner than 3 px at this scale: "
         "widened to show</title></path>\n";
  // The axes: the reference point's x and y [unit], ticks at round values; y's labels inside the
  // plot, on a white halo so they read over grey, centred on their ticks except at the plot's top
  // and bottom, where a centred label would reach outside the figure ("20" was cut at the top):
  // it hangs below the tick there, or stands above it.
  const double step = nice_length(std::max(x1 - x0, y1 - y0) / 6.0);
  for (double t = std::ceil(y0 / step) * step; t <= y1; t += step) {
    const double at = py(t), base = at < 10.0 ? at + 13.0 : at > h - 4.0 ? at - 3.0 : at + 4.0;
    s << "<line x1=\"0\" y1=\"" << svg_num(at) << "\" x2=\"6\" y2=\"" << svg_num(at) << "\" stroke=\"#111\"/><text x=\"9\" y=\""
      << svg_num(base) << "\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">" << svg_num_short(t)
      << "</text>\n";
  }
  s << "</g>\n<rect width=\"" << svg_num(w) << "\" height=\"" << svg_num(h) << "\" fill=\"none\" stroke=\"#111\"/>\n";
  // x's labels centred on their ticks, except at the plot's ends, where a centred label would
  // reach outside the figure (issue 25: "-0.5" was cut at x = 0.01): it starts or ends there.
  for (double t = std::ceil(x0 / step) * step; t <= x1; t += step) {
    const double at = px(t);
    const char* anchor = at < 20.0 ? "start" : at > w - 20.0 ? "end" : "middle";
    s << "<line x1=\"" << svg_num(at) << "\" y1=\"" << svg_num(h) << "\" x2=\"" << svg_num(at) << "\" y2=\"" << svg_num(h + 5)
      << "\" stroke=\"#111\"/><text x=\"" << svg_num(at) << "\" y=\"" << svg_num(h + 17) << "\" text-anchor=\"" << anchor << "\">"
      << svg_num_short(t) << "</text>\n";
  }
  // Legend, scale bar and caption, under the x axis.
  const double h0 = h;
  {
  const double h = h0 + axis;
  double lx = 8.0;
  for (std::size_t i = 0; i < j.contacts.size(); ++i) {
    if (!(inscribed_radius(j.contacts[i].shape) > 0.0)) continue;  // no area, no obstacle drawn
    s << "<rect x=\"" << svg_num(lx) << "\" y=\"" << svg_num(h + 8) << "\" width=\"12\" height=\"12\" fill=\"" << kPalette[i % 8]
      << "\"/><text x=\"" << svg_num(lx + 16) << "\" y=\"" << svg_num(h + 18) << "\">" << markup_escape(j.contacts[i].name) << (holds(i) ? " holds" : "")
      << "</text>\n";
    lx += 24.0 + 8.0 * (j.contacts[i].name.size() + (holds(i) ? 6 : 0));
  }
  if (!thin.empty()) {
    s << "<rect x=\"" << svg_num(lx) << "\" y=\"" << svg_num(h + 8) << "\" width=\"12\" height=\"12\" fill=\"#00a5c8\"/><text x=\""
      << svg_num(lx + 16) << "\" y=\"" << svg_num(h + 18) << "\">free, thinner than 3 px (widened)</text>\n";
  }
  char cap[200];
  std::snprintf(cap, sizeof cap, "%s, psi = %.4g deg, x in [%.3g, %.3g] %s%s", opt.title.c_str(), psi * kRadToDeg, x0, x1,
                opt.unit.c_str(), slice.skipped().empty() ? "" : "; point contacts left out");
  const std::string caption_text = std::string(cap) + " (axes: the reference point's x and y)";
  s << "<text x=\"8\" y=\"" << svg_num(h + 38) << "\">" << markup_escape(caption_text) << "</text>\n</svg>\n";
  // Wide enough for the plot, the legend and the caption (about 6.5 px a character at 12 px).
  const double sw = std::max({w, 320.0, lx + 230.0 * !thin.empty(), 16.0 + 6.5 * static_cast<double>(caption_text.size())});
  std::ostringstream head;
  head << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << svg_num(sw) << "\" height=\"" << svg_num(h0 + caption) << "\" viewBox=\"0 0 "
       << svg_num(sw) << " " << svg_num(h0 + caption) << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
       << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  return head.str() + s.str();
  }
}

}  // namespace vj
