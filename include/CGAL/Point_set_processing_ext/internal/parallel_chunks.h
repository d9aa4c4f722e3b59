// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_PARALLEL_CHUNKS_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_PARALLEL_CHUNKS_H

#include <CGAL/tags.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <type_traits>

#ifdef CGAL_POINT_SET_PROCESSING_EXT_STD_THREADS
#include <thread>
#include <vector>
#endif

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Point_set_processing_ext {
namespace internal {

/// Points per chunk: large enough to amortize scheduling and the progress report, small enough
/// to balance two to a few dozen cores on 10^5..10^7 points.
constexpr std::size_t default_chunk_size = 2048;

/// Runs `body(begin, end)` over [0, n) in chunks, sequentially or with TBB, and reports progress
/// after each chunk through `callback` (fraction done in [0, 1]; returning false cancels).
///
/// With `Parallel_tag` the callback is called from worker threads, one call at a time (a mutex
/// serializes them). Returns false when cancelled: chunks not yet started are skipped, chunks
/// already running finish. The body must only write to memory owned by its chunk.
template <typename ConcurrencyTag, typename Body>
bool for_each_chunk(std::size_t n, Body&& body,
                    const std::function<bool(double)>& callback = {},
                    std::size_t chunk_size = default_chunk_size)
{
  if(n == 0)
    return true;
  const std::size_t nb_chunks = (n + chunk_size - 1) / chunk_size;
  std::atomic<bool> cancelled(false);
  std::atomic<std::size_t> nb_done(0);
  std::mutex callback_mutex;

  auto run_chunk = [&](std::size_t chunk) {
    if(cancelled.load(std::memory_order_relaxed))
      return;
    const std::size_t begin = chunk * chunk_size;
    const std::size_t end = (std::min)(n, begin + chunk_size);
    body(begin, end);
    // Relaxed: the count only feeds the progress report, and a stronger order would hide races
    // between chunks from ThreadSanitizer.
    const std::size_t done = nb_done.fetch_add(end - begin, std::memory_order_relaxed) + (end - begin);
    if(callback) {
      std::lock_guard<std::mutex> lock(callback_mutex);
      if(!callback(double(done) / double(n)))
        cancelled = true;
    }
  };

#if defined(CGAL_POINT_SET_PROCESSING_EXT_STD_THREADS)
  // The ThreadSanitizer build (PSX_THREAD_SANITIZER): plain threads instead of TBB, because
  // TSan sees the start and join of a std::thread but not the synchronization inside an
  // uninstrumented libtbb, and would report every hand-over of data as a race.
  if constexpr(std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value) {
    const std::size_t nb_threads = (std::min)(nb_chunks, std::size_t((std::max)(2u, std::thread::hardware_concurrency())));
    std::atomic<std::size_t> next_chunk(0);
    std::exception_ptr failure;
    std::mutex failure_mutex;
    std::vector<std::thread> workers;
    for(std::size_t t = 0; t < nb_threads; ++t)
      workers.emplace_back([&] {
        try {
          const auto take = [&] { return next_chunk.fetch_add(1, std::memory_order_relaxed); }; // as above
          for(std::size_t c = take(); c < nb_chunks; c = take())
            run_chunk(c);
        } catch(...) {
          std::lock_guard<std::mutex> lock(failure_mutex);
          if(!failure)
            failure = std::current_exception();
          cancelled = true;
        }
      });
    for(std::thread& worker : workers)
      worker.join();
    if(failure)
      std::rethrow_exception(failure);
    return !cancelled;
  }
#elif defined(CGAL_LINKED_WITH_TBB)
  if constexpr(std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nb_chunks, 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for(std::size_t c = r.begin(); c != r.end(); ++c)
                          run_chunk(c);
                      });
    return !cancelled;
  }
#else
  static_assert(!std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag requires TBB (CGAL_LINKED_WITH_TBB)");
#endif
  for(std::size_t c = 0; c < nb_chunks && !cancelled; ++c)
    run_chunk(c);
  return !cancelled;
}

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_PARALLEL_CHUNKS_H
