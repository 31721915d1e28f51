#include "mc/worker_pool.h"

#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace chutesim::mc {

void runWorkers(int threads, const std::function<void(const std::atomic<bool>& stop)>& worker) {
  std::atomic<bool> stop{false};
  std::mutex error_mutex;
  std::exception_ptr first_error;
  const auto guarded = [&] {
    try {
      worker(stop);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!first_error) first_error = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(threads, 1); ++t) pool.emplace_back(guarded);
  guarded();
  for (std::thread& t : pool) t.join();
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace chutesim::mc
