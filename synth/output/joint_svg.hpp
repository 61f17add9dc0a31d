// The pieces every drawing of a joint shares (svg_drawing, the motion's animation and filmstrip):
// the view from world to pixels, the stationary link's walls and the desired path.
#pragma once
#include <algorithm>
#include <sstream>
#include <string>

#include "geometry/wall_piece.hpp"
#include "objectives/joint.hpp"
#include "synth/output/svg_format.hpp"

namespace vj {

// A world box [length] drawn `scale` pixels per unit, y up.
struct SvgView {
  double x0 = 0.0, y0 = 0.0, x1 = 1.0, y1 = 1.0, scale = 1.0;
  double px(double x) const { return (x - x0) * scale; }
  double py(double y) const { return (y1 - y) * scale; }
};

// Plates filled grey, thin walls as lines, each with its index as a tooltip.
inline std::string walls_svg(const Joint& j, const SvgView& v) {
  std::ostringstream s;
  for (std::size_t k = 0; k < j.walls.size(); ++k) {
    const Wall w = flattened(j.walls[k], 0.1 / v.scale);  // arcs as chords within a tenth of a pixel
    s << (w.closed ? "<polygon" : "<polyline") << " points=\"";
    for (Vec2 p : w.points) s << svg_num(v.px(p.x)) << "," << svg_num(v.py(p.y)) << " ";
    s << "\" fill=\"" << (w.closed ? "#d4d4d4" : "none") << "\" stroke=\"#444\" stroke-width=\"1.5\"><title>wall " << k << "</title></"
      << (w.closed ? "polygon" : "polyline") << ">\n";
  }
  return s.str();
}

// The reference point's desired path over the window, dashed.
inline std::string desired_path_svg(const Joint& j, const SvgView& v, const Interval& win) {
  std::ostringstream s;
  s << "<polyline points=\"" << svg_num(v.px(win.lo)) << "," << svg_num(v.py(desired_y(j, win.lo))) << " " << svg_num(v.px(0)) << ","
    << svg_num(v.py(0)) << " " << svg_num(v.px(win.hi)) << "," << svg_num(v.py(desired_y(j, win.hi)))
    << "\" fill=\"none\" stroke=\"#1f5fbf\" stroke-dasharray=\"6 4\" stroke-width=\"1.5\"/>\n";
  return s.str();
}

// A contact drawn at pose q, for the caller to finish with its attributes and `</tag>` (or "/>"):
// "<circle cx=.. cy=.. r=.." for a circle (at least min_px, so a point contact shows), or
// "<polygon points=\"..\"" for a shape that is not one, its outline (shape_outline) turned with
// the link. `reach`: its drawn size from its center [px], where its label goes.
struct ContactSvg {
  std::string open, tag;
  double reach = 0.0;
};
inline ContactSvg contact_svg(const Contact& c, const Pose& q, const SvgView& v, double min_px = 2.5) {
  const Vec2 p = contact_world(c, q);
  const ShapeOutline o = shape_outline(c.shape);
  std::ostringstream s;
  if (o.outline.empty()) {
    const double r = std::max(o.radius * v.scale, min_px);
    s << "<circle cx=\"" << svg_num(v.px(p.x)) << "\" cy=\"" << svg_num(v.py(p.y)) << "\" r=\"" << svg_num(r) << "\"";
    return {s.str(), "circle", r};
  }
  s << "<polygon points=\"";
  for (const Vec2& d : o.outline) {
    const Vec2 w = p + rotate(d, q.psi);
    s << svg_num(v.px(w.x)) << "," << svg_num(v.py(w.y)) << " ";
  }
  s << "\"";
  return {s.str(), "polygon", std::max(bounding_radius(c.shape) * v.scale, min_px)};
}

}  // namespace vj
