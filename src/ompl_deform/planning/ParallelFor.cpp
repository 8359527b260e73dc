#include "ompl_deform/planning/ParallelFor.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace ompl_deform::planning {

std::size_t parallelFor(std::size_t count, unsigned threads,
                        const std::function<void(std::size_t)>& body,
                        const std::function<bool()>& stop) {
  if (count == 0) return 0;
  unsigned workers = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
  workers = static_cast<unsigned>(std::min<std::size_t>({workers, count, kMaxThreads}));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> halted{false};
  std::exception_ptr error;
  std::mutex errorMutex;
  // Only the calling thread evaluates stop (a termination condition need not be thread safe);
  // the workers see its verdict through halted.
  const std::thread::id caller = std::this_thread::get_id();
  auto run = [&] {
    try {
      while (!halted.load()) {
        if (stop && std::this_thread::get_id() == caller && stop()) {
          halted = true;
          break;
        }
        const std::size_t i = next.fetch_add(1);
        if (i >= count) break;
        body(i);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(errorMutex);
      if (!error) error = std::current_exception();
      halted = true;
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (unsigned w = 1; w < workers; ++w) {
    try {
      pool.emplace_back(run);
    } catch (const std::system_error&) {
      break;  // no more threads: the ones started and this thread do the work
    }
  }
  run();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return std::min(next.load(), count);
}

}  // namespace ompl_deform::planning
