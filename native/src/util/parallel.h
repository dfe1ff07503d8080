#pragma once
/// Running independent pieces of a stage on several threads (both cores where stages are
/// independent). Each task writes only its own result slot and callers combine the
/// slots in task order, so the output does not depend on the number of threads.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace vecsym {

/// Most worker threads used by default (the machines we target have two cores).
constexpr int kMaxDefaultThreads = 2;

/// Threads to use for `requested` (0: hardware concurrency, at most kMaxDefaultThreads).
inline int effective_threads(int requested) {
  if (requested > 0) return requested;
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  return std::clamp(hardware, 1, kMaxDefaultThreads);
}

/// Calls task(k) for k in [0, count), on up to `threads` threads (the calling one included);
/// tasks are handed out in order. The first exception thrown by a task is rethrown here after
/// all threads have finished.
template <class Task>
void parallel_for(std::size_t count, int threads, Task&& task) {
  const std::size_t workers = std::min<std::size_t>(count, std::size_t(std::max(1, threads)));
  if (workers <= 1) {
    for (std::size_t k = 0; k < count; ++k) task(k);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(workers);
  auto work = [&](std::size_t w) {
    try {
      for (std::size_t k = next++; k < count; k = next++) task(k);
    } catch (...) {
      errors[w] = std::current_exception();
      next = count;
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

/// Chunks of `size` consecutive indices that cover [0, count).
inline std::size_t chunk_count(std::size_t count, std::size_t size) { return (count + size - 1) / size; }

/// Calls task(c, begin, end) for each chunk c = [begin, end) of `size` consecutive indices of
/// [0, count), on up to `threads` threads: tasks big enough to be worth handing out where one
/// index is not. A task writes the slot of its chunk (or of its indices).
template <class Task>
void parallel_for_chunks(std::size_t count, std::size_t size, int threads, Task&& task) {
  parallel_for(chunk_count(count, size), threads,
               [&](std::size_t c) { task(c, c * size, std::min(count, (c + 1) * size)); });
}

}  // namespace vecsym
