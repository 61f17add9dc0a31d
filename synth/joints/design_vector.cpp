#include "synth/joints/design_vector.hpp"

#include <algorithm>

#include "geometry/angles.hpp"
#include "geometry/contact_shape.hpp"

namespace vj {

std::string DesignVariable::name() const {
  const auto of_contact = [this] { return contact < 0 ? std::string() : "_c" + std::to_string(contact + 1); };
  switch (kind) {
    case DesignKind::ch1: return "ch1";
    case DesignKind::ch2: return "ch2";
    case DesignKind::radius: return "radius";
    case DesignKind::contact_radius: return "radius_c" + std::to_string(contact + 1);
    case DesignKind::offset_extra: return "offset_extra";
    case DesignKind::start_offset_extra: return "start_offset_extra";
    case DesignKind::shape_size: return "shape_size" + of_contact();
    case DesignKind::vertex_x: return "vertex" + std::to_string(vertex + 1) + "_x" + of_contact();
    case DesignKind::vertex_y: return "vertex" + std::to_string(vertex + 1) + "_y" + of_contact();
  }
  return "?";
}

namespace {

// A shape's searched values: a family's size, a polygon's vertices.
struct ShapeValues {
  double size = 0.0;
  std::vector<Vec2> vertices;
};
ShapeValues start_values(const ContactShapeSpec& c) {
  ShapeValues v{c.size.lo, {}};
  for (const auto& xy : c.vertices) v.vertices.push_back({0.5 * (xy[0].lo + xy[0].hi), 0.5 * (xy[1].lo + xy[1].hi)});
  return v;
}
std::vector<Vec2> shape_polygon_of(const ContactShapeSpec& c, const ShapeValues& v) {
  if (c.kind != "polygon") return shape_family_polygon(c.kind, v.size, c.angle_deg);
  std::vector<Vec2> pts = v.vertices;
  for (Vec2& q : pts) q = rotate(q, c.angle_deg * kDegToRad);
  return pts;
}

}  // namespace

DesignPoint design_point(const Spec& spec, const std::vector<DesignVariable>& vars, const std::vector<double>& x,
                         int contacts) {
  DesignPoint d;
  JointParams& p = d.params;
  p.theta = spec.theta;
  p.ch1 = spec.ch1.lo;
  p.ch2 = spec.ch2.lo;
  p.radius = spec.radius.lo;
  p.clearance = spec.clearance;  // every design made with the spec's play (the registry places the walls)
  p.clearance2 = spec.clearance2;
  // Each shape's values: [0] the spec's contact_shape, [k + 1] contact k's own; searched ones
  // from x, the others fixed (a polygon's fixed vertices at their value).
  std::vector<ShapeValues> shapes;
  shapes.push_back(start_values(spec.contact_shape));
  for (int k = 0; k < contacts; ++k) shapes.push_back(start_values(spec.shape_of(k)));
  for (std::size_t k = 0; k < vars.size(); ++k) {
    switch (vars[k].kind) {
      case DesignKind::ch1: p.ch1 = x[k]; break;
      case DesignKind::ch2: p.ch2 = x[k]; break;
      case DesignKind::radius: p.radius = x[k]; break;
      case DesignKind::contact_radius:
        if (p.radii.empty()) p.radii.assign(static_cast<std::size_t>(contacts), p.radius);
        p.radii[static_cast<std::size_t>(vars[k].contact)] = x[k];
        break;
      case DesignKind::offset_extra: d.offset_extra = x[k]; break;
      case DesignKind::start_offset_extra: d.start_offset_extra = x[k]; break;
      case DesignKind::shape_size: shapes[static_cast<std::size_t>(vars[k].contact + 1)].size = x[k]; break;
      case DesignKind::vertex_x: shapes[static_cast<std::size_t>(vars[k].contact + 1)].vertices[static_cast<std::size_t>(vars[k].vertex)].x = x[k]; break;
      case DesignKind::vertex_y: shapes[static_cast<std::size_t>(vars[k].contact + 1)].vertices[static_cast<std::size_t>(vars[k].vertex)].y = x[k]; break;
    }
  }
  if (!p.radii.empty()) p.radius = *std::max_element(p.radii.begin(), p.radii.end());  // walls by the largest
  if (spec.contact_shapes.empty()) {
    if (spec.contact_shape.kind != "circle") p.contact_polygons = {shape_polygon_of(spec.contact_shape, shapes[0])};
  } else if (spec.has_shapes()) {
    for (int k = 0; k < contacts; ++k) {
      const bool own = &spec.shape_of(k) != &spec.contact_shape;
      p.contact_polygons.push_back(shape_polygon_of(spec.shape_of(k), shapes[own ? static_cast<std::size_t>(k + 1) : 0]));
    }
  }
  return d;
}

std::vector<DesignVariable> shape_variables(const Spec& spec, int contacts) {
  std::vector<DesignVariable> vars;
  const auto add = [&vars](const ContactShapeSpec& c, int contact) {
    if (c.kind == "circle") return;
    if (c.kind != "polygon") {
      if (!c.size.fixed()) vars.push_back({DesignKind::shape_size, contact, c.size.lo, c.size.hi, c.size.lo});
      return;
    }
    for (std::size_t v = 0; v < c.vertices.size(); ++v)
      for (int axis = 0; axis < 2; ++axis) {
        const Range& r = c.vertices[v][static_cast<std::size_t>(axis)];
        if (!r.fixed())
          vars.push_back({axis == 0 ? DesignKind::vertex_x : DesignKind::vertex_y, contact, r.lo, r.hi, 0.5 * (r.lo + r.hi), static_cast<int>(v)});
      }
  };
  bool common = false;
  for (int k = 0; k < contacts; ++k) common = common || &spec.shape_of(k) == &spec.contact_shape;
  if (common) add(spec.contact_shape, -1);
  for (int k = 0; k < contacts; ++k)
    if (&spec.shape_of(k) != &spec.contact_shape) add(spec.shape_of(k), k);
  return vars;
}

void split_common_radius(std::vector<DesignVariable>& vars, std::vector<double>& x, int contacts) {
  const auto common = std::find_if(vars.begin(), vars.end(), [](const DesignVariable& v) { return v.kind == DesignKind::radius; });
  if (common == vars.end()) return;
  const auto k = common - vars.begin();
  const DesignVariable v = *common;
  const double r = x[static_cast<std::size_t>(k)];
  x.erase(x.begin() + k);
  vars.erase(common);
  for (int c = 0; c < contacts; ++c) {
    vars.push_back({DesignKind::contact_radius, c, v.lo, v.hi, r});
    x.push_back(r);
  }
}

}  // namespace vj

namespace vj {

void add_if_free(std::vector<DesignVariable>& vars, DesignKind kind, const Range& range, double nominal) {
  if (!range.fixed()) vars.push_back({kind, -1, range.lo, range.hi, std::clamp(nominal, range.lo, range.hi)});
}

}  // namespace vj
