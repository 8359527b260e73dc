#pragma once
#include <cstddef>
#include <functional>

namespace ompl_deform::planning {

/** \brief Run \p body(i) for i in [0, \p count) on up to \p threads worker threads (0: the
    hardware concurrency; never more than count or kMaxThreads). Items are handed out one at a
    time in increasing order. \p stop is evaluated by the calling thread only, before each item
    it takes; once it returns true no further item is started (items already running finish).
   Returns the number of items started, which are exactly the items 0 .. n - 1 when stop never
   fires. If thread creation fails, fewer workers (at least the calling thread) do the work. The
   first exception thrown by a body is rethrown after all workers have joined. */
std::size_t parallelFor(std::size_t count, unsigned threads,
                        const std::function<void(std::size_t)>& body,
                        const std::function<bool()>& stop = {});

/** \brief Upper bound on the worker threads of parallelFor. */
constexpr unsigned kMaxThreads = 256;

}  // namespace ompl_deform::planning
