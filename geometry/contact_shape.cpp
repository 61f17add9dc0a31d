#include "geometry/contact_shape.hpp"

#include <cmath>

#include "geometry/angles.hpp"
#include "geometry/vertical_slice.hpp"

namespace vj {

namespace {
// std::visit with one lambda per shape (C++17's overload idiom).
template <class... F> struct Cases : F... { using F::operator()...; };
template <class... F> Cases(F...) -> Cases<F...>;
}  // namespace

std::string shape_kind(const ContactShape& s) {
  return std::visit(Cases{[](const Circle&) { return std::string("circle"); }}, s);
}

ContactShape scaled_shape(const ContactShape& s, double k) {
  return std::visit(Cases{[k](const Circle& c) { return ContactShape{Circle{k * c.radius}}; }}, s);
}

std::optional<ContactShape> offset_shape(const ContactShape& s, double d) {
  return std::visit(Cases{[d](const Circle& c) -> std::optional<ContactShape> {
                      if (c.radius + d < 0.0) return std::nullopt;
                      return ContactShape{Circle{c.radius + d}};
                    }},
                    s);
}

double bounding_radius(const ContactShape& s) {
  return std::visit(Cases{[](const Circle& c) { return c.radius; }}, s);
}

double inscribed_radius(const ContactShape& s) {
  return std::visit(Cases{[](const Circle& c) { return c.radius; }}, s);
}

double support_distance(const ContactShape& s, double, Vec2) {
  return std::visit(Cases{[](const Circle& c) { return c.radius; }}, s);
}

void rooms_on_vertical_line(const std::vector<Wall>& walls, const ContactShape& s, double, double u,
                            const SliceOptions& opt, std::vector<Interval>& out) {
  // A circle is the same at every rotation: its rooms are those of the walls grown by its radius.
  std::visit(Cases{[&](const Circle& c) { rooms_on_vertical_line(walls, c.radius, u, opt, out); }}, s);
}

std::vector<Vec2> shape_polygon(const ContactShape& s, double, int n, DiskFit fit) {
  return std::visit(Cases{[&](const Circle& c) {
                      std::vector<Vec2> pts;
                      if (!(c.radius > 0.0)) return pts;
                      // The vertex coordinates are rounded doubles, so the radius is nudged by
                      // 1e-12 (relative) to keep the polygon strictly inside (inscribed) or
                      // outside (circumscribed) the circle despite that rounding.
                      const double rho = fit == DiskFit::Inscribed ? c.radius * (1.0 - 1e-12)
                                                                   : c.radius / std::cos(kPi / n) * (1.0 + 1e-12);
                      pts.reserve(static_cast<std::size_t>(n));
                      for (int k = 0; k < n; ++k) {
                        const double a = 2.0 * kPi * k / n;
                        pts.push_back({rho * std::cos(a), rho * std::sin(a)});
                      }
                      return pts;
                    }},
                    s);
}

ShapeOutline shape_outline(const ContactShape& s) {
  return std::visit(Cases{[](const Circle& c) { return ShapeOutline{c.radius}; }}, s);
}

double hertz_radius(const ContactShape& s) {
  return std::visit(Cases{[](const Circle& c) { return c.radius; }}, s);
}

double circle_radius(const ContactShape& s) {
  const Circle* c = std::get_if<Circle>(&s);
  return c ? c->radius : -1.0;
}

}  // namespace vj
