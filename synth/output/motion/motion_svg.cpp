#include "synth/output/motion/motion_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "geometry/angles.hpp"
#include "objectives/evaluate.hpp"
#include "synth/io/text_escape.hpp"
#include "synth/output/svg_drawing.hpp"
#include "synth/output/joint_svg.hpp"
#include "synth/output/svg_format.hpp"

namespace vj {

namespace {

constexpr const char* kTurned = "#d35400";
constexpr const char* kFailed = "#c0392b";

using View = SvgView;

// The rotation as drawn: `factor` times the true one about the reference point.
Pose drawn(const Pose& q, double factor) { return Pose{q.x, q.y, q.psi * factor}; }

double factor_of(const Motion& m) {
  if (m.kind == MotionKind::escapes) return 1.0;  // tens of degrees: true size
  std::vector<Pose> turned;
  for (const MotionFrame& f : m.frames)
    if (f.turned_shown) turned.push_back(f.turned);
  return drawn_rotation_factor(turned);
}

// Every contact of every frame, as drawn, with a margin.
View view_of(const Joint& j, const Motion& m, double factor, double width) {
  double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf, rmax = 0.0;
  auto take = [&](const Pose& q) {
    for (const Contact& c : j.contacts) {
      const Vec2 p = contact_world(c, q);
      const double r = bounding_radius(c.shape);
      x0 = std::min(x0, p.x - r); x1 = std::max(x1, p.x + r);
      y0 = std::min(y0, p.y - r); y1 = std::max(y1, p.y + r);
      rmax = std::max(rmax, r);
    }
  };
  for (const MotionFrame& f : m.frames) {
    take(f.on_path);
    if (f.turned_shown) take(drawn(f.turned, factor));
  }
  const double margin = 0.12 * std::max(x1 - x0, y1 - y0) + 2.0 * rmax;
  View v{x0 - margin, y0 - margin, x1 + margin, y1 + margin, 1.0};
  v.scale = width / (v.x1 - v.x0);
  return v;
}

// The walls and the desired path, inside the view's clip.
std::string still_layer(const Joint& j, const View& v) {
  return walls_svg(j, v) + desired_path_svg(j, v, j.window ? *j.window : default_window(j));
}

// The link at q: its contacts and a guide through their centers (the body is not modelled).
std::string link_at(const Joint& j, const Pose& q, const View& v, const char* colour, double width, int culprit, bool names) {
  std::ostringstream s;
  if (j.contacts.size() > 1) {
    s << "<polygon points=\"";
    for (const Contact& c : j.contacts) {
      const Vec2 p = contact_world(c, q);
      s << svg_num(v.px(p.x)) << "," << svg_num(v.py(p.y)) << " ";
    }
    s << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-opacity=\"0.5\" stroke-width=\"1\"/>\n";
  }
  for (std::size_t i = 0; i < j.contacts.size(); ++i) {
    const Vec2 p = contact_world(j.contacts[i], q);
    const bool bad = static_cast<int>(i) == culprit;
    const ContactSvg shape = contact_svg(j.contacts[i], q, v);
    const double r = shape.reach;
    s << shape.open << " fill=\""
      << (bad ? kFailed : colour) << "\" fill-opacity=\"" << (bad ? 0.6 : 0.25) << "\" stroke=\"" << (bad ? kFailed : colour)
      << "\" stroke-width=\"" << svg_num(bad ? 2.5 : width) << "\"/>\n";
    if (names || bad)
      s << "<text x=\"" << svg_num(v.px(p.x) + r + 2) << "\" y=\"" << svg_num(v.py(p.y) - r - 2) << "\" fill=\"" << (bad ? kFailed : "#111")
        << "\">" << markup_escape(j.contacts[i].name) << "</text>\n";
  }
  s << "<path d=\"M" << svg_num(v.px(q.x) - 4) << "," << svg_num(v.py(q.y)) << "h8M" << svg_num(v.px(q.x)) << "," << svg_num(v.py(q.y) - 4)
    << "v8\" stroke=\"" << colour << "\" stroke-width=\"1.2\"/>\n";
  return s.str();
}

// Every digit, for the data attributes tools read.
std::string full(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << (std::fabs(v) < 0.5 * std::pow(10.0, -digits) ? 0.0 : v);
  return s.str();
}

// One frame's drawing (without the still layer) and its line of words.
std::string frame_body(const Joint& j, const Motion& m, const MotionFrame& f, const View& v, double factor, bool last) {
  std::ostringstream s;
  s << link_at(j, f.on_path, v, "#777", 1.2, last && m.kind == MotionKind::blocked ? f.culprit : -1, false);
  if (f.turned_shown) s << link_at(j, drawn(f.turned, factor), v, m.kind == MotionKind::escapes ? kFailed : kTurned, 1.6, -1, f.peak);
  return s.str();
}

std::string frame_words(const Motion& m, const MotionFrame& f, double factor) {
  std::string w = "x = " + fixed(f.x, 3);
  if (f.turned_shown) {
    w += m.kind == MotionKind::escapes ? ", turned " : ", turned up to ";
    w += fixed(f.turned.psi * kRadToDeg, 3) + " deg";
    if (factor != 1.0) w += " (drawn " + fixed(factor, 0) + " times)";
  }
  if (f.peak) w += ": the most rotated reachable pose";
  return w;
}

// The caption's two lines: what the colours mean, and the exaggeration.
std::pair<std::string, std::string> caption_lines(const Joint& j, const Motion& m, const MotionDrawOptions& opt, double factor) {
  const std::string first = opt.title + ": theta = " + fixed(j.theta * kRadToDeg, 2) + " deg; grey: the link on the desired path (dashed)";
  if (m.kind == MotionKind::escapes) return {first, "red: the link escaping, at true size"};
  if (m.kind == MotionKind::blocked) return {first, "red: the contact that meets a wall"};
  return {first, "orange: turned as far as the slice there lets it" +
                     std::string(factor != 1.0 ? ", its rotation drawn " + fixed(factor, 0) + " times larger" : " (true size)")};
}

}  // namespace

std::string motion_animation_svg(const Joint& j, const Motion& m, const MotionDrawOptions& opt) {
  const double factor = factor_of(m);
  const double w = opt.width_px;
  const View v = view_of(j, m, factor, w);
  const double h = (v.y1 - v.y0) * v.scale, caption = 82.0;
  // Each frame's time on screen: the peak frame (or a failure's last) dwells.
  std::vector<double> begin, end;
  double t = 0.0;
  for (std::size_t k = 0; k < m.frames.size(); ++k) {
    const bool dwell = m.frames[k].peak || (m.kind != MotionKind::turns && k + 1 == m.frames.size());
    begin.push_back(t);
    t += dwell ? opt.peak_seconds : opt.frame_seconds;
    end.push_back(t);
  }
  const double total = t;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << svg_num(w) << "\" height=\"" << svg_num(h + caption) << "\" viewBox=\"0 0 "
    << svg_num(w) << " " << svg_num(h + caption) << "\" font-family=\"sans-serif\" font-size=\"13\" data-frames=\"" << m.frames.size()
    << "\" data-loop-seconds=\"" << total << "\" data-peak-frame=\"" << m.peak_frame << "\">\n";
  s << "<title>" << markup_escape(opt.title) << ": the link moving along its path</title>\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<defs><clipPath id=\"" << opt.id << "-clip\"><rect width=\"" << svg_num(w) << "\" height=\"" << svg_num(h) << "\"/></clipPath></defs>\n";
  s << "<g clip-path=\"url(#" << opt.id << "-clip)\">\n" << still_layer(j, v) << "</g>\n";
  for (std::size_t k = 0; k < m.frames.size(); ++k) {
    const MotionFrame& f = m.frames[k];
    const double a = begin[k] / total, b = end[k] / total;
    // Discrete visibility over one loop: hidden, shown from a to b, hidden.
    std::string values, times;
    if (a <= 0.0) { values = "visible;hidden"; times = "0;" + std::to_string(b); }
    else if (b >= 1.0) { values = "hidden;visible"; times = "0;" + std::to_string(a); }
    else { values = "hidden;visible;hidden"; times = "0;" + std::to_string(a) + ";" + std::to_string(b); }
    s << "<g class=\"vj-frame\" visibility=\"" << (k == 0 ? "visible" : "hidden") << "\" data-x=\"" << full(f.x) << "\" data-psi-deg=\""
      << full(f.turned_shown ? f.turned.psi * kRadToDeg : 0.0) << "\" data-peak=\"" << (f.peak ? 1 : 0) << "\" data-begin=\"" << full(begin[k])
      << "\" data-end=\"" << full(end[k]) << "\">\n";
    s << "<animate attributeName=\"visibility\" calcMode=\"discrete\" values=\"" << values << "\" keyTimes=\"" << times << "\" dur=\""
      << total << "s\" repeatCount=\"indefinite\"/>\n";
    s << "<g clip-path=\"url(#" << opt.id << "-clip)\">\n" << frame_body(j, m, f, v, factor, k + 1 == m.frames.size()) << "</g>\n";
    s << "<text x=\"12\" y=\"" << svg_num(h + 20) << "\" fill=\"" << (f.peak ? kTurned : "#111") << "\">" << markup_escape(frame_words(m, f, factor))
      << "</text>\n</g>\n";
  }
  const auto [c1, c2] = caption_lines(j, m, opt, factor);
  s << "<text x=\"12\" y=\"" << svg_num(h + 40) << "\">" << markup_escape(c1) << "</text>\n";
  s << "<text x=\"12\" y=\"" << svg_num(h + 58) << "\">" << markup_escape(c2) << "</text>\n";
  if (!m.failure.empty())
    s << "<text x=\"12\" y=\"" << svg_num(h + 76) << "\" fill=\"" << kFailed << "\">" << markup_escape(m.failure) << "</text>\n";
  s << "</svg>\n";
  return s.str();
}

std::string motion_filmstrip_svg(const Joint& j, const Motion& m, const MotionDrawOptions& opt) {
  const double factor = factor_of(m);
  const int n = std::clamp(opt.panels, 2, 12), cols = n <= 4 ? n : (n + 1) / 2, rows = (n + cols - 1) / cols;
  const double pw = opt.width_px / static_cast<double>(cols);
  const View v = view_of(j, m, factor, pw - 8.0);
  const double ph = (v.y1 - v.y0) * v.scale + 40.0, caption = 64.0;
  // The panels: evenly over the frames, the peak (or a failure's last frame) among them.
  std::vector<std::size_t> pick;
  const std::size_t last = m.frames.size() - 1;
  for (int k = 0; k < n; ++k) pick.push_back(static_cast<std::size_t>(std::llround(static_cast<double>(last) * k / (n - 1))));
  if (m.peak_frame >= 0) {
    std::size_t nearest = 0;
    for (std::size_t k = 1; k < pick.size(); ++k)
      if (std::labs(static_cast<long>(pick[k]) - m.peak_frame) < std::labs(static_cast<long>(pick[nearest]) - m.peak_frame)) nearest = k;
    pick[nearest] = static_cast<std::size_t>(m.peak_frame);
  }
  std::sort(pick.begin(), pick.end());
  const double W = opt.width_px, H = rows * ph + caption;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << svg_num(W) << "\" height=\"" << svg_num(H) << "\" viewBox=\"0 0 " << svg_num(W)
    << " " << svg_num(H) << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s << "<title>" << markup_escape(opt.title) << ": filmstrip of the link moving along its path</title>\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<defs><clipPath id=\"" << opt.id << "-pclip\"><rect width=\"" << svg_num(pw - 8.0) << "\" height=\"" << svg_num(ph - 40.0)
    << "\"/></clipPath><g id=\"" << opt.id << "-still\">" << still_layer(j, v) << "</g></defs>\n";
  for (std::size_t k = 0; k < pick.size(); ++k) {
    const MotionFrame& f = m.frames[pick[k]];
    const double ox = 4.0 + static_cast<double>(k % cols) * pw, oy = static_cast<double>(k / cols) * ph;
    s << "<g class=\"vj-panel\" transform=\"translate(" << svg_num(ox) << "," << svg_num(oy) << ")\" data-x=\"" << full(f.x) << "\" data-peak=\""
      << (f.peak ? 1 : 0) << "\">\n<g clip-path=\"url(#" << opt.id << "-pclip)\"><use href=\"#" << opt.id << "-still\"/>\n"
      << frame_body(j, m, f, v, factor, pick[k] == last) << "</g>\n";
    s << "<rect width=\"" << svg_num(pw - 8.0) << "\" height=\"" << svg_num(ph - 40.0) << "\" fill=\"none\" stroke=\""
      << (f.peak ? kTurned : "#999") << "\" stroke-width=\"" << (f.peak ? 2.5 : 1.0) << "\"/>\n";
    // Two short lines a panel: where, and how far it turns.
    const std::string turn = !f.turned_shown ? "" : (f.peak ? "most rotated: " : "turned ") + fixed(f.turned.psi * kRadToDeg, 3) + " deg";
    s << "<text x=\"2\" y=\"" << svg_num(ph - 24.0) << "\" fill=\"" << (f.peak ? kTurned : "#111") << "\">x = " << fixed(f.x, 3) << "</text>\n";
    if (!turn.empty()) s << "<text x=\"2\" y=\"" << svg_num(ph - 9.0) << "\" fill=\"" << (f.peak ? kTurned : "#111") << "\">" << turn << "</text>\n";
    s << "</g>\n";
  }
  const auto [c1, c2] = caption_lines(j, m, opt, factor);
  s << "<text x=\"4\" y=\"" << svg_num(rows * ph + 16.0) << "\">" << markup_escape(c1) << "</text>\n";
  s << "<text x=\"4\" y=\"" << svg_num(rows * ph + 34.0) << "\">" << markup_escape(c2) << "</text>\n";
  if (!m.failure.empty())
    s << "<text x=\"4\" y=\"" << svg_num(rows * ph + 52.0) << "\" fill=\"" << kFailed << "\">" << markup_escape(m.failure) << "</text>\n";
  s << "</svg>\n";
  return s.str();
}

MotionDrawings draw_motion(const GeometryFile& g, int frames, int panels) {
  const Evaluation ev = evaluate_exact(g.joint);
  ReachResult reach;
  if (!ev.blocked) reach = reachable_rotation(g.joint, ev);
  MotionOptions mo;
  mo.frames = frames;
  const Motion m = joint_motion(g.joint, ev, ev.blocked ? nullptr : &reach, mo);
  MotionDrawOptions d;
  d.title = joint_type_title(g.generator);
  d.unit = unit_words(g);
  d.panels = panels;
  return {motion_animation_svg(g.joint, m, d), motion_filmstrip_svg(g.joint, m, d)};
}

}  // namespace vj
