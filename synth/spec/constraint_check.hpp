// One constraint of a synthesis problem, checked on a design: `value sense bound` must hold.
// Families (synth/joints/) add their own (Eq. 5.1, Eq. 6.1); synthesis adds the spec's (loads,
// sizes). Reported in summary.json and the report, never folded into a rotation.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace vj {

struct ConstraintCheck {
  std::string name;   // what is checked, for people, with its unit
  double value = 0.0;
  double bound = 0.0;
  std::string sense;  // "<=" or ">=": value sense bound must hold
  bool satisfied = false;
  bool yes_no = false;  // a condition, not a quantity: value and bound are 1 (holds) and 0 (does not)
  // Checks made once per contact share `group` (the check without the contact, for people:
  // "radius of every contact >= the spec's minimum [mm]") and name the contact in `contact`;
  // both empty for a check of the whole joint. Tables fold a group whose checks all hold.
  std::string group, contact;
  // For a yes/no check that fails: how far from holding, in (0, 1] (a load case's unbalanced
  // share), so that the search's violation has a slope toward feasibility; 1 when not measured.
  double degree = 1.0;
  // What it means when it fails, for people, as a finding ("escapes", "cannot carry load case
  // \"twist\""); empty: "breaks <name>" (finding_words).
  std::string finding;
  // A stable name for code (advice, tests), never shown: "extent", "load_radius", "loads_carried",
  // "blocked", "escapes", "eq_5_1", "channel_2", "eq_6_1", "radius_max", "radius_min", "face_pressure", "as_made".
  std::string id;
};

// A measured check's numbers for people, " (2.5, expected <= 2.4)"; "" for a yes/no check.
inline std::string check_numbers(const ConstraintCheck& c) {
  if (c.yes_no) return "";
  char b[96];
  std::snprintf(b, sizeof b, " (%.6g, expected %s %.6g)", c.value, c.sense.c_str(), c.bound);
  return b;
}

// A failed check as a finding: its own words, else the check named with its numbers.
inline std::string finding_words(const ConstraintCheck& c) {
  if (!c.finding.empty()) return c.finding;
  return "breaks \"" + c.name + "\"" + check_numbers(c);
}

// The same check with its stable id and its finding's words.
inline ConstraintCheck said(ConstraintCheck c, std::string id, std::string finding) {
  c.id = std::move(id);
  c.finding = std::move(finding);
  return c;
}

// The check `value sense bound`, with a relative slack of 1e-12 for the rounding of the last step.
inline ConstraintCheck check(const std::string& name, double value, const std::string& sense, double bound) {
  const double slack = 1e-12 * std::max(1.0, std::fabs(bound));
  const bool ok = sense == "<=" ? value <= bound + slack : value >= bound - slack;
  ConstraintCheck c;
  c.name = name;
  c.value = value;
  c.bound = bound;
  c.sense = sense;
  c.satisfied = ok;
  return c;
}

// A condition that holds or not ("desired path not blocked"), shown as yes / no.
inline ConstraintCheck holds(const std::string& name, bool ok) {
  ConstraintCheck c = check(name, ok ? 1.0 : 0.0, ">=", 1.0);
  c.yes_no = true;
  return c;
}

// One contact's share of a per-contact check: named "<what> of <contact> <rest>", grouped as
// "<what> of every contact <rest>".
inline ConstraintCheck contact_check(const std::string& what, const std::string& contact, const std::string& rest, double value,
                                     const std::string& sense, double bound) {
  ConstraintCheck c = check(what + " of " + contact + " " + rest, value, sense, bound);
  c.group = what + " of every contact " + rest;
  c.contact = contact;
  return c;
}

}  // namespace vj
