#include "synth/io/drawn_bracket.hpp"

#include <cstdio>

#include "geometry/angles.hpp"

namespace vj {

bool offset_contacts(const Joint& j, double d, Joint& out) {
  out = j;
  for (Contact& c : out.contacts) {
    const std::optional<ContactShape> s = offset_shape(c.shape, d);
    if (!s) return false;
    c.shape = *s;
  }
  return true;
}

DrawnBracket drawn_bracket(const Joint& j, double deviation, bool read_blocked, const EvalSettings& settings, FieldStyle style) {
  DrawnBracket b;
  b.deviation = deviation;
  b.read_blocked = read_blocked;
  EvalSettings s = settings;
  s.play_probe = 0.0;
  Joint grown, shrunk;
  offset_contacts(j, deviation, grown);
  const EvalRun lo = run_evaluation(grown, s, style);
  b.has_reach = lo.has_reach;
  b.grown_blocked = lo.slice.blocked;
  if (!b.grown_blocked) {
    b.slice_lo = lo.slice.max_rotation;
    if (lo.has_reach) b.reach_lo = lo.reach.rotation();
  }
  b.upper_available = offset_contacts(j, -deviation, shrunk);
  if (!b.upper_available) return b;
  const EvalRun hi = run_evaluation(shrunk, s, style);
  b.shrunk_blocked = hi.slice.blocked;
  b.slice_hi = hi.slice.max_rotation;
  if (hi.has_reach) b.reach_hi = hi.reach.upper_available ? hi.reach.rotation_upper() : hi.reach_options.psi_limit;
  return b;
}

bool block_undecided(const DrawnBracket& b) { return b.read_blocked && !(b.upper_available && b.shrunk_blocked); }

std::string block_undecided_warning(const DrawnBracket& b, const std::string& unit) {
  char line[700];
  std::snprintf(line, sizeof line,
                "block undecided: the walls read block the desired path, but the walls drawn are known only to within %.3g%s of "
                "them, and %s; the drawing's own joint may be blocked or free (the distance is the curves' --chord-tol and the "
                "largest gap joined: read the curves finer, or close the gaps in the drawing, to decide)",
                b.deviation, unit.empty() ? "" : (" " + unit).c_str(),
                b.upper_available ? "with every contact shrunk by that much the path is clear" : "a contact is smaller than that distance");
  return line;
}

std::string block_unchecked_warning(double deviation, const std::string& unit) {
  char line[400];
  std::snprintf(line, sizeof line,
                "block not checked against the drawing: the walls read block the desired path, but they are known only to within "
                "%.3g%s of the walls drawn, and --no-drawn-bracket skipped the check that decides it",
                deviation, unit.empty() ? "" : (" " + unit).c_str());
  return line;
}

nlohmann::json drawn_bracket_to_json(const DrawnBracket& b) {
  nlohmann::json o;
  o["deviation"] = b.deviation;
  o["read_blocked"] = b.read_blocked;
  o["block_undecided"] = block_undecided(b);
  o["grown_blocked"] = b.grown_blocked;
  o["shrunk_blocked"] = b.shrunk_blocked;
  o["upper_available"] = b.upper_available;
  auto deg = [](double r) { return r * kRadToDeg; };
  o["slice_lo_rad"] = b.slice_lo;
  o["slice_lo_deg"] = deg(b.slice_lo);
  o["slice_hi_rad"] = b.upper_available ? nlohmann::json(b.slice_hi) : nlohmann::json();
  o["slice_hi_deg"] = b.upper_available ? nlohmann::json(deg(b.slice_hi)) : nlohmann::json();
  if (b.has_reach) {
    o["reachable_lo_rad"] = b.reach_lo;
    o["reachable_lo_deg"] = deg(b.reach_lo);
    o["reachable_hi_rad"] = b.upper_available ? nlohmann::json(b.reach_hi) : nlohmann::json();
    o["reachable_hi_deg"] = b.upper_available ? nlohmann::json(deg(b.reach_hi)) : nlohmann::json();
  }
  return o;
}

std::string drawn_bracket_summary(const DrawnBracket& b, const std::string& unit) {
  char line[400];
  std::string out;
  std::snprintf(line, sizeof line, "as drawn (walls read within %.3g%s of the drawing's curves; contacts grown and shrunk by it):\n",
                b.deviation, unit.empty() ? "" : (" " + unit).c_str());
  out += line;
  if (b.upper_available && b.shrunk_blocked) return out + "  blocked: even with every contact shrunk the desired path is blocked\n";
  if (block_undecided(b))
    out += "  block UNDECIDED: the walls read block the desired path, but by less than their distance from the drawing; the "
           "drawing's own path may be clear (the bracket below is for that case)\n";
  auto hi = [&](double v) {
    if (!b.upper_available) return std::string("(no upper bound: a contact is smaller than the distance)");
    char t[64];
    std::snprintf(t, sizeof t, "%.6f deg", v * kRadToDeg);
    return std::string(t);
  };
  std::snprintf(line, sizeof line, "  slice measure in [%.6f deg, %s]\n", b.slice_lo * kRadToDeg, hi(b.slice_hi).c_str());
  out += line;
  if (b.has_reach) {
    std::snprintf(line, sizeof line, "  reachable rotation in [%.6f deg, %s]\n", b.reach_lo * kRadToDeg, hi(b.reach_hi).c_str());
    out += line;
  }
  if (b.grown_blocked)
    out += "  (no lower bound but 0: with every contact grown the desired path is blocked, as it is for contacts that touch their "
           "walls with no play; the drawing's own path may be blocked too)\n";
  return out;
}

}  // namespace vj
