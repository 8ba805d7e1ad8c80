#pragma once
/// @file
/// A deterministic parallel loop for the serial stages (the prototype learner's distances, the
/// classifiers' cross-validation): ParallelFor(n, threads, body) calls body(i) once for every i in
/// [0, n) on up to `threads` threads. The body writes its result into slot i of storage sized
/// beforehand; the caller then reduces the slots in index order, so the results are the same bytes
/// whatever the number of threads. libgrasp depends on Eigen only, so this is std::thread, not TBB.

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace grasp {

/// The number of threads `requested` stands for: itself when >= 1, else (0 or less: "all")
/// std::thread::hardware_concurrency(), at least 1.
inline int ResolveThreads(int requested) {
  if (requested >= 1) return requested;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

/// Calls body(i) for i = 0 .. n-1, each exactly once, on min(ResolveThreads(threads), n) threads
/// (the calling thread is one of them; threads == 1 runs the plain loop in index order). The
/// indices are handed out one at a time in increasing order, so uneven items balance. `body` must
/// be safe to call concurrently for different i. If a call throws, no further indices are handed
/// out, the taken ones finish, and the exception of the lowest throwing index is rethrown (the
/// same one whatever the number of threads). If the system refuses a thread, fewer run.
template <typename Body>
void ParallelFor(int n, int threads, const Body& body) {
  const int workers = std::min(ResolveThreads(threads), n);
  if (workers <= 1) {
    for (int i = 0; i < n; ++i) body(i);
    return;
  }
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::exception_ptr error;
  int error_index = n;
  auto work = [&] {
    // An index once taken is always run, so every index below a throwing one runs too: the
    // lowest throwing index is always among those caught.
    while (!failed.load()) {
      const int i = next.fetch_add(1);
      if (i >= n) break;
      try {
        body(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (i < error_index) {
          error_index = i;
          error = std::current_exception();
        }
        failed.store(true);
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(workers - 1));
  for (int t = 1; t < workers; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // the system refuses a thread: the ones running do the rest, with the same results
    }
  }
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace grasp
