// The design vector of a synthesis problem: named, typed variables (no parsing of names back),
// and the one mapping from a design point to a generator's parameters that every family shares.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "synth/joints/joint_params.hpp"
#include "synth/spec/spec.hpp"

namespace vj {

enum class DesignKind {
  ch1,                 // channel 1 width between contact-center lines [mm]
  ch2,                 // channel 2 width [mm]
  radius,              // one radius for every contact [mm]
  contact_radius,      // one contact's radius [mm]; `contact` says which
  offset_extra,        // the first pair's wall end offset beyond the smallest clear one [mm]
  start_offset_extra,  // the second pair's wall start offset beyond the smallest clear one [mm]
  shape_size,          // a shape's size (spec's contact_shape, or `contact`'s own) [mm]
  vertex_x,            // a polygon shape's vertex `vertex`, its x about the center [mm]
  vertex_y,            // and its y [mm]
};

struct DesignVariable {
  DesignKind kind = DesignKind::ch1;
  int contact = -1;  // contact_radius: the contact's index (0 is c1); a shape's variable: the
                     // contact whose own shape it is, -1 the spec's contact_shape
  double lo = 0.0, hi = 0.0, nominal = 0.0;
  int vertex = -1;   // vertex_x, vertex_y: the vertex's index
  // The name in summary.json's design_names: "ch1", "radius", "radius_c3", "offset_extra",
  // "shape_size", "shape_size_c2", "vertex1_x", "vertex3_y_c2", ...
  std::string name() const;
};

// What a design point sets. Lengths in mm; offsets are extras beyond the smallest clear ones.
struct DesignPoint {
  JointParams params;             // theta, ch1, ch2, radius (the largest), radii (per contact)
  double offset_extra = 0.0;
  double start_offset_extra = 0.0;
};

// The spec's fixed values, then x[k] for each variable; with per-contact radii, `params.radius`
// is the largest (the walls are placed for it) and `params.radii` has `contacts` entries.
DesignPoint design_point(const Spec& spec, const std::vector<DesignVariable>& vars, const std::vector<double>& x,
                         int contacts);

// The design vector with the common radius replaced by one radius per contact, each starting at
// `r` (synthesis searches one radius per contact); `x` is rewritten alongside. No common radius:
// unchanged.
// The spec's contact shapes' variables (appended to every family's design vector at
// registration): a family's size, or each polygon vertex coordinate, where its range is not
// fixed; the spec's contact_shape once if some of the `contacts` takes it, then each contact's own.
std::vector<DesignVariable> shape_variables(const Spec& spec, int contacts);

void split_common_radius(std::vector<DesignVariable>& vars, std::vector<double>& x, int contacts);

}  // namespace vj

namespace vj {

// Appends a variable of `kind` over `range` when the spec leaves it free (lo < hi).
void add_if_free(std::vector<DesignVariable>& vars, DesignKind kind, const Range& range, double nominal);

}  // namespace vj
