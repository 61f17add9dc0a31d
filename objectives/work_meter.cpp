#include "objectives/work_meter.hpp"

#include <string>

namespace vj {

namespace detail {
std::atomic<long long> g_work_used{0};
long long g_work_limit = 0;

void work_limit_reached() {
  throw WorkLimitExceeded("the command reached vjsynth's work limit of " + std::to_string(g_work_limit) +
                          " contact-edge tests (README, \"Limits\": a few minutes on a 2-core machine) and stopped, writing "
                          "nothing; a smaller input fits (fewer wall points near the contacts, fewer contacts, samples, "
                          "evaluations, load cases or sweep points a run)");
}
}  // namespace detail

CommandWorkLimit::CommandWorkLimit(long long limit) {
  detail::g_work_used = 0;
  detail::g_work_limit = limit;
}

CommandWorkLimit::~CommandWorkLimit() { detail::g_work_limit = 0; }

long long CommandWorkLimit::used() { return detail::g_work_used.load(); }

}  // namespace vj
