// What the families whose first pair is a P1 (P1P1, P1P2) share in synthesis: the design vector
// (ch1, ch2 when the family uses it, mid-range; one common radius, nominal at the spec's minimum,
// which synthesis splits per contact before it searches, see synth/search/synthesize.cpp; the wall
// offsets as extras beyond the smallest clear ones) and Eq. 6.1, which the offsets then meet by
// construction.
#pragma once
#include "synth/joints/family.hpp"
#include "synth/joints/thesis_constraints.hpp"

namespace vj {

// Sets f's design, params and constraints; `contacts` is the synthesized variation's count.
inline void set_p1_first_synthesis(JointFamily& f, int variation, int contacts, bool uses_ch2) {
  f.synthesis_variation = variation;
  f.synthesis_contacts = contacts;
  f.design = [uses_ch2](const Spec& s) {
    std::vector<DesignVariable> v;
    add_if_free(v, DesignKind::ch1, s.ch1, 0.5 * (s.ch1.lo + s.ch1.hi));
    if (uses_ch2) add_if_free(v, DesignKind::ch2, s.ch2, 0.5 * (s.ch2.lo + s.ch2.hi));
    add_if_free(v, DesignKind::radius, s.radius, s.radius.lo);
    v.push_back({DesignKind::offset_extra, -1, 0.0, s.radius.hi, 0.0});
    v.push_back({DesignKind::start_offset_extra, -1, 0.0, s.radius.hi, 0.0});
    return v;
  };
  f.params = [contacts](const Spec& s, const std::vector<DesignVariable>& v, const std::vector<double>& x) {
    DesignPoint d = design_point(s, v, x, contacts);
    set_wall_offsets(d.params, d.offset_extra, d.start_offset_extra);
    return d.params;
  };
  f.constraints = [](const Spec&, const JointParams& p) { return std::vector<ConstraintCheck>{eq_6_1_check(p)}; };
}

}  // namespace vj
