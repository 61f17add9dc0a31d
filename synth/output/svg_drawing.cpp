#include "synth/output/svg_drawing.hpp"

#include "geometry/angles.hpp"
#include "objectives/evaluate.hpp"
#include "objectives/touching.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "synth/output/joint_svg.hpp"
#include "synth/output/svg_format.hpp"
#include "synth/io/text_escape.hpp"

namespace vj {

namespace {

}  // namespace

double drawn_rotation_factor(const std::vector<Pose>& poses) {
  double psi = 0.0;
  for (const Pose& q : poses) psi = std::max(psi, std::fabs(q.psi) * kRadToDeg);
  if (psi == 0.0 || psi >= 5.0) return 1.0;
  return std::min(20.0, std::max(1.0, std::round(10.0 / psi)));
}

std::string draw_joint_svg(const Joint& j, const Evaluation* ev, const DrawOptions& opt) {
  const Interval win = j.window ? *j.window : default_window(j);
  std::vector<double> xs = opt.pose_xs;
  if (xs.empty()) xs = {0.6 * win.lo, 0.25 * win.lo, 0.0, 0.25 * win.hi, 0.6 * win.hi};
  const bool blocked = ev && ev->blocked;
  if (blocked) xs.push_back(ev->block.x);

  // The view: every drawn contact, grown by its radius, with a margin.
  double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf, rmax = 0.0;
  for (double x : xs)
    for (const Contact& c : j.contacts) {
      const Vec2 p = contact_world(c, Pose{x, desired_y(j, x), 0.0});
      const double r = bounding_radius(c.shape);
      x0 = std::min(x0, p.x - r); x1 = std::max(x1, p.x + r);
      y0 = std::min(y0, p.y - r); y1 = std::max(y1, p.y + r);
      rmax = std::max(rmax, r);
    }
  const double margin = 0.25 * std::max(x1 - x0, y1 - y0) + 2.0 * rmax;
  x0 -= margin; x1 += margin; y0 -= margin; y1 += margin;
  const double scale = opt.width_px / (x1 - x0);
  const SvgView v{x0, y0, x1, y1, scale};
  const double w = opt.width_px, h = (y1 - y0) * scale, caption = 88.0;

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << svg_num(w) << "\" height=\"" << svg_num(h + caption)
    << "\" viewBox=\"0 0 " << svg_num(w) << " " << svg_num(h + caption) << "\" font-family=\"sans-serif\" font-size=\"13\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<defs><clipPath id=\"" << opt.id << "-clip\"><rect width=\"" << svg_num(w) << "\" height=\"" << svg_num(h) << "\"/></clipPath></defs>\n";
  s << "<g clip-path=\"url(#" << opt.id << "-clip)\">\n";
  s << walls_svg(j, v) << desired_path_svg(j, v, win);
  // The moving link at each pose; the pose at x = 0 (or nearest) gets the contact names.
  std::size_t named = 0;
  for (std::size_t k = 1; k < xs.size(); ++k)
    if (std::fabs(xs[k]) < std::fabs(xs[named])) named = k;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    const bool block_pose = blocked && k + 1 == xs.size();
    const Pose q{xs[k], desired_y(j, xs[k]), 0.0};
    const char* colour = block_pose ? "#c0392b" : (k == named ? "#111" : "#888");
    if (j.contacts.size() > 1) {  // the link's body, only a guide: the thesis does not model it
      s << "<polygon points=\"";
      for (const Contact& c : j.contacts) {
        const Vec2 p = contact_world(c, q);
        s << svg_num(v.px(p.x)) << "," << svg_num(v.py(p.y)) << " ";
      }
      s << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-opacity=\"0.35\" stroke-width=\"1\"/>\n";
    }
    for (std::size_t i = 0; i < j.contacts.size(); ++i) {
      const Contact& c = j.contacts[i];
      const Vec2 p = contact_world(c, q);
      const bool culprit = block_pose && static_cast<int>(i) == ev->block.contact;
      const ContactSvg shape = contact_svg(c, q, v);
      const double rad = shape.reach;
      s << shape.open << " fill=\""
        << (culprit ? "#e74c3c" : "none") << "\" fill-opacity=\"0.5\" stroke=\"" << (culprit ? "#c0392b" : colour)
        << "\" stroke-width=\"" << (culprit ? 2.5 : 1.2) << "\"><title>" << markup_escape(c.name) << " at x = " << xs[k] << "</title></" << shape.tag << ">\n";
      if (k == named || culprit)
        s << "<text x=\"" << svg_num(v.px(p.x) + rad + 3) << "\" y=\"" << svg_num(v.py(p.y) - rad - 2) << "\" fill=\"" << (culprit ? "#c0392b" : "#111")
          << "\">" << markup_escape(c.name) << "</text>\n";
    }
    s << "<path d=\"M" << svg_num(v.px(q.x) - 4) << "," << svg_num(v.py(q.y)) << "h8M" << svg_num(v.px(q.x)) << "," << svg_num(v.py(q.y) - 4)
      << "v8\" stroke=\"" << colour << "\" stroke-width=\"1.2\"/>\n";
  }
  const double factor = opt.exaggerate > 0.0 ? opt.exaggerate : drawn_rotation_factor(opt.highlight);
  for (const Pose& true_pose : opt.highlight) {
    const Pose q{true_pose.x, true_pose.y, true_pose.psi * factor};
    for (const Contact& c : j.contacts) {
      const ContactSvg shape = contact_svg(c, q, v);
      s << shape.open << " fill=\"#f39c12\" fill-opacity=\"0.35\" stroke=\"#d35400\" stroke-width=\"1.5\"><title>" << markup_escape(c.name)
        << " at the highlighted pose</title></" << shape.tag << ">\n";
    }
    if (j.contacts.size() > 1) {
      s << "<polygon points=\"";
      for (const Contact& c : j.contacts) {
        const Vec2 p = contact_world(c, q);
        s << svg_num(v.px(p.x)) << "," << svg_num(v.py(p.y)) << " ";
      }
      s << "\" fill=\"none\" stroke=\"#d35400\" stroke-width=\"1.2\"/>\n";
    }
  }
  s << "</g>\n";
  // Scale bar and caption.
  const double bar = nice_length(0.2 * (x1 - x0));
  const double by = h + 18;
  s << "<path d=\"M12," << svg_num(by) << "h" << svg_num(bar * scale) << "\" stroke=\"#111\" stroke-width=\"3\"/>\n";
  s << "<text x=\"" << svg_num(16 + bar * scale) << "\" y=\"" << svg_num(by + 4) << "\">" << bar << " " << markup_escape(opt.unit) << "</text>\n";
  std::ostringstream cap;
  cap.precision(4);
  cap << (opt.title.empty() ? "joint" : opt.title) << ": theta = " << j.theta * kRadToDeg << " deg, "
      << j.contacts.size() << " contacts; dashed: desired path";
  s << "<text x=\"12\" y=\"" << svg_num(by + 22) << "\">" << markup_escape(cap.str()) << "</text>\n";
  std::ostringstream at;
  at.precision(4);
  at << "poses at x =";
  for (std::size_t k = 0; k < xs.size() - (blocked ? 1 : 0); ++k) at << " " << xs[k];
  s << "<text x=\"12\" y=\"" << svg_num(by + 40) << "\">" << at.str() << "</text>\n";
  if (blocked)
    s << "<text x=\"12\" y=\"" << svg_num(by + 58) << "\" fill=\"#c0392b\">BLOCKED: " << markup_escape(ev->block.what) << "</text>\n";
  for (const Pose& q : opt.highlight) {
    std::ostringstream hl;
    hl.precision(4);
    hl << "orange: the pose x = " << q.x << ", y = " << q.y << ", psi = " << q.psi * kRadToDeg << " deg";
    if (factor != 1.0) hl << ", its rotation drawn " << factor << " times larger";
    s << "<text x=\"12\" y=\"" << svg_num(by + 58) << "\" fill=\"#d35400\">" << hl.str() << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

std::string draw_geometry_svg(const GeometryFile& g, bool show_peak, DrawOptions opt) {
  opt.unit = unit_words(g);
  opt.title = drawing_title(g.generator);
  Evaluation ev;
  if (show_peak) {
    ev = evaluate_exact(g.joint);
    if (has_slice_peak(ev)) opt.highlight.push_back(slice_peak_pose(g.joint, ev));
  } else {  // only the blocked check is needed
    ev.block = check_desired_path(g.joint, resolve_window(g.joint, std::nullopt, nullptr), touching_tolerance(g.joint));
    ev.blocked = ev.block.blocked;
  }
  return draw_joint_svg(g.joint, &ev, opt);
}

}  // namespace vj
