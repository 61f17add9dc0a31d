// A thread for synthesis's own work (its chains, its types): std::async on a thread of its own.
#pragma once
#include <future>
#include <stdexcept>
#include <string>
#include <utility>

namespace vj::synthesis {

// std::async on a thread of its own; a thread the system cannot start is a runtime_error that
// says so (exit 1), not an abort. The futures already made wait for their threads as they go.
template <typename F>
auto start_thread(F f) {
  try {
    return std::async(std::launch::async, std::move(f));
  } catch (const std::exception& e) {  // std::system_error (no stack) or std::bad_alloc (no memory for its state)
    throw std::runtime_error(std::string("cannot start a synthesis thread: ") + e.what() + " (ask for fewer with -j / threads)");
  }
}

}  // namespace vj::synthesis
