// The answer for walls known only to within a distance: a drawing's curves are read as chords
// within a certified distance d of the curves drawn, both ways (cad/curve_flatten.hpp), and ends
// joined within d. Every point of the drawn walls is then within d of the walls read and back, so
//   free(contacts grown by d, walls read)  is inside  free(contacts, walls drawn)
//   free(contacts, walls drawn)            is inside  free(contacts shrunk by d, walls read)
// (a center at least r + d from the read walls is at least r from the drawn ones, and one at least
// r from the drawn walls is at least r - d from the read ones). Each measure of rotation grows
// with the free set it is taken over (a larger set holds a larger component of the desired path),
// so the grown joint's lower bounds and the shrunk joint's upper bounds bracket the drawing's own
// values. Limits: a contact smaller than d cannot be shrunk (no upper bound then); a grown joint
// that is blocked gives no lower bound but 0, and the drawing's own path may be blocked; a shrunk
// joint that is blocked proves the drawing's joint blocked. The walls read blocking the path while
// the shrunk joint's is clear decides nothing: the block is within the walls' distance from the
// drawing (`block_undecided`).
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "synth/io/eval_settings.hpp"

namespace vj {

struct DrawnBracket {
  double deviation = 0.0;        // d [length]
  bool read_blocked = false;     // the walls read, contacts as given: the desired path is blocked
  bool grown_blocked = false;    // contacts grown by d: the desired path is blocked (lower bounds 0)
  bool upper_available = true;   // false: a contact smaller than d (no upper bounds)
  bool shrunk_blocked = false;   // contacts shrunk by d: blocked, so the drawn joint is blocked too
  double slice_lo = 0.0, slice_hi = 0.0;  // the slice measure's bracket [rad]
  bool has_reach = false;
  double reach_lo = 0.0, reach_hi = 0.0;  // the reachable rotation's [rad]: grown lower, shrunk upper
};

// The joint with every contact offset by d (grown d > 0, shrunk d < 0); false when a contact
// cannot be shrunk that far.
bool offset_contacts(const Joint& j, double d, Joint& out);

// Two evaluations, grown and shrunk, with `settings` (the play probe off: it answers another
// question); `read_blocked` is the read joint's own blocked check.
DrawnBracket drawn_bracket(const Joint& j, double deviation, bool read_blocked, const EvalSettings& settings, FieldStyle style);

// The walls read block the desired path, and nothing shows that the walls drawn do: the shrunk
// joint's path is clear, or no contact could be shrunk. The read answer "blocked" is then not the
// drawing's; read it finer to decide.
bool block_undecided(const DrawnBracket& b);

// The warning `eval` prints (and --strict makes an error) when the block is undecided.
std::string block_undecided_warning(const DrawnBracket& b, const std::string& unit);
// The same when the walls read block the path and --no-drawn-bracket skipped the check.
std::string block_unchecked_warning(double deviation, const std::string& unit);

nlohmann::json drawn_bracket_to_json(const DrawnBracket& b);
std::string drawn_bracket_summary(const DrawnBracket& b, const std::string& unit);

}  // namespace vj
