// What one vjsynth command may spend (issue 21, item 5; README, "Limits"). The evaluator's time
// goes where a contact meets a wall edge: each slice (every contact against every edge), each cell
// of the reachable search, each pose test and each load case's contact search. Those meetings are
// counted here, and a command's meter stops the command with WorkLimitExceeded once it has spent
// its limit, whatever the input's mix of wall points, contacts, samples, search work, evaluations,
// load cases and sweep points: so no command under the limits runs past the time the limit takes.
// One meter for the process, shared by its threads (an atomic count). With none installed there is
// no limit (the library's tests and benchmarks, the Python module).
#pragma once
#include <atomic>
#include <stdexcept>
#include <vector>

#include "geometry/shapes.hpp"

namespace vj {

class WorkLimitExceeded : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
extern std::atomic<long long> g_work_used;
extern long long g_work_limit;  // 0: no meter; set before a command's threads start, cleared after they end
void work_limit_reached();
}  // namespace detail

// `units` contact-edge meetings spent; throws WorkLimitExceeded past the command's limit.
inline void charge_work(long long units) {
  if (detail::g_work_limit > 0 && detail::g_work_used.fetch_add(units, std::memory_order_relaxed) + units > detail::g_work_limit)
    detail::work_limit_reached();
}

// What a step costs beyond its contact-edge tests, in the same units (about what that many tests
// take; measured by bench/limits.sh): an equilibrium solve (non-negative least squares), and one
// rating of a design in synthesis (the optimizer's step, the generator, the load analysis' set-up).
constexpr long long kEquilibriumWork = 400;
constexpr long long kTrialWork = 600000;
// One cell piece the reachable search's flood visits, per neighbour it looks at (the flood runs
// again each round over what it reached, so its time grows faster than the cells computed).
constexpr long long kSearchVisitWork = 20;

// The edges of all walls: what one contact meets in a slice or a pose test.
inline long long wall_edges(const std::vector<Wall>& walls) {
  long long n = 0;
  for (const Wall& w : walls) n += static_cast<long long>(w.edge_count());
  return n;
}

// A command's limit (README, "Limits"): chosen so that the worst inputs the other limits allow
// stop within a few minutes on a 2-core machine (bench/limits.sh measures it).
constexpr long long kCommandWorkLimit = 30000000000LL;  // 3e10: 3 to 5 minutes of one core

// Installs the meter for one command (main, before the action); the count starts at 0.
class CommandWorkLimit {
 public:
  explicit CommandWorkLimit(long long limit);
  ~CommandWorkLimit();
  CommandWorkLimit(const CommandWorkLimit&) = delete;
  CommandWorkLimit& operator=(const CommandWorkLimit&) = delete;
  static long long used();
};

}  // namespace vj
