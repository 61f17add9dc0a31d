#pragma once
// Work shared by threads, with every way a thread can fail turned into an exception of the
// calling thread: never std::terminate (a joinable std::thread destroyed while an exception is in
// flight, or an exception leaving a thread's function, both abort the process).

#include <atomic>
#include <cstring>
#include <exception>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace vj {

// Runs work() on `threads` threads, this one included; work() takes items until none is left or
// stop() says so. The first exception any of them throws (a work limit, std::bad_alloc) calls
// stop(), and is rethrown here after every thread has joined. A thread the system cannot start
// (no address space for its stack, no memory for its state) stops the others too and is a
// runtime_error naming `what`, with what to do about it.
template <typename Work, typename Stop>
void run_on_threads(int threads, const std::string& what, Work work, Stop stop) {
  std::mutex m;
  std::exception_ptr failure;
  auto guarded = [&] {
    try {
      work();
    } catch (...) {
      std::lock_guard<std::mutex> g(m);
      if (!failure) failure = std::current_exception();
      stop();
    }
  };
  // What went wrong at a start is kept without allocating (memory may be what ran out), and the
  // message is made once every thread has joined.
  std::vector<std::thread> pool;
  int failed_at = 0;
  char reason[160] = "";
  try {
    pool.reserve(static_cast<std::size_t>(threads > 1 ? threads - 1 : 0));
  } catch (const std::bad_alloc&) {
    failed_at = 2;
    std::strncpy(reason, "std::bad_alloc", sizeof reason - 1);
  }
  for (int t = 1; t < threads && failed_at == 0; ++t) {
    try {
      pool.emplace_back(guarded);
    } catch (const std::exception& e) {  // std::system_error (no stack) or std::bad_alloc (no state)
      failed_at = t + 1;
      std::strncpy(reason, e.what(), sizeof reason - 1);
    }
  }
  if (failed_at == 0) {
    guarded();
  } else {
    std::lock_guard<std::mutex> g(m);
    stop();
  }
  for (std::thread& th : pool) th.join();
  if (failed_at != 0)
    throw std::runtime_error("cannot start " + what + " thread " + std::to_string(failed_at) + " of " + std::to_string(threads) +
                             ": " + reason + " (ask for fewer with -j / threads)");
  if (failure) std::rethrow_exception(failure);
}

}  // namespace vj
