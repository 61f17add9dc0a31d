#include "synth/joints/design_vector.hpp"

#include <algorithm>

namespace vj {

std::string DesignVariable::name() const {
  switch (kind) {
    case DesignKind::ch1: return "ch1";
    case DesignKind::ch2: return "ch2";
    case DesignKind::radius: return "radius";
    case DesignKind::contact_radius: return "radius_c" + std::to_string(contact + 1);
    case DesignKind::offset_extra: return "offset_extra";
    case DesignKind::start_offset_extra: return "start_offset_extra";
    case DesignKind::shape_size: return "shape_size";
  }
  return "?";
}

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
  double shape_size = spec.contact_shape.size.lo;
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
      case DesignKind::shape_size: shape_size = x[k]; break;
    }
  }
  if (!p.radii.empty()) p.radius = *std::max_element(p.radii.begin(), p.radii.end());  // walls by the largest
  p.contact_polygon = shape_family_polygon(spec.contact_shape.kind, shape_size, spec.contact_shape.angle_deg);
  return d;
}

std::optional<DesignVariable> shape_variable(const Spec& spec) {
  const Range& r = spec.contact_shape.size;
  if (spec.contact_shape.kind == "circle" || r.fixed()) return std::nullopt;
  return DesignVariable{DesignKind::shape_size, -1, r.lo, r.hi, r.lo};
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
