#pragma once

// A minimal parallel loop over independent items (trials, sequences), on
// std::thread: the engine's only threading primitive, so that every parallel
// stage shares one cancellation and error policy.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace intentscope {

/// Number of worker threads to use when the caller passes 0: the hardware
/// concurrency (at least 1).
inline unsigned DefaultThreadCount() { return std::max(1u, std::thread::hardware_concurrency()); }

/// Calls body(i, worker) for every i in [0, n), spread over `threads` workers
/// (0 = DefaultThreadCount()); `worker` in [0, threads) lets the body use
/// per-worker scratch space without locks. Items are handed out one at a time
/// from a shared counter, so uneven items balance. The first exception thrown
/// by a body stops the hand-out of further items and is rethrown here after
/// all workers have finished. With threads == 1 the loop runs inline, in order.
template <typename Body>
void ParallelFor(std::size_t n, unsigned threads, Body&& body) {
  if (threads == 0) threads = DefaultThreadCount();
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(n, 1)));
  if (threads <= 1) {
    for (std::size_t i = 0; i < n; ++i) body(i, 0u);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&](unsigned worker) {
    for (std::size_t i; !failed.load(std::memory_order_relaxed) && (i = next.fetch_add(1)) < n;) {
      try {
        body(i, worker);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (unsigned w = 1; w < threads; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace intentscope
