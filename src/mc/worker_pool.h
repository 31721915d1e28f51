#pragma once
// Runs one worker function on `threads` threads (the caller's among them) and waits for all. A
// worker that throws (a write that failed: WriteError) stops the others at their next job, and the
// first exception is rethrown in the caller once every thread has finished: no exception leaves a
// thread, and no finished row is written after the error.
#include <atomic>
#include <functional>

namespace chutesim::mc {

// `worker(stop)` takes jobs until none are left or `stop` is set.
void runWorkers(int threads, const std::function<void(const std::atomic<bool>& stop)>& worker);

}  // namespace chutesim::mc
