#pragma once
// Runs cases on worker threads and hands the results back to the calling thread, which alone
// writes files and talks to other MPI ranks. Each case builds its own Simbody system in its
// worker, so cases share nothing.

#include <functional>
#include <vector>

#include "study/case_runner.h"

namespace atb::study {

// Runs run(i) for each i of `indices` on min(threads, indices.size()) threads and calls
// deliver(result) on the calling thread as each finishes, in the order they finish. While
// waiting it calls poll() every few milliseconds, if given. If run or deliver throws, no new
// cases start, the running ones finish, and the exception is rethrown here.
void runOnThreads(const std::vector<int>& indices, int threads,
                  const std::function<CaseResult(int)>& run,
                  const std::function<void(CaseResult&&)>& deliver,
                  const std::function<void()>& poll = {});

// std::thread::hardware_concurrency(), at least 1.
int getHardwareThreads();

}  // namespace atb::study
